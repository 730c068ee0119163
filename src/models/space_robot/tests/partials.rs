//! The directional derivatives' Jacobian at a point: products with it are the single
//! evaluations' results, and a new point (state or input) is a new Jacobian.

use super::*;
use crate::fmi::Causality;

/// The value references of the unknowns (derivatives and outputs) and the knowns (states and
/// inputs).
fn roles(md: &ModelDescription) -> (Vec<u32>, Vec<u32>) {
    let states: Vec<usize> = md.continuous_states().iter().map(|s| s.0).collect();
    let real = |i: &usize| md.variables[*i].ty == crate::fmi::VarType::Real;
    let unknowns = (0..md.variables.len())
        .filter(|&i| {
            let v = &md.variables[i];
            v.causality == Causality::Output || v.derivative_of.is_some()
        })
        .filter(real);
    let knowns = (0..md.variables.len())
        .filter(|&i| md.variables[i].causality == Causality::Input || states.contains(&i))
        .filter(real);
    let vr = |i: usize| md.variables[i].vr;
    (unknowns.map(vr).collect(), knowns.map(vr).collect())
}

#[test]
fn jacobian_products_are_the_single_evaluations() {
    for (label, desc) in robots() {
        let md = factory(&desc).description().clone();
        let (unknowns, knowns) = roles(&md);
        let n = desc.robot.joints().count();
        let mut model = initialized(&desc, Interface::ModelExchange, &vec![0.3; n]);
        let nx = md.continuous_states().len();
        let mut x = vec![0.0; nx];
        model.get_continuous_states(&mut x).unwrap();
        let mut moved = x.clone();
        moved[nx - 1] += 0.25;
        let column = |model: &mut Box<dyn Model>, known: &[u32], seed: &[f64]| {
            let mut out = vec![0.0; unknowns.len()];
            model
                .directional_derivative(&unknowns, known, seed, &mut out)
                .unwrap();
            out
        };
        // every column from the Jacobian at x (the first call evaluates, the others use it)
        let cached: Vec<Vec<f64>> = knowns
            .iter()
            .map(|k| column(&mut model, &[*k], &[1.0]))
            .collect();
        for (j, k) in knowns.iter().enumerate().step_by(3) {
            // elsewhere and back: the first call at x again, a single evaluation
            model.set_continuous_states(&moved).unwrap();
            column(&mut model, &[*k], &[1.0]);
            model.set_continuous_states(&x).unwrap();
            let single = column(&mut model, &[*k], &[1.0]);
            assert_eq!(single, cached[j], "{label}: column {j}");
        }
        // several directions at once: the combination of the columns
        let (a, b) = (knowns[1], knowns[knowns.len() - 2]);
        let combined = column(&mut model, &[a, b], &[0.5, -2.0]);
        let expected: Vec<f64> = (0..unknowns.len())
            .map(|i| 0.5 * cached[1][i] - 2.0 * cached[knowns.len() - 2][i])
            .collect();
        for (c, e) in combined.iter().zip(&expected) {
            assert!(
                (c - e).abs() <= 1e-12 * (1.0 + e.abs()),
                "{label}: {c} vs {e}"
            );
        }
        // a new input value: a new point
        let voltage = variable(&md.variables, &joint_names(&desc.robot, "V")[0]).vr;
        let state = md.continuous_states()[nx - 1].0;
        let current = md.variables[state].vr;
        let before = column(&mut model, &[current], &[1.0]);
        model.set_real(voltage, 1.7).unwrap();
        let after = column(&mut model, &[current], &[1.0]);
        assert_eq!(
            before, after,
            "{label}: voltage drive: linear in the current"
        );
        let angle = variable(&md.variables, &joint_names(&desc.robot, "q")[0]).vr;
        let j = knowns.iter().position(|k| *k == angle).unwrap();
        model.set_continuous_states(&moved).unwrap();
        let elsewhere = column(&mut model, &[angle], &[1.0]);
        column(&mut model, &[angle], &[1.0]);
        assert_eq!(elsewhere, column(&mut model, &[angle], &[1.0]), "{label}");
        assert_ne!(
            elsewhere, cached[j],
            "{label}: the Jacobian of the old point"
        );
    }
}

/// Co-Simulation: the outputs' derivatives in the inputs at the communication point (their
/// direct feedthrough). Voltage drive: an applied voltage is its input, nothing else feeds
/// through; servo drive: the voltages against central differences in the references.
#[test]
fn co_simulation_outputs_feed_through_exactly_what_they_should() {
    for (label, desc) in robots() {
        let md = factory(&desc).description().clone();
        let n = desc.robot.joints().count();
        let inputs: Vec<(String, u32)> = md
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| (v.name.clone(), v.vr))
            .collect();
        let outputs: Vec<(String, u32)> = md
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == crate::fmi::VarType::Real)
            .map(|v| (v.name.clone(), v.vr))
            .collect();
        let output_vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
        for servo in [false, true] {
            let factory = factory(&desc);
            let mut model = factory.create();
            model.set_interface(Interface::CoSimulation);
            model
                .set_integer(
                    variable(&md.variables, "drive").vr,
                    if servo { 2 } else { 1 },
                )
                .unwrap();
            for (name, &v) in joint_names(&desc.robot, "V").iter().zip(&vec![0.3; n]) {
                model.set_real(variable(&md.variables, name).vr, v).unwrap();
            }
            model.setup_experiment(None, 0.0);
            model.exit_initialization(&mut Quiet).unwrap();
            model.do_step(0.0, 0.05, &mut Quiet).unwrap();
            // the inputs set anew at the communication point (the servo's references sampled now)
            for (_, vr) in &inputs {
                let v = model.get_real(*vr).unwrap();
                model.set_real(*vr, v).unwrap();
            }
            for (input, vr) in &inputs {
                let mut d = vec![0.0; output_vrs.len()];
                model
                    .directional_derivative(&output_vrs, &[*vr], &[1.0], &mut d)
                    .unwrap();
                let u0 = model.get_real(*vr).unwrap();
                let h = 1e-6;
                let mut read = |u: f64| -> Vec<f64> {
                    model.set_real(*vr, u).unwrap();
                    output_vrs
                        .iter()
                        .map(|o| model.get_real(*o).unwrap())
                        .collect()
                };
                let (plus, minus) = (read(u0 + h), read(u0 - h));
                read(u0);
                for (i, (name, _)) in outputs.iter().enumerate() {
                    let fd = (plus[i] - minus[i]) / (2.0 * h);
                    if !servo {
                        let applied = name.replace(".voltage[", ".V[") == *input;
                        let expected = if applied { 1.0 } else { 0.0 };
                        assert_eq!(
                            d[i], expected,
                            "{label}, voltage drive: d {name} / d {input}"
                        );
                    }
                    let scale = 1.0 + d[i].abs();
                    assert!(
                        (d[i] - fd).abs() < 1e-5 * scale,
                        "{label}, servo {servo}: d {name} / d {input} = {} vs {fd}",
                        d[i]
                    );
                }
            }
        }
    }
}
