//! The FMU state: every field the robot model saves comes back in a fresh instance, which
//! then continues bit for bit.

use super::*;

/// The paper robot in Co-Simulation, advanced with held inputs so that the integrator is
/// inside a step (the state's step, its inputs and their age all in use), with an experiment
/// tolerance.
fn advanced(desc: &RobotDescription) -> SpaceRobot {
    let mut m = SpaceRobot::new(desc, Default::default());
    m.setup_experiment(Some(1e-8), 0.0);
    m.exit_initialization(&mut Quiet).unwrap();
    for (k, v) in m.inputs.voltage.iter_mut().enumerate() {
        *v = 0.3 - 0.2 * k as f64;
    }
    m.changed(Causality::Input);
    for step in 0..7 {
        m.do_step(step as f64 * 1e-3, 1e-3, &mut Quiet).unwrap();
    }
    m
}

fn state(m: &SpaceRobot) -> &State {
    &m.running.as_ref().expect("initialized").state
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn every_saved_field_of_the_robot_model_is_restored_in_a_fresh_instance() {
    for (label, desc) in robots() {
        let mut m = advanced(&desc);
        let bytes = m.save_dynamics();
        let mut fresh = SpaceRobot::new(&desc, Default::default());
        // the stored variables are the layer's (restored before the dynamics)
        fresh.inputs.voltage.clone_from(&m.inputs.voltage);
        fresh.restore_dynamics(&bytes, true).unwrap();
        assert!(m.inputs.age > 0.0 && m.experiment_tolerance.is_some());
        assert_eq!(fresh.inputs, m.inputs, "{label}: inputs and their age");
        assert_eq!(
            fresh.experiment_tolerance, m.experiment_tolerance,
            "{label}"
        );
        assert_eq!(fresh.tolerance(), m.tolerance(), "{label}");
        assert_eq!(state(&fresh), state(&m), "{label}: the simulation state");
        for step in 7..20 {
            let t = step as f64 * 1e-3;
            m.do_step(t, 1e-3, &mut Quiet).unwrap();
            fresh.do_step(t, 1e-3, &mut Quiet).unwrap();
            assert!(
                same_bits(&state(&fresh).x, &state(&m).x),
                "{label}: the continuation differs at t = {t}"
            );
        }
        assert_eq!(state(&fresh), state(&m), "{label}");
    }
}

#[test]
fn an_fmu_state_continues_bit_for_bit_through_the_fmi_model() {
    for (label, desc) in robots() {
        let factory = factory(&desc);
        let variables = &factory.description().variables;
        let n = desc.robot.joints().count();
        let voltages: Vec<f64> = (0..n).map(|k| 0.4 - 0.1 * k as f64).collect();
        let mut model = initialized(&desc, Interface::CoSimulation, &voltages);
        for step in 0..5 {
            model.do_step(step as f64 * 2e-3, 2e-3, &mut Quiet).unwrap();
        }
        let bytes = model.save_state();
        let mut restored = factory.create();
        restored.set_interface(Interface::CoSimulation);
        restored.restore_state(&bytes).unwrap();
        assert_eq!(
            restored.save_state(),
            bytes,
            "{label}: the state saved again"
        );
        for step in 5..15 {
            let t = step as f64 * 2e-3;
            model.do_step(t, 2e-3, &mut Quiet).unwrap();
            restored.do_step(t, 2e-3, &mut Quiet).unwrap();
        }
        for v in variables
            .iter()
            .filter(|v| v.ty == crate::fmi::VarType::Real)
        {
            let (a, b) = (
                model.get_real(v.vr).unwrap(),
                restored.get_real(v.vr).unwrap(),
            );
            assert_eq!(a.to_bits(), b.to_bits(), "{label}: {} {a} vs {b}", v.name);
        }
    }
}

#[test]
fn a_model_exchange_fmu_state_gives_the_same_states_and_derivatives() {
    for (label, desc) in robots() {
        let factory = factory(&desc);
        let n = desc.robot.joints().count();
        let states = factory.description().continuous_states().len();
        let voltages: Vec<f64> = (0..n).map(|k| 0.2 * k as f64 - 0.3).collect();
        let mut model = initialized(&desc, Interface::ModelExchange, &voltages);
        let mut x = vec![0.0; states];
        model.get_continuous_states(&mut x).unwrap();
        x.iter_mut()
            .enumerate()
            .for_each(|(i, v)| *v += 1e-3 * i as f64);
        model.set_continuous_states(&x).unwrap();
        let bytes = model.save_state();
        let mut restored = factory.create();
        restored.set_interface(Interface::ModelExchange);
        restored.restore_state(&bytes).unwrap();
        let (mut xa, mut xb) = (vec![0.0; states], vec![0.0; states]);
        model.get_continuous_states(&mut xa).unwrap();
        restored.get_continuous_states(&mut xb).unwrap();
        assert!(same_bits(&xa, &xb), "{label}: states");
        let (mut da, mut db) = (vec![0.0; states], vec![0.0; states]);
        model.get_derivatives(&mut da).unwrap();
        restored.get_derivatives(&mut db).unwrap();
        assert!(same_bits(&da, &db), "{label}: derivatives");
    }
}
