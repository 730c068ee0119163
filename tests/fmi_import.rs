//! The Oscillator FMU, packed here from the cdylib cargo built next to this test, imported and
//! run with the rust-fmi importer (an independent FMI 2.0 master), against the analytic
//! solution of the damped oscillator.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiStatus};
use spacerobot_fmu::fmi::fmi2::Fmi2;
use spacerobot_fmu::fmi::package::{FmuDocs, cdylib_file_name, write_fmu};
use spacerobot_fmu::models::oscillator;

/// The cdylib of this crate built together with the rlib this test links: cargo leaves it in
/// `<target>/<profile>/deps/`, beside the test executable, wherever the target directory is.
/// (`cargo test` does not refresh the copy in `<target>/<profile>/`, so that one may be stale.)
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("test executable has a directory");
    let lib = deps.join(cdylib_file_name());
    assert!(
        lib.is_file(),
        "cargo builds the cdylib with the tests, but {} is missing",
        lib.display()
    );
    lib
}

struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("spacerobot-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn import_oscillator(dir: &TempDir) -> Fmi2Import {
    let fmu = dir.0.join("Oscillator.fmu");
    let docs = FmuDocs {
        intro_html: "",
        about_html: "",
        resources: &[],
    };
    write_fmu::<Fmi2>(&oscillator::description(), &cdylib(), &docs, &fmu).unwrap();
    fmi::import::from_path(&fmu).expect("rust-fmi imports the FMU")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("no variable {name}"))
        .value_reference
}

/// `m x'' + c x' + k x = F` with constant `F`, under-damped: closed form.
fn analytic(m: f64, c: f64, k: f64, force: f64, x0: f64, v0: f64, t: f64) -> (f64, f64) {
    let gamma = c / (2.0 * m);
    let wd = (k / m - gamma * gamma).sqrt();
    let y0 = x0 - force / k;
    let b = (v0 + gamma * y0) / wd;
    let (s, co) = (wd * t).sin_cos();
    let decay = (-gamma * t).exp();
    let x = force / k + decay * (y0 * co + b * s);
    let v = decay * ((b * wd - gamma * y0) * co - (y0 * wd + gamma * b) * s);
    (x, v)
}

struct Params {
    m: f64,
    c: f64,
    k: f64,
    x0: f64,
    v0: f64,
    force: f64,
}

const P: Params = Params {
    m: 2.0,
    c: 0.8,
    k: 18.0,
    x0: -0.3,
    v0: 1.5,
    force: 2.0,
};

fn initialized(import: &Fmi2Import) -> InstanceCS {
    let mut inst = import.instantiate_cs("osc", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let names = ["m", "c", "k", "x0", "v0"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(import, n)).collect();
    inst.set_real(&vrs, &[P.m, P.c, P.k, P.x0, P.v0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr(import, "F")], &[P.force]).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn outputs(import: &Fmi2Import, inst: &mut InstanceCS) -> [f64; 2] {
    let mut xv = [0.0; 2];
    inst.get_real(&[vr(import, "x"), vr(import, "v")], &mut xv)
        .unwrap();
    xv
}

#[test]
fn simulates_the_analytic_solution_with_varying_steps() {
    let dir = TempDir::new("import");
    let import = import_oscillator(&dir);
    let mut inst = initialized(&import);

    let [x, v] = outputs(&import, &mut inst);
    assert_eq!((x, v), (P.x0, P.v0), "outputs after initialization");

    let mut t = 0.0;
    let mut steps = 0;
    let mut worst: f64 = 0.0;
    while t < 6.0 {
        // Step sizes 0.005, 0.02, 0.045, ...: the exact step solution must not care.
        let h = 0.005 * f64::from(1 + (steps % 3) * (steps % 5));
        inst.do_step(t, h, true).unwrap();
        t += h;
        steps += 1;
        let [x, v] = outputs(&import, &mut inst);
        let (xa, va) = analytic(P.m, P.c, P.k, P.force, P.x0, P.v0, t);
        worst = worst.max((x - xa).abs()).max((v - va).abs());
    }
    assert!(
        worst < 1e-12,
        "largest deviation from the analytic solution: {worst:e}"
    );

    let mut n = [0];
    inst.get_integer(&[vr(&import, "steps")], &mut n).unwrap();
    assert_eq!(n[0], steps);
    inst.terminate().unwrap();
}

#[test]
fn fmu_state_round_trips_and_continues_bit_identically() {
    let dir = TempDir::new("state");
    let import = import_oscillator(&dir);
    let mut inst = initialized(&import);
    for i in 0..10 {
        inst.do_step(f64::from(i) * 0.1, 0.1, true).unwrap();
    }
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    assert!(!bytes.is_empty());

    let run = |inst: &mut InstanceCS| {
        for i in 10..20 {
            inst.do_step(f64::from(i) * 0.1, 0.1, true).unwrap();
        }
        outputs(&import, inst)
    };
    let first = run(&mut inst);
    inst.set_fmu_state(&saved).ok().unwrap();
    let again = run(&mut inst);
    assert_eq!(first.map(f64::to_bits), again.map(f64::to_bits));

    // The serialized state restored into a fresh instance continues identically.
    let mut other = import.instantiate_cs("other", false, false).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    let third = run(&mut other);
    assert_eq!(first.map(f64::to_bits), third.map(f64::to_bits));

    // A corrupted buffer is refused, not trusted.
    let mut corrupt = bytes.clone();
    let middle = corrupt.len() / 2;
    corrupt[middle] ^= 0x40;
    assert!(other.deserialize_fmu_state(&corrupt).is_err());
}

#[test]
fn illegal_calls_are_refused() {
    let dir = TempDir::new("illegal");
    let import = import_oscillator(&dir);
    let inst = import.instantiate_cs("osc", false, false).unwrap();
    // Stepping before initialization.
    assert!(inst.do_step(0.0, 0.1, true).is_err());

    let mut inst = initialized(&import);
    // A fixed parameter after initialization, an output ever, a non-positive step.
    assert!(inst.set_real(&[vr(&import, "m")], &[3.0]).is_err());
    let mut inst = initialized(&import);
    assert!(inst.set_real(&[vr(&import, "x")], &[3.0]).is_err());
    let inst = initialized(&import);
    assert!(inst.do_step(0.0, -0.1, true).is_err());
    let mut inst = initialized(&import);
    inst.terminate().unwrap();
    assert!(inst.do_step(0.0, 0.1, true).is_err());
}
