//! The simulator's refusals name the FMU's variables.

use super::*;
use crate::dynamics::{Input, Setting};

#[test]
fn every_name_a_refusal_uses_is_a_variable_of_the_fmu() {
    for (label, desc) in robots() {
        let md = factory(&desc).description().clone();
        let names = VariableNames(&desc.robot);
        let mut signals = vec![];
        for k in 0..desc.robot.joints().count() {
            signals.extend([Signal::StartAngle(k), Signal::StartRate(k), Signal::Lock(k)]);
            signals.extend(Input::ALL.map(|input| Signal::Input(input, k)));
        }
        signals.extend(
            [
                Setting::Kp,
                Setting::Kd,
                Setting::CurrentGain,
                Setting::VMax,
                Setting::Rtol,
                Setting::Atol,
                Setting::ReferenceTolerance,
            ]
            .map(Signal::Setting),
        );
        for signal in signals {
            let name = names.name(signal);
            assert!(
                md.variables.iter().any(|v| v.name == name),
                "{label}: {signal:?} is named {name}, no variable of the FMU"
            );
        }
    }
}

#[test]
fn refusals_of_the_simulator_are_worded_with_variable_names() {
    let desc = shipped_robot("paper.toml");
    let mut m = SpaceRobot::new(&desc, Default::default());
    m.robot.arms[1].joints[1].lock = true;
    m.start.dq[3] = 0.1;
    assert_eq!(
        m.exit_initialization(&mut Quiet).unwrap_err(),
        "balance.dq[2] = 0.1: a locked joint (balance.lock[2]) must start at rest"
    );
    let mut m = SpaceRobot::new(&desc, Default::default());
    m.gains.kp = -1.0;
    assert_eq!(
        m.exit_initialization(&mut Quiet).unwrap_err(),
        "servo.kp = -1: must be finite and >= 0"
    );
    let mut m = SpaceRobot::new(&desc, Default::default());
    m.exit_initialization(&mut Quiet).unwrap();
    m.inputs.q_ref[1] = f64::NAN;
    m.changed(Causality::Input);
    assert_eq!(
        m.do_step(0.0, 1e-3, &mut Quiet).unwrap_err(),
        "mission.q_ref[2] = NaN: must be finite"
    );
}
