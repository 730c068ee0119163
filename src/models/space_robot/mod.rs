//! SpaceRobot.fmu: a free-floating robot of a robot description with its DC motors; the
//! paper's dual-arm robot by default. Every variable is declared once in [`declarations`].
//!
//! # Model Exchange
//! The continuous states are the simulator's state in reduced coordinates: base position
//! (`base.x|y|z`), base attitude quaternion (`base.attitude.w|x|y|z`), base twist in the base
//! frame (`base.body.omega.x|y|z`, `base.body.v.x|y|z`), the angle and rate of every joint
//! the description does not lock (`<arm>.q[i]`, `<arm>.dq[i]`) and every motor current
//! (`<arm>.current[i]`). Locked joints have no state: they stay exactly at their start angle.
//! The derivatives are the right-hand side the Co-Simulation integrator uses
//! ([`Simulator::rhs`], the servo with its references at the current time, no
//! extrapolation), except for one term: the quaternion's rate is
//! `q̇ = ½ q ⊗ ω + k (1 − |q|²) q` with `k` = [`QUATERNION_GAIN`]. On `|q| = 1` that is the
//! exact kinematics; off it the norm error decays as `e^{−2kt}`, so the importer's solver
//! keeps the attitude a rotation without events or projections. Outputs use `q/|q|`.
//! `fmi*SetContinuousStates` refuses a quaternion whose norm is more than
//! [`QUATERNION_TOLERANCE`] from 1 (it is never renormalized silently). No event indicators;
//! `fmi*CompletedIntegratorStep` carries the branch of the unwrapped `base.theta` to the
//! accepted state (as the Co-Simulation integrator does after every step). The locks are
//! part of the state vector's layout: in Model Exchange a lock that differs from the
//! description is refused at initialization.
//!
//! # Layout
//! This file holds the model (configuration, the simulator it builds, the FMI calls);
//! `exchange` the Model Exchange view of the simulator's state; `variables` the variable
//! tables and the names the simulator's refusals are worded with. Imports the dynamics, the
//! robot description, the FMI layer and the sibling `robot_parameters` and
//! `general_planner::joint_variable`.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::description::{DriveKind, RobotDescription};
use super::robot_parameters::{self, FmiNames};
use crate::dynamics::{
    BasePose, Drive, Inputs, Outputs, ServoGains, Signal, SignalNames, SimError, Simulator, State,
    Tolerance,
};
use crate::fmi::{
    Behaviour, Causality, DeclaredFactory, DeclaredModel, Interface, Log, ModelDescription,
    ModelEntry, ModelFactory, Severity,
};
use crate::robot::Robot;

mod dependencies;
mod exchange;
mod partials;
#[cfg(test)]
mod tests;
mod variables;

use exchange::{Exchange, StateMap};
pub use exchange::{QUATERNION_GAIN, QUATERNION_TOLERANCE};
use partials::{Partials, Roles};
use variables::{VariableNames, declarations};

pub const ENTRY: ModelEntry = ModelEntry {
    name: "the robot of resources/robot.toml",
    load: |resources| {
        Ok(Arc::new(factory(&super::robot_description(resources)?)) as Arc<dyn ModelFactory>)
    },
};

/// Integrator tolerance when neither `solver.rtol` nor the importer gives one.
const DEFAULT_RTOL: f64 = 1e-10;

pub const DRIVE_VOLTAGE: i32 = 1;
pub const DRIVE_SERVO: i32 = 2;

/// Start pose of the robot (settable before initialization).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Start {
    base: BasePose,
    q: Vec<f64>,
    dq: Vec<f64>,
}

/// The simulated robot once the configuration has been checked.
struct Running {
    sim: Simulator,
    state: State,
    /// The simulator's outputs belong to the current state and inputs.
    fresh: bool,
    me: Exchange,
    partials: Partials,
}

pub struct SpaceRobot {
    robot: Robot,
    drive: i32,
    gains: ServoGains,
    /// `rtol = 0`: the fmi2SetupExperiment tolerance if defined, else [`DEFAULT_RTOL`].
    tol: Tolerance,
    start: Start,
    inputs: Inputs,
    experiment_tolerance: Option<f64>,
    /// Built at exitInitializationMode, or earlier (lazily) to give outputs in
    /// initialization mode; dropped whenever the configuration changes before that.
    running: Option<Running>,
    interface: Interface,
    /// The locks of the description: the layout of the Model Exchange state vector.
    exported_locks: Vec<bool>,
    /// What each value reference is to the partial derivatives.
    roles: Arc<Roles>,
}

/// What the FMU state needs besides the declared variables.
#[derive(Serialize, Deserialize)]
struct Dynamics {
    /// Time since the inputs were set (the servo extrapolates its references over it).
    input_age: f64,
    experiment_tolerance: Option<f64>,
    state: Option<State>,
}

impl SpaceRobot {
    fn new(desc: &RobotDescription, roles: Arc<Roles>) -> Self {
        let robot = desc.robot.clone();
        let q: Vec<f64> = robot.joints().map(|j| j.q0).collect();
        let n = q.len();
        let mut inputs = Inputs::zeros(n);
        inputs.q_ref.copy_from_slice(&q);
        let s = &desc.servo;
        SpaceRobot {
            drive: match s.drive {
                DriveKind::Voltage => DRIVE_VOLTAGE,
                DriveKind::Servo => DRIVE_SERVO,
            },
            gains: ServoGains {
                kp: s.kp,
                kd: s.kd,
                current_gain: s.kc,
                v_max: s.V_max,
                reference_tolerance: s.ref_tol,
            },
            tol: Tolerance {
                rtol: desc.solver.rtol,
                atol: desc.solver.atol,
            },
            start: Start {
                base: BasePose::default(),
                q,
                dq: vec![0.0; n],
            },
            inputs,
            experiment_tolerance: None,
            running: None,
            interface: Interface::CoSimulation,
            exported_locks: robot.joints().map(|j| j.lock).collect(),
            robot,
            roles,
        }
    }

    fn tolerance(&self) -> Tolerance {
        let rtol = match self.tol.rtol {
            r if r > 0.0 => r,
            _ => self.experiment_tolerance.unwrap_or(DEFAULT_RTOL),
        };
        Tolerance { rtol, ..self.tol }
    }

    /// Checks the configuration and builds the simulator at the start state.
    fn build(&self) -> Result<Running, String> {
        self.robot.validate(&FmiNames(&self.robot))?;
        let drive = if self.drive == DRIVE_SERVO {
            Drive::Servo
        } else {
            Drive::Voltage
        };
        let worded = worded(&self.robot);
        let mut sim =
            Simulator::new(&self.robot, drive, self.gains, self.tolerance()).map_err(&worded)?;
        let state = sim
            .initial_state(&self.start.base, &self.start.q, &self.start.dq)
            .map_err(&worded)?;
        if self.interface == Interface::ModelExchange {
            self.check_locks()?;
        }
        let me = Exchange::new(&sim, &state, &self.exported_locks);
        let partials = Partials::new(&sim, self.robot.arms.len(), &self.roles);
        Ok(Running {
            sim,
            state,
            fresh: false,
            me,
            partials,
        })
    }

    /// Model Exchange: the locks are the description's (they fix the state vector's layout).
    fn check_locks(&self) -> Result<(), String> {
        for (k, joint) in self.robot.joints().enumerate() {
            if joint.lock != self.exported_locks[k] {
                return Err(format!(
                    "{} = {}, but the robot description has {}: in Model Exchange the locks fix the continuous states (a locked joint has none); export the robot with [joint.{}] lock = {}, or use Co-Simulation",
                    VariableNames(&self.robot).name(Signal::Lock(k)),
                    joint.lock,
                    self.exported_locks[k],
                    joint.name,
                    joint.lock
                ));
            }
        }
        Ok(())
    }

    fn running(&mut self) -> Result<&mut Running, String> {
        if self.running.is_none() {
            self.running = Some(self.build()?);
        }
        Ok(self.running.as_mut().expect("built above"))
    }

    /// The outputs at the current state and inputs, computed when something changed (Model
    /// Exchange: with the quaternion normalized).
    fn outputs(&mut self) -> Result<&Outputs, String> {
        self.running()?;
        let run = self.running.as_mut().expect("built above");
        if !run.fresh {
            let state = match self.interface {
                // The integrator normalizes the quaternion after every step.
                Interface::CoSimulation => &run.state,
                Interface::ModelExchange => run.me.normalized(&run.state),
            };
            run.sim
                .outputs(state, &self.inputs)
                .map_err(worded(&self.robot))?;
            run.fresh = true;
        }
        Ok(run.sim.last_outputs())
    }

    /// Element `i` of the simulator's state vector (as integrated: Model Exchange states).
    fn state_x(&mut self, i: usize) -> Result<f64, String> {
        Ok(self.running()?.state.x[i])
    }
}

impl DeclaredModel for SpaceRobot {
    fn changed(&mut self, causality: Causality) {
        if causality == Causality::Input {
            // the references hold from now on (the servo extrapolates them from here)
            self.inputs.age = 0.0;
            if let Some(run) = &mut self.running {
                run.fresh = false;
                run.me.dx_fresh = false;
            }
        } else {
            // a parameter or start value: the simulator is rebuilt from the configuration
            self.running = None;
        }
    }

    fn save_dynamics(&self) -> Vec<u8> {
        let dynamics = Dynamics {
            input_age: self.inputs.age,
            experiment_tolerance: self.experiment_tolerance,
            state: self.running.as_ref().map(|r| r.state.clone()),
        };
        postcard::to_stdvec(&dynamics).expect("always serializes")
    }

    fn restore_dynamics(&mut self, bytes: &[u8], initialized: bool) -> Result<(), String> {
        let d: Dynamics =
            postcard::from_bytes(bytes).map_err(|e| format!("SpaceRobot state: {e}"))?;
        self.inputs.age = match self.interface {
            Interface::CoSimulation => d.input_age,
            // the references are those of the current time
            Interface::ModelExchange => 0.0,
        };
        self.experiment_tolerance = d.experiment_tolerance;
        match (d.state, initialized) {
            (Some(state), true) => {
                let mut run = self.build()?;
                run.sim.check_state(&state).map_err(|e| {
                    let e = worded(&self.robot)(e);
                    format!("SpaceRobot state: invalid simulation state: {e}")
                })?;
                run.state = state;
                self.running = Some(run);
            }
            (None, true) => {
                return Err("SpaceRobot state: initialized but no simulation state".into());
            }
            (_, false) => self.running = None,
        }
        Ok(())
    }
}

impl Behaviour for SpaceRobot {
    fn setup_experiment(&mut self, tolerance: Option<f64>, _start_time: f64) {
        self.experiment_tolerance = tolerance.filter(|t| t.is_finite() && *t > 0.0);
        self.running = None;
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> Result<(), String> {
        let running = self.build()?;
        let tol = self.tolerance();
        log.log(
            Severity::Info,
            "logModel",
            &format!(
                "{} joints, drive {}, integrator rtol {:e}, atol {:e}",
                running.sim.n_joints(),
                if self.drive == DRIVE_SERVO {
                    "servo"
                } else {
                    "voltage"
                },
                tol.rtol,
                tol.atol
            ),
        );
        self.running = Some(running);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        let run = self
            .running
            .as_mut()
            .ok_or("doStep before initialization")?;
        // On failure the state stays at the last accepted integrator step.
        let result = run.sim.advance(&mut run.state, t, h, &self.inputs);
        run.fresh = false;
        run.me.dx_fresh = false;
        self.inputs.age += h;
        result.map_err(worded(&self.robot))
    }

    fn set_interface(&mut self, interface: Interface) {
        self.interface = interface;
        self.running = None;
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        let run = self.running()?;
        run.me.get_states(&run.state, x);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        let run = self.running()?;
        run.me.set_states(&mut run.state, x)?;
        run.fresh = false;
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.running()?;
        let run = self.running.as_mut().expect("built above");
        // inputs.age is 0 in Model Exchange: the references of the current time (in
        // Co-Simulation: as extrapolated at the communication point).
        run.me
            .derivatives(&mut run.sim, &run.state, &self.inputs, dx)
            .map_err(worded(&self.robot))
    }

    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), String> {
        self.running()?;
        let run = self.running.as_mut().expect("built above");
        run.partials.directional(
            &self.roles,
            (&mut run.sim, &run.state, &self.inputs),
            self.interface,
            (unknowns, knowns),
            seed,
            sensitivity,
            worded(&self.robot),
        )
    }

    fn completed_integrator_step(&mut self) -> Result<(), String> {
        let run = self.running()?;
        let branch = run.state.theta_branch;
        run.sim.accept_state(&mut run.state);
        if run.state.theta_branch != branch {
            run.fresh = false;
        }
        Ok(())
    }
}

/// The simulator's refusals in the FMU's variable names.
fn worded(robot: &Robot) -> impl Fn(SimError) -> String + '_ {
    move |e| e.message(&VariableNames(robot))
}

/// The FMU's model type for a robot description.
pub fn factory(desc: &RobotDescription) -> DeclaredFactory<SpaceRobot> {
    let meta = ModelDescription {
        model_name: desc.model.clone(),
        model_identifier: desc.model.clone(),
        description: desc.description.clone(),
        version: env!("CARGO_PKG_VERSION").into(),
        default_experiment: super::experiment(desc),
        log_categories: vec![(
            "logModel".into(),
            "Model messages: parameter checks, integrator statistics".into(),
        )],
        variables: Vec::new(),
        identity: desc.to_resource(),
        provides_derivatives: true,
    };
    let tables = || {
        let mut tables = declarations(&desc.robot);
        robot_parameters::name_joints(&desc.robot, &mut tables.variables);
        tables
    };
    // The value references come from the declarations: a first factory assigns them, the
    // roles follow from them.
    let owned = desc.clone();
    let probe = DeclaredFactory::new(meta.clone(), tables().variables, move || {
        SpaceRobot::new(&owned, Arc::default())
    });
    let layout = crate::dynamics::StateLayout::of(desc.robot.joints().count());
    let locks: Vec<bool> = desc.robot.joints().map(|j| j.lock).collect();
    let roles = Arc::new(Roles::new(
        probe.description(),
        &tables(),
        &StateMap::new(layout, &locks),
    ));
    let owned = desc.clone();
    let made = roles.clone();
    let mut factory = DeclaredFactory::new(meta, tables().variables, move || {
        SpaceRobot::new(&owned, made.clone())
    });
    dependencies::declare(&mut factory);
    factory
}

/// The robot FMU's model on the description's defaults, initialized and stepped 0.1 s in both
/// drives: `Err` with the FMU's own message if the FMU would refuse its defaults (what the
/// exporter checks before it writes anything).
pub fn check_defaults(desc: &RobotDescription) -> Result<(), String> {
    struct Quiet;
    impl Log for Quiet {
        fn log(&mut self, _: Severity, _: &str, _: &str) {}
    }
    for drive in [DRIVE_VOLTAGE, DRIVE_SERVO] {
        let mut model = SpaceRobot::new(desc, Arc::default());
        model.drive = drive;
        model.setup_experiment(None, desc.experiment.start);
        model.exit_initialization(&mut Quiet)?;
        model.do_step(desc.experiment.start, 0.1, &mut Quiet)?;
    }
    Ok(())
}
