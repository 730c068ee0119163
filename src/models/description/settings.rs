//! The FMU settings of a robot description: the defaults of the robot FMU's drive
//! parameters (the servo), its integrator tolerances and the FMUs' default experiment, with
//! their rules. Imports nothing of the cores.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DriveKind {
    Voltage,
    Servo,
}

/// Defaults of the robot FMU's drive parameters (see the servo in `dynamics`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Servo {
    #[serde(default = "default_drive")]
    pub drive: DriveKind,
    #[serde(default = "default_kp")]
    pub kp: f64,
    #[serde(default = "default_kd")]
    pub kd: f64,
    #[serde(default = "default_kc")]
    pub kc: f64,
    #[serde(default = "default_v_max")]
    pub V_max: f64,
    /// How far new references may part from the extrapolation of those in use and still
    /// continue the integrator's step (relative; 0: only references held bit for bit do).
    #[serde(default = "default_ref_tol")]
    pub ref_tol: f64,
}

/// Integrator tolerances; `rtol = 0`: the importer's tolerance if it gives one, else 1e-10.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Solver {
    #[serde(default)]
    pub rtol: f64,
    #[serde(default = "default_atol")]
    pub atol: f64,
}

/// The `DefaultExperiment` of the FMUs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    #[serde(default)]
    pub start: f64,
    #[serde(default = "default_stop")]
    pub stop: f64,
    #[serde(default = "default_step")]
    pub step: f64,
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
}

fn default_drive() -> DriveKind {
    DriveKind::Voltage
}
fn default_kp() -> f64 {
    100.0
}
fn default_kd() -> f64 {
    20.0
}
fn default_kc() -> f64 {
    200.0
}
fn default_v_max() -> f64 {
    24.0
}
fn default_ref_tol() -> f64 {
    1e-14
}
fn default_atol() -> f64 {
    1e-12
}
fn default_stop() -> f64 {
    10.0
}
fn default_step() -> f64 {
    1e-3
}
fn default_tolerance() -> f64 {
    1e-10
}

impl Default for Servo {
    fn default() -> Self {
        Servo {
            drive: default_drive(),
            kp: default_kp(),
            kd: default_kd(),
            kc: default_kc(),
            V_max: default_v_max(),
            ref_tol: default_ref_tol(),
        }
    }
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            rtol: 0.0,
            atol: default_atol(),
        }
    }
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start: 0.0,
            stop: default_stop(),
            step: default_step(),
            tolerance: default_tolerance(),
        }
    }
}

/// The rules on the servo, solver and experiment defaults.
pub(super) fn check(servo: &Servo, solver: &Solver, experiment: &Experiment) -> Result<(), String> {
    let s = servo;
    let gains = [
        ("servo.kp", s.kp),
        ("servo.kd", s.kd),
        ("servo.kc", s.kc),
        ("servo.ref_tol", s.ref_tol),
    ];
    for (key, v) in gains {
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!("{key} = {v}: must be finite and >= 0"));
        }
    }
    if !(s.V_max.is_finite() && s.V_max > 0.0) {
        return Err(format!("servo.V_max = {}: must be finite and > 0", s.V_max));
    }
    if !(solver.rtol.is_finite() && solver.rtol >= 0.0) {
        return Err(format!(
            "solver.rtol = {}: must be finite and >= 0",
            solver.rtol
        ));
    }
    if !(solver.atol.is_finite() && solver.atol > 0.0) {
        return Err(format!(
            "solver.atol = {}: must be finite and > 0",
            solver.atol
        ));
    }
    let e = experiment;
    if !(e.start.is_finite() && e.stop.is_finite() && e.stop > e.start) {
        return Err(format!(
            "experiment: start = {}, stop = {}: need finite start < stop",
            e.start, e.stop
        ));
    }
    if !(e.step.is_finite() && e.step > 0.0 && e.tolerance.is_finite() && e.tolerance > 0.0) {
        return Err(format!(
            "experiment: step = {}, tolerance = {}: must be finite and > 0",
            e.step, e.tolerance
        ));
    }
    Ok(())
}
