//! The work of the calls both FMI versions share, once their arguments are read: experiment
//! settings, a communication step, and the Model Exchange time and state vector. The messages
//! are the same in both versions (the entry point adds its own name).

use super::entry::{check_states, same_time};
use super::instance::{Instance, Mode};
use super::log::ModelLog;
use super::status::Status;

/// The checks of an experiment's settings shared with FMI 3.0's fmi3EnterInitializationMode.
pub fn check_experiment(
    tolerance: Option<f64>,
    start_time: f64,
    stop: Option<f64>,
) -> Result<(), String> {
    if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
        return Err(format!("tolerance {tol} must be finite and > 0"));
    }
    if !start_time.is_finite() {
        return Err(format!("startTime {start_time} is not finite"));
    }
    if let Some(stop) = stop.filter(|s| !s.is_finite() || *s < start_time) {
        return Err(format!(
            "stopTime {stop} must be finite and >= startTime {start_time}"
        ));
    }
    Ok(())
}

/// Apply checked experiment settings to an instance of either version.
pub fn apply_experiment<S: Mode>(
    inst: &mut Instance<S>,
    tolerance: Option<f64>,
    start_time: f64,
    stop: Option<f64>,
) {
    inst.tolerance = tolerance;
    inst.start_time = start_time;
    inst.time = start_time;
    inst.time_floor = start_time;
    inst.last_step_time = start_time;
    inst.stop_time = stop;
    inst.model.setup_experiment(tolerance, start_time);
}

/// The checks and the work of a communication step, shared with FMI 3.0's fmi3DoStep.
pub fn do_step<S: Mode>(inst: &mut Instance<S>, t: f64, h: f64) -> Result<Status, String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("communicationStepSize {h} must be finite and > 0"));
    }
    if !(t.is_finite() && same_time(t, inst.time)) {
        return Err(format!(
            "currentCommunicationPoint {t} differs from the instance time {}",
            inst.time
        ));
    }
    let end = inst.time + h;
    if let Some(stop) = inst
        .stop_time
        .filter(|&stop| end > stop && !same_time(end, stop))
    {
        return Err(format!("step to {end} goes past the stop time {stop}"));
    }
    let mut log = ModelLog::new(&inst.logger);
    inst.model.do_step(inst.time, h, &mut log)?;
    let worst = log.worst;
    inst.time = end;
    Ok(worst)
}

/// The work of fmi2/fmi3CompletedIntegratorStep: the model accepts the step; no step event,
/// no termination.
pub fn completed_integrator_step<S: Mode>(inst: &mut Instance<S>) -> Result<(), String> {
    inst.model.completed_integrator_step()
}

/// The checks and the work of fmi2/fmi3SetTime: finite and not before `floor` (the
/// standards' limit for going back). The stop time is not checked: an importer's solver may
/// evaluate the derivatives a little past it (CVODE steps over the end and interpolates).
pub fn set_time<S: Mode>(inst: &mut Instance<S>, time: f64, floor: f64) -> Result<(), String> {
    if !time.is_finite() {
        return Err(format!("time {time} is not finite"));
    }
    if time < floor && !same_time(time, floor) {
        return Err(format!(
            "time {time} is before {floor}, the last completed integrator step or event"
        ));
    }
    inst.time = time;
    inst.model.set_time(time);
    Ok(())
}

/// The length check of a Model Exchange state vector.
pub fn check_nx<S: Mode>(inst: &Instance<S>, what: &str, n: usize) -> Result<(), String> {
    if n == inst.nx() {
        Ok(())
    } else {
        Err(format!(
            "{what} = {n}, but this model has {} continuous states",
            inst.nx()
        ))
    }
}

/// The checks and the work of fmi2/fmi3SetContinuousStates.
pub fn set_continuous_states<S: Mode>(inst: &mut Instance<S>, x: &[f64]) -> Result<(), String> {
    check_states(&inst.state_names, x)?;
    inst.model.set_continuous_states(x)
}
