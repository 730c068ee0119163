//! The FMI 3.0 FMUs, packed here from the cdylib cargo built next to this test, imported and
//! run with the rust-fmi importer (`fmi` crate, fmi3 feature; an independent FMI 3.0 master):
//! the Oscillator in Co-Simulation against its closed form, and in Model Exchange under a
//! small explicit master (rust-fmi 0.8 has no FMI 3.0 FMU-state functions; the state is tested
//! through FMPy in tests/python/test_fmi3_fmu_state_cross_process.py). (rust-fmi 0.8 cannot read the robot FMUs' FMI 3.0
//! descriptions: its `BaseUnit` spells the ampere exponent `a`, the standard's XSD `A`; see
//! tests/model_description.rs.)

mod common;

use common::{TempDir, cdylib};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};
use fmi::traits::FmiImport;
use spacerobot_fmu::fmi::fmi3::Fmi3;
use spacerobot_fmu::fmi::package::{FmuDocs, write_fmu};
use spacerobot_fmu::models::oscillator;

fn import_oscillator(dir: &TempDir) -> Fmi3Import {
    let fmu = dir.0.join("Oscillator.fmu");
    let docs = FmuDocs {
        intro_html: "",
        about_html: "",
        resources: &[],
    };
    write_fmu::<Fmi3>(&oscillator::description(), &cdylib(), &docs, &fmu).unwrap();
    fmi::import::from_path(&fmu).expect("rust-fmi imports the FMI 3.0 FMU")
}

fn vr(import: &Fmi3Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .iter_abstract()
        .find(|v| v.name() == name)
        .map(|v| v.value_reference())
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// `m x'' + c x' + k x = F` with constant `F`, under-damped: closed form.
fn analytic(m: f64, c: f64, k: f64, force: f64, x0: f64, v0: f64, t: f64) -> (f64, f64) {
    let gamma = c / (2.0 * m);
    let wd = (k / m - gamma * gamma).sqrt();
    let y0 = x0 - force / k;
    let b = (v0 + gamma * y0) / wd;
    let (s, co) = (wd * t).sin_cos();
    let decay = (-gamma * t).exp();
    (
        force / k + decay * (y0 * co + b * s),
        decay * ((b * wd - gamma * y0) * co - (y0 * wd + gamma * b) * s),
    )
}

const PARAMS: [(&str, f64); 5] = [
    ("m", 2.0),
    ("c", 0.8),
    ("k", 18.0),
    ("x0", -0.3),
    ("v0", 1.5),
];
const FORCE: f64 = 2.0;

#[test]
fn co_simulation_steps_the_closed_form_with_varying_steps() {
    let dir = TempDir::new("fmi3-import-cs");
    let import = import_oscillator(&dir);
    let mut inst = import
        .instantiate_cs("osc", false, true, false, false, &[])
        .unwrap();
    let vrs: Vec<u32> = PARAMS.iter().map(|(n, _)| vr(&import, n)).collect();
    let values: Vec<f64> = PARAMS.iter().map(|(_, v)| *v).collect();
    inst.set_float64(&vrs, &values).unwrap();
    inst.enter_initialization_mode(None, 0.0, Some(10.0))
        .unwrap();
    inst.set_float64(&[vr(&import, "F")], &[FORCE]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let xv = [vr(&import, "x"), vr(&import, "v")];
    let (mut t, mut worst) = (0.0, 0.0f64);
    for n in 0..300 {
        let h = 0.005 * f64::from(1 + (n % 3));
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, 0.0);
        inst.do_step(
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .unwrap();
        assert!(!event && !terminate && !early);
        t += h;
        assert!((last - t).abs() < 1e-12);
        let mut out = [0.0; 2];
        inst.get_float64(&xv, &mut out).unwrap();
        let (x, v) = analytic(2.0, 0.8, 18.0, FORCE, -0.3, 1.5, t);
        worst = worst.max((out[0] - x).abs()).max((out[1] - v).abs());
    }
    assert!(worst < 1e-12, "deviation from the closed form {worst:e}");
    let mut steps = [0];
    inst.get_int32(&[vr(&import, "steps")], &mut steps).unwrap();
    assert_eq!(steps[0], 300);

    Common::terminate(&mut inst).unwrap();
}

#[test]
fn model_exchange_under_an_explicit_master_follows_the_closed_form() {
    let dir = TempDir::new("fmi3-import-me");
    let import = import_oscillator(&dir);
    let nx = import
        .model_description()
        .model_structure
        .continuous_state_derivatives()
        .count();
    assert_eq!(nx, 2);
    let mut inst = import.instantiate_me("osc", false, true).unwrap();
    assert_eq!(inst.get_number_of_continuous_states().unwrap(), 2);
    inst.set_float64(&[vr(&import, "F")], &[FORCE]).unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = fmi::EventFlags::default();
    loop {
        inst.update_discrete_states(&mut flags).unwrap();
        if !flags.discrete_states_need_update {
            break;
        }
    }
    assert_eq!(flags.next_event_time, None);
    inst.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
    inst.get_continuous_states(&mut x).unwrap();
    let h = 1e-3;
    for n in 0..2000 {
        // Heun's method
        inst.get_continuous_state_derivatives(&mut dx).unwrap();
        let predictor: Vec<f64> = x.iter().zip(&dx).map(|(a, b)| a + h * b).collect();
        let t = f64::from(n + 1) * h;
        inst.set_time(t).unwrap();
        inst.set_continuous_states(&predictor).unwrap();
        let mut dx2 = vec![0.0; nx];
        inst.get_continuous_state_derivatives(&mut dx2).unwrap();
        for i in 0..nx {
            x[i] += 0.5 * h * (dx[i] + dx2[i]);
        }
        inst.set_continuous_states(&x).unwrap();
        let (mut enter, mut terminate) = (true, true);
        inst.completed_integrator_step(true, &mut enter, &mut terminate)
            .unwrap();
        assert!(!enter && !terminate);
    }
    // m = 1, c = 0.5, k = 4, x0 = 1, v0 = 0 (the defaults), F = 2 over 2 s
    let (xa, va) = analytic(1.0, 0.5, 4.0, FORCE, 1.0, 0.0, 2.0);
    assert!(
        (x[0] - xa).abs() < 1e-5 && (x[1] - va).abs() < 1e-5,
        "{x:?} vs {xa} {va}"
    );
    let mut out = [0.0];
    inst.get_float64(&[vr(&import, "x")], &mut out).unwrap();
    assert_eq!(out[0], x[0]);
    inst.enter_event_mode().unwrap();
    Common::terminate(&mut inst).unwrap();
}
