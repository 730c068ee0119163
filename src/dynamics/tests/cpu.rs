//! The right-hand side's code paths agree bit for bit, whatever this CPU has.

use super::*;
use crate::robot::description::{load, shipped};

/// A simulator on `path` at a moving state with new servo references every step: the paper
/// robot or the 3D servicer.
fn moving(file: &str, drive: Drive, path: CpuPath) -> (Simulator, State, Inputs) {
    let robot = load(&shipped(file)).unwrap().robot;
    let mut sim = simulator(&robot, drive);
    assert!(sim.set_cpu_path(path));
    let n = sim.n_joints();
    let q: Vec<f64> = (0..n).map(|k| 0.3 + 0.1 * k as f64).collect();
    let dq: Vec<f64> = (0..n).map(|k| 0.05 * (k as f64 - 2.0)).collect();
    let base = BasePose {
        position: [0.1, -0.2, 0.3],
        rpy: [0.2, -0.1, 0.4],
    };
    let state = sim.initial_state(&base, &q, &dq).unwrap();
    let mut inputs = Inputs::zeros(n);
    for k in 0..n {
        inputs.voltage[k] = 0.5 - 0.1 * k as f64;
        inputs.q_ref[k] = q[k] + 0.01;
        inputs.dq_ref[k] = 0.02;
        inputs.ddq_ref[k] = -0.03;
    }
    (sim, state, inputs)
}

/// The bits of the right-hand side, its tangent along every state direction in turn (the
/// first [`LANES`] of them) and 0.2 s of motion with references sampled from one moving
/// reference every 1 ms.
fn run(file: &str, drive: Drive, path: CpuPath) -> Vec<u64> {
    let (mut sim, mut state, mut inputs) = moving(file, drive, path);
    let len = sim.state_len();
    let mut dx = vec![0.0; len];
    sim.rhs(1e-4, &state.x, &inputs, &mut dx).unwrap();
    let mut bits: Vec<u64> = dx.iter().map(|v| v.to_bits()).collect();
    let mut x: Vec<Lanes> = state.x.iter().map(|&v| constant(v)).collect();
    for l in 0..LANES {
        add_to_lane(&mut x[l], l, 1.0);
    }
    let mut tangent_inputs = Inputs::<Lanes>::zeros(sim.n_joints());
    for (to, from) in tangent_inputs.voltage.iter_mut().zip(&inputs.voltage) {
        *to = constant(*from);
    }
    for (to, from) in tangent_inputs.q_ref.iter_mut().zip(&inputs.q_ref) {
        *to = constant(*from);
    }
    let mut dx_tangent = vec![constant(0.0); len];
    sim.rhs_tangent(&x, &tangent_inputs, &mut dx_tangent)
        .unwrap();
    for d in &dx_tangent {
        bits.push(d.re.to_bits());
        bits.extend((0..LANES).map(|l| lane(d, l).to_bits()));
    }
    let q0 = inputs.q_ref.clone();
    for step in 0..200 {
        let t = step as f64 * 1e-3;
        for k in 0..sim.n_joints() {
            let w = 1.0 + 0.3 * k as f64;
            inputs.q_ref[k] = q0[k] + 0.05 * (w * t).sin();
            inputs.dq_ref[k] = 0.05 * w * (w * t).cos();
            inputs.ddq_ref[k] = -0.05 * w * w * (w * t).sin();
            inputs.dddq_ref[k] = -0.05 * w.powi(3) * (w * t).cos();
        }
        inputs.age = 0.0;
        sim.advance(&mut state, t, 1e-3, &inputs).unwrap();
    }
    bits.extend(state.x.iter().map(|v| v.to_bits()));
    bits
}

#[test]
fn the_avx2_fma_path_agrees_with_the_baseline_bit_for_bit() {
    if !CpuPath::Avx2Fma.runs_here() {
        eprintln!("SKIPPED: this CPU lacks AVX2 or FMA; only the baseline path runs here");
        return;
    }
    for file in ["paper.toml", "example3d.toml"] {
        for drive in [Drive::Voltage, Drive::Servo] {
            let baseline = run(file, drive, CpuPath::Baseline);
            let fast = run(file, drive, CpuPath::Avx2Fma);
            assert_eq!(baseline.len(), fast.len());
            let differing = baseline.iter().zip(&fast).filter(|(a, b)| a != b).count();
            assert_eq!(differing, 0, "{file}, {drive:?}: {differing} values differ");
        }
    }
}

#[test]
fn the_detected_path_is_the_default_and_a_path_this_cpu_lacks_is_refused() {
    let (mut sim, ..) = moving("paper.toml", Drive::Voltage, CpuPath::Baseline);
    assert_eq!(sim.cpu_path(), CpuPath::Baseline);
    let fresh = simulator(&paper(), Drive::Voltage);
    assert_eq!(fresh.cpu_path(), CpuPath::detected());
    let runs = CpuPath::Avx2Fma.runs_here();
    assert_eq!(sim.set_cpu_path(CpuPath::Avx2Fma), runs);
    let expected = if runs {
        CpuPath::Avx2Fma
    } else {
        CpuPath::Baseline
    };
    assert_eq!(sim.cpu_path(), expected);
}
