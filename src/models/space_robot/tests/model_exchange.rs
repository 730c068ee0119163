//! The Model Exchange derivatives are the simulator's right-hand side seen through the state
//! map, plus the quaternion's norm-restoring term.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use super::*;
use crate::dynamics::StateLayout;

/// Element of the simulator's state of every continuous state name, from the layout's
/// definition (not from the model's map).
fn element_of_name(robot: &Robot, layout: StateLayout) -> Vec<(String, usize)> {
    let mut elements: Vec<(String, usize)> = Vec::new();
    let base = [
        ("base.", StateLayout::POS, ["x", "y", "z"].as_slice()),
        ("base.attitude.", StateLayout::QUAT, &["w", "x", "y", "z"]),
        ("base.body.omega.", StateLayout::OMEGA, &["x", "y", "z"]),
        ("base.body.v.", StateLayout::VEL, &["x", "y", "z"]),
    ];
    for (prefix, start, parts) in base {
        for (i, part) in parts.iter().enumerate() {
            elements.push((format!("{prefix}{part}"), start + i));
        }
    }
    for (key, start) in [
        ("q", layout.q()),
        ("dq", layout.dq()),
        ("current", layout.current()),
    ] {
        for (k, name) in joint_names(robot, key).into_iter().enumerate() {
            elements.push((name, start + k));
        }
    }
    elements
}

#[test]
fn derivatives_are_the_simulators_right_hand_side_through_the_state_map() {
    let mut rng = StdRng::seed_from_u64(21);
    for (label, desc) in robots() {
        let robot = &desc.robot;
        let n = robot.joints().count();
        let voltages: Vec<f64> = (0..n).map(|_| rng.random_range(-2.0..2.0)).collect();
        let mut model = initialized(&desc, Interface::ModelExchange, &voltages);
        let md = factory(&desc).description().clone();
        let names: Vec<&str> = md
            .continuous_states()
            .iter()
            .map(|&(s, _)| md.variables[s].name.as_str())
            .collect();

        // the simulator as the model builds it, at the description's start state
        let s = &desc.servo;
        let gains = ServoGains {
            kp: s.kp,
            kd: s.kd,
            current_gain: s.kc,
            v_max: s.V_max,
            reference_tolerance: s.ref_tol,
        };
        let mut sim = Simulator::new(robot, Drive::Voltage, gains, Tolerance::default()).unwrap();
        let layout = sim.state_offsets();
        let q0: Vec<f64> = robot.joints().map(|j| j.q0).collect();
        let start = sim
            .initial_state(&BasePose::default(), &q0, &vec![0.0; n])
            .unwrap();
        let mut inputs = Inputs::zeros(n);
        inputs.voltage.copy_from_slice(&voltages);
        let by_name = element_of_name(robot, layout);
        let elements: Vec<usize> = names
            .iter()
            .map(|name| {
                by_name
                    .iter()
                    .find(|(n, _)| n == name)
                    .unwrap_or_else(|| panic!("{label}: {name} is no state of the simulator"))
                    .1
            })
            .collect();
        let locked = robot.joints().filter(|j| j.lock).count();
        assert_eq!(names.len(), layout.state_len() - 2 * locked, "{label}");

        for trial in 0..5 {
            // a random state, its quaternion off the unit sphere within the tolerance
            let mut x_full = start.x.clone();
            for (name, &e) in names.iter().zip(&elements) {
                if !name.starts_with("base.attitude.") {
                    x_full[e] = rng.random_range(-1.0..1.0);
                }
            }
            let mut quat: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let scale = (1.0 + rng.random_range(-5e-3..5e-3))
                / quat.iter().map(|v| v * v).sum::<f64>().sqrt();
            quat.iter_mut().for_each(|v| *v *= scale);
            x_full[StateLayout::QUAT..StateLayout::QUAT + 4].copy_from_slice(&quat);
            let x: Vec<f64> = elements.iter().map(|&e| x_full[e]).collect();
            model.set_continuous_states(&x).unwrap();
            let mut dx = vec![0.0; x.len()];
            model.get_derivatives(&mut dx).unwrap();

            let mut f = vec![0.0; x_full.len()];
            sim.rhs(0.0, &x_full, &inputs, &mut f).unwrap();
            let norm_error = 1.0 - quat.iter().map(|v| v * v).sum::<f64>();
            for (i, q) in quat.iter().enumerate() {
                f[StateLayout::QUAT + i] += QUATERNION_GAIN * norm_error * q;
            }
            for ((name, &e), &d) in names.iter().zip(&elements).zip(&dx) {
                let expected = f[e];
                assert!(
                    (d - expected).abs() <= 1e-12 * (1.0 + expected.abs()),
                    "{label}, state {trial}: der({name}) = {d}, the right-hand side has {expected}"
                );
            }
        }
    }
}
