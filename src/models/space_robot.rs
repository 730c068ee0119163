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

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::robot_parameters::{self, FmiNames};
use crate::dynamics::{BasePose, Drive, Inputs, Outputs, ServoGains, Simulator, State, Tolerance};
use crate::fmi::{
    Behaviour, Causality, Declaration, DeclaredFactory, DeclaredModel, Interface, Log,
    ModelDescription, ModelEntry, ModelFactory, Severity,
};
use crate::robot::Robot;
use crate::robot::description::{DriveKind, RobotDescription};

pub const ENTRY: ModelEntry = ModelEntry {
    name: "the robot of resources/robot.toml",
    load: |resources| {
        Ok(Arc::new(factory(&super::robot_description(resources)?)) as Arc<dyn ModelFactory>)
    },
};

/// Integrator tolerance when neither `solver.rtol` nor the importer gives one.
const DEFAULT_RTOL: f64 = 1e-10;

/// Model Exchange: the gain `k` (1/s) of the norm-restoring term of the quaternion's rate.
pub const QUATERNION_GAIN: f64 = 1.0;

/// Model Exchange: the largest `| |q| − 1 |` `fmi*SetContinuousStates` accepts.
pub const QUATERNION_TOLERANCE: f64 = 1e-2;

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
}

/// The Model Exchange view of the simulator's state (see the module documentation); in
/// Co-Simulation it gives the `der(...)` variables at the communication point.
struct Exchange {
    /// Continuous state `k` is `State::x[map[k]]`.
    map: Vec<usize>,
    /// Where the quaternion starts in both vectors.
    quat: usize,
    /// The right-hand side in full coordinates, and `dx` (reduced) computed from it.
    dx_full: Vec<f64>,
    dx: Vec<f64>,
    /// `dx` belongs to the current state and inputs.
    dx_fresh: bool,
    /// The state with a unit quaternion, for the outputs.
    normalized: State,
}

impl Exchange {
    fn new(sim: &Simulator, state: &State, locks: &[bool]) -> Self {
        let [_, quat, _, _, q, dq, current] = sim.state_offsets();
        let free: Vec<usize> = (0..locks.len()).filter(|&k| !locks[k]).collect();
        let map: Vec<usize> = (0..q)
            .chain(free.iter().map(|k| q + k))
            .chain(free.iter().map(|k| dq + k))
            .chain((0..locks.len()).map(|k| current + k))
            .collect();
        Exchange {
            dx: vec![0.0; map.len()],
            map,
            quat,
            dx_full: vec![0.0; state.x.len()],
            dx_fresh: false,
            normalized: state.clone(),
        }
    }
}

fn norm4(q: &[f64]) -> f64 {
    q.iter().map(|v| v * v).sum::<f64>().sqrt()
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
    pub(crate) fn new(desc: &RobotDescription) -> Self {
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
        let mut sim = Simulator::new(&self.robot, drive, self.gains, self.tolerance())?;
        let state = sim.initial_state(&self.start.base, &self.start.q, &self.start.dq)?;
        if self.interface == Interface::ModelExchange {
            self.check_locks()?;
        }
        let me = Exchange::new(&sim, &state, &self.exported_locks);
        Ok(Running {
            sim,
            state,
            fresh: false,
            me,
        })
    }

    /// Model Exchange: the locks are the description's (they fix the state vector's layout).
    fn check_locks(&self) -> Result<(), String> {
        let joints = self.robot.joint_indices().zip(self.robot.joints());
        for (k, ((a, j), joint)) in joints.enumerate() {
            if joint.lock != self.exported_locks[k] {
                let arm = &self.robot.arms[a].name;
                return Err(format!(
                    "{arm}.lock[{}] = {}, but the robot description has {}: in Model Exchange the locks fix the continuous states (a locked joint has none); export the robot with [joint.{}] lock = {}, or use Co-Simulation",
                    j + 1,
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
        let inputs = &self.inputs;
        if self.running.is_none() {
            self.running = Some(self.build()?);
        }
        let run = self.running.as_mut().expect("built above");
        if !run.fresh {
            match self.interface {
                // The integrator normalizes the quaternion after every step.
                Interface::CoSimulation => run.sim.outputs(&run.state, inputs)?,
                Interface::ModelExchange => {
                    let me = &mut run.me;
                    me.normalized.x.copy_from_slice(&run.state.x);
                    me.normalized.theta_branch = run.state.theta_branch;
                    let q = &mut me.normalized.x[me.quat..me.quat + 4];
                    let norm = norm4(q);
                    q.iter_mut().for_each(|v| *v /= norm);
                    run.sim.outputs(&me.normalized, inputs)?
                }
            };
            run.fresh = true;
        }
        Ok(run.sim.last_outputs())
    }

    /// Element `i` of the simulator's state vector (as integrated: Model Exchange states).
    fn state_x(&mut self, i: usize) -> Result<f64, String> {
        Ok(self.running()?.state.x[i])
    }

    fn exchange(&mut self) -> Result<(&mut Running, &Inputs), String> {
        if self.running.is_none() {
            self.running = Some(self.build()?);
        }
        let run = self.running.as_mut().expect("built above");
        Ok((run, &self.inputs))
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
                run.sim
                    .check_state(&state)
                    .map_err(|e| format!("SpaceRobot state: invalid simulation state: {e}"))?;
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
        result
    }

    fn set_interface(&mut self, interface: Interface) {
        self.interface = interface;
        self.running = None;
    }

    fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        let (run, _) = self.exchange()?;
        let me = &run.me;
        for (xi, &j) in x.iter_mut().zip(&me.map) {
            *xi = run.state.x[j];
        }
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
        let (run, _) = self.exchange()?;
        let me = &mut run.me;
        let norm = norm4(&x[me.quat..me.quat + 4]);
        let off_unit = (norm - 1.0).abs();
        if off_unit.is_nan() || off_unit > QUATERNION_TOLERANCE {
            return Err(format!(
                "the base attitude quaternion (states {}..{}: base.attitude.w, x, y, z) has norm {norm}, more than {QUATERNION_TOLERANCE} from 1: refused (a quaternion is not renormalized silently)",
                me.quat,
                me.quat + 3
            ));
        }
        for (&xi, &j) in x.iter().zip(&me.map) {
            run.state.x[j] = xi;
        }
        run.fresh = false;
        me.dx_fresh = false;
        Ok(())
    }

    fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        let (run, inputs) = self.exchange()?;
        let me = &mut run.me;
        if !me.dx_fresh {
            // inputs.age is 0 in Model Exchange: the references of the current time (in
            // Co-Simulation: as extrapolated at the communication point).
            run.sim.rhs(0.0, &run.state.x, inputs, &mut me.dx_full)?;
            let q = &run.state.x[me.quat..me.quat + 4];
            let restore = QUATERNION_GAIN * (1.0 - q.iter().map(|v| v * v).sum::<f64>());
            for (d, v) in me.dx_full[me.quat..me.quat + 4].iter_mut().zip(q) {
                *d += restore * v;
            }
            for (d, &j) in me.dx.iter_mut().zip(&me.map) {
                *d = me.dx_full[j];
            }
            me.dx_fresh = true;
        }
        dx.copy_from_slice(&me.dx);
        Ok(())
    }

    fn completed_integrator_step(&mut self) -> Result<(), String> {
        let (run, _) = self.exchange()?;
        let branch = run.state.theta_branch;
        run.sim.accept_state(&mut run.state);
        if run.state.theta_branch != branch {
            run.fresh = false;
        }
        Ok(())
    }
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
    };
    let owned = desc.clone();
    let mut variables = declarations(&desc.robot);
    robot_parameters::name_joints(&desc.robot, &mut variables);
    DeclaredFactory::new(meta, variables, move || SpaceRobot::new(&owned))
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
        let mut model = SpaceRobot::new(desc);
        model.drive = drive;
        model.setup_experiment(None, desc.experiment.start);
        model.exit_initialization(&mut Quiet)?;
        model.do_step(desc.experiment.start, 0.1, &mut Quiet)?;
    }
    Ok(())
}

/// Position (0..3) or ZYX angle (3..6) of a base pose.
fn base_pose_part(b: &mut BasePose, k: usize) -> &mut f64 {
    if k < 3 {
        &mut b.position[k]
    } else {
        &mut b.rpy[k - 3]
    }
}

fn robot(m: &mut SpaceRobot) -> &mut Robot {
    &mut m.robot
}

/// The Model Exchange state indices of a robot description (see the module documentation):
/// `(q of joint k, dq of joint k)` for the free joints, the current of joint k.
struct StateIndices {
    q: Vec<Option<usize>>,
    dq: Vec<Option<usize>>,
    current: Vec<usize>,
}

impl StateIndices {
    /// Position 0..3, quaternion 3..7, base angular velocity 7..10, base velocity 10..13.
    const BASE: usize = 13;

    fn of(robot: &Robot) -> Self {
        let locks: Vec<bool> = robot.joints().map(|j| j.lock).collect();
        let free = locks.iter().filter(|l| !**l).count();
        let mut rank = 0;
        let q: Vec<Option<usize>> = locks
            .iter()
            .map(|&lock| {
                (!lock).then(|| {
                    rank += 1;
                    Self::BASE + rank - 1
                })
            })
            .collect();
        let dq = q.iter().map(|i| i.map(|i| i + free)).collect();
        let current = (0..locks.len())
            .map(|k| Self::BASE + 2 * free + k)
            .collect();
        StateIndices { q, dq, current }
    }
}

/// A declaration that is continuous state `index`, if any.
fn state_if(d: Declaration<SpaceRobot>, index: Option<usize>) -> Declaration<SpaceRobot> {
    match index {
        Some(i) => d.state(i),
        None => d,
    }
}

/// Every variable of the robot FMU, in the order of their value references.
fn declarations(robot_desc: &Robot) -> Vec<Declaration<SpaceRobot>> {
    type D = Declaration<SpaceRobot>;
    let planar = robot_desc.is_planar();
    let states = StateIndices::of(robot_desc);
    let mut v: Vec<D> = Vec::new();

    // Parameters.
    v.extend(robot_parameters::inertial(robot_desc, robot));
    v.extend(robot_parameters::mounts(robot_desc, robot));
    v.extend(robot_parameters::motors(
        robot_desc,
        robot,
        robot_parameters::MOTOR,
    ));
    v.extend(robot_parameters::locks(robot_desc, robot));
    v.push(
        D::parameter("drive", |m: &mut SpaceRobot| &mut m.drive)
            .describe(
                "1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)",
            )
            .min(DRIVE_VOLTAGE as f64)
            .max(DRIVE_SERVO as f64),
    );
    type Setting = fn(&mut SpaceRobot) -> &mut f64;
    let settings: [(&str, &'static str, &str, Setting); 6] = [
        ("servo.kp", "1/s2", "servo position gain", |m| {
            &mut m.gains.kp
        }),
        ("servo.kd", "1/s", "servo rate gain", |m| &mut m.gains.kd),
        (
            "servo.kc",
            "1/s",
            "servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)",
            |m| &mut m.gains.current_gain,
        ),
        ("V_max", "V", "motor voltage limit (servo drive)", |m| {
            &mut m.gains.v_max
        }),
        (
            "solver.rtol",
            "1",
            "relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10",
            |m| &mut m.tol.rtol,
        ),
        (
            "solver.atol",
            "1",
            "absolute tolerance of the integrator (state units)",
            |m| &mut m.tol.atol,
        ),
    ];
    for (name, unit, text, field) in settings {
        v.push(D::parameter(name, field).unit(unit).describe(text).min(0.0));
    }

    // Start state (outputs with initial="exact").
    let base_start: &[(&str, &'static str, &str, usize)] = if planar {
        &[
            ("base.x", "m", "base CM x (inertial)", 0),
            ("base.y", "m", "base CM y (inertial)", 1),
            ("base.theta", "rad", "base attitude about z", 5),
        ]
    } else {
        &[
            ("base.x", "m", "base CM x (inertial)", 0),
            ("base.y", "m", "base CM y (inertial)", 1),
            ("base.z", "m", "base CM z (inertial)", 2),
            (
                "base.roll",
                "rad",
                "base attitude: roll of the ZYX angles",
                3,
            ),
            (
                "base.pitch",
                "rad",
                "base attitude: pitch of the ZYX angles",
                4,
            ),
            (
                "base.theta",
                "rad",
                "base attitude: yaw of the ZYX angles (about z)",
                5,
            ),
        ]
    };
    for &(name, unit, text, k) in base_start {
        let output = move |m: &mut SpaceRobot| -> Result<f64, String> {
            let o = m.outputs()?;
            Ok(match k {
                0..=2 => o.base_position[k],
                3 => o.base_roll,
                4 => o.base_pitch,
                _ => o.base_theta,
            })
        };
        let d = D::start_output(
            name,
            move |m: &mut SpaceRobot| base_pose_part(&mut m.start.base, k),
            output,
        )
        .unit(unit)
        .describe(text);
        v.push(state_if(d, (k < 3).then_some(k)));
    }
    let joints: Vec<(usize, String)> = robot_desc
        .joint_indices()
        .enumerate()
        .map(|(k, (a, j))| (k, format!("{}.{{}}[{}]", robot_desc.arms[a].name, j + 1)))
        .collect();
    let name = |pattern: &str, key: &str| pattern.replacen("{}", key, 1);
    for (k, pattern) in &joints {
        let k = *k;
        let d = D::start_output(
            name(pattern, "q"),
            move |m: &mut SpaceRobot| &mut m.start.q[k],
            move |m: &mut SpaceRobot| Ok(m.outputs()?.joints[k].q),
        )
        .unit("rad")
        .describe(if planar {
            "joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint's coordinate)"
        } else {
            "joint angle (the URDF joint's coordinate)"
        });
        v.push(state_if(d, states.q[k]));
    }
    for (k, pattern) in &joints {
        let k = *k;
        let d = D::start_output(
            name(pattern, "dq"),
            move |m: &mut SpaceRobot| &mut m.start.dq[k],
            move |m: &mut SpaceRobot| Ok(m.outputs()?.joints[k].dq),
        )
        .unit("rad/s")
        .describe("joint rate");
        v.push(state_if(d, states.dq[k]));
    }

    // Inputs.
    type Field = fn(&mut Inputs) -> &mut Vec<f64>;
    let inputs: [(&str, &'static str, &str, Field); 6] = [
        ("V", "V", "motor voltage (voltage drive)", |i| {
            &mut i.voltage
        }),
        ("q_ref", "rad", "reference joint angle (servo drive)", |i| {
            &mut i.q_ref
        }),
        (
            "dq_ref",
            "rad/s",
            "reference joint rate (servo drive)",
            |i| &mut i.dq_ref,
        ),
        (
            "ddq_ref",
            "rad/s2",
            "reference joint acceleration (servo drive)",
            |i| &mut i.ddq_ref,
        ),
        (
            "dddq_ref",
            "rad/s3",
            "reference joint jerk (servo drive)",
            |i| &mut i.dddq_ref,
        ),
        (
            "ddddq_ref",
            "rad/s4",
            "reference joint snap (servo drive)",
            |i| &mut i.ddddq_ref,
        ),
    ];
    for (key, unit, text, field) in inputs {
        for (k, pattern) in &joints {
            let k = *k;
            v.push(
                D::input(name(pattern, key), move |m: &mut SpaceRobot| {
                    &mut field(&mut m.inputs)[k]
                })
                .unit(unit)
                .describe(text),
            );
        }
    }

    // Outputs.
    type Out = fn(&Outputs) -> f64;
    let system: Vec<(&str, &'static str, &str, Out)> = if planar {
        vec![
            ("base.z", "m", "base CM z (inertial)", |o| o.base_position.z),
            ("base.omega", "rad/s", "base angular rate about z", |o| {
                o.base_omega.z
            }),
            ("system.cm.x", "m", "system CM x", |o| o.cm.x),
            ("system.cm.y", "m", "system CM y", |o| o.cm.y),
            ("system.p.x", "kg.m/s", "linear momentum x", |o| {
                o.momentum.x
            }),
            ("system.p.y", "kg.m/s", "linear momentum y", |o| {
                o.momentum.y
            }),
            (
                "system.L.z",
                "kg.m2/s",
                "angular momentum about the system CM, rotors included, z",
                |o| o.angular_momentum.z,
            ),
            (
                "system.energy",
                "J",
                "kinetic energy, rotors included",
                |o| o.energy,
            ),
        ]
    } else {
        vec![
            (
                "base.quaternion.w",
                "1",
                "base attitude quaternion (base to inertial), w",
                |o| o.base_quaternion[0],
            ),
            (
                "base.quaternion.x",
                "1",
                "base attitude quaternion, x",
                |o| o.base_quaternion[1],
            ),
            (
                "base.quaternion.y",
                "1",
                "base attitude quaternion, y",
                |o| o.base_quaternion[2],
            ),
            (
                "base.quaternion.z",
                "1",
                "base attitude quaternion, z",
                |o| o.base_quaternion[3],
            ),
            (
                "base.omega.x",
                "rad/s",
                "base angular velocity (inertial) x",
                |o| o.base_omega.x,
            ),
            (
                "base.omega.y",
                "rad/s",
                "base angular velocity (inertial) y",
                |o| o.base_omega.y,
            ),
            (
                "base.omega.z",
                "rad/s",
                "base angular velocity (inertial) z",
                |o| o.base_omega.z,
            ),
            ("system.cm.x", "m", "system CM x", |o| o.cm.x),
            ("system.cm.y", "m", "system CM y", |o| o.cm.y),
            ("system.cm.z", "m", "system CM z", |o| o.cm.z),
            ("system.p.x", "kg.m/s", "linear momentum x", |o| {
                o.momentum.x
            }),
            ("system.p.y", "kg.m/s", "linear momentum y", |o| {
                o.momentum.y
            }),
            ("system.p.z", "kg.m/s", "linear momentum z", |o| {
                o.momentum.z
            }),
            (
                "system.L.x",
                "kg.m2/s",
                "angular momentum about the system CM, rotors included, x",
                |o| o.angular_momentum.x,
            ),
            (
                "system.L.y",
                "kg.m2/s",
                "angular momentum about the system CM, y",
                |o| o.angular_momentum.y,
            ),
            (
                "system.L.z",
                "kg.m2/s",
                "angular momentum about the system CM, z",
                |o| o.angular_momentum.z,
            ),
            (
                "system.energy",
                "J",
                "kinetic energy, rotors included",
                |o| o.energy,
            ),
        ]
    };
    for (key, unit, text, read) in system {
        let d = D::output(key, move |m: &mut SpaceRobot| Ok(read(m.outputs()?)))
            .unit(unit)
            .describe(text);
        // planar: base.z is an output, and the state of Model Exchange
        v.push(state_if(d, (key == "base.z").then_some(2)));
    }
    type JointOut = fn(&crate::dynamics::JointOutputs) -> f64;
    let mut joint_outputs: Vec<(&str, &'static str, &str, JointOut)> = vec![
        ("current", "A", "armature current", |j| j.current),
        (
            "torque",
            "N.m",
            "joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked)",
            |j| j.torque,
        ),
        ("voltage", "V", "voltage applied to the motor", |j| {
            j.voltage
        }),
    ];
    if planar {
        joint_outputs.insert(
            0,
            (
                "theta",
                "rad",
                "absolute link angle from the inertial x axis",
                |j| j.theta,
            ),
        );
    }
    for (key, unit, text, read) in joint_outputs {
        for (k, pattern) in &joints {
            let k = *k;
            let mut d = D::output(name(pattern, key), move |m: &mut SpaceRobot| {
                Ok(read(&m.outputs()?.joints[k]))
            })
            .unit(unit)
            .describe(text);
            // The applied voltage is computed from the inputs at the communication point
            // (servo: from every joint's references): direct feedthrough.
            if key == "voltage" {
                d = d.feedthrough();
            }
            if key == "current" {
                d = d.state(states.current[k]);
            }
            v.push(d);
        }
    }
    type TipOut = fn(&crate::dynamics::TipOutputs) -> f64;
    let tips: Vec<(&str, &'static str, &str, TipOut)> = if planar {
        vec![
            ("tip.x", "m", "tip (distal end of the last link) x", |t| {
                t.position.x
            }),
            ("tip.y", "m", "tip y", |t| t.position.y),
            ("tip.vx", "m/s", "tip velocity x", |t| t.velocity.x),
            ("tip.vy", "m/s", "tip velocity y", |t| t.velocity.y),
        ]
    } else {
        vec![
            ("tip.x", "m", "tip (the arm's end point) x, inertial", |t| {
                t.position.x
            }),
            ("tip.y", "m", "tip y", |t| t.position.y),
            ("tip.z", "m", "tip z", |t| t.position.z),
            ("tip.vx", "m/s", "tip velocity x", |t| t.velocity.x),
            ("tip.vy", "m/s", "tip velocity y", |t| t.velocity.y),
            ("tip.vz", "m/s", "tip velocity z", |t| t.velocity.z),
        ]
    };
    for (a, arm) in robot_desc.arms.iter().enumerate() {
        for &(key, unit, text, read) in &tips {
            v.push(
                D::output(format!("{}.{key}", arm.name), move |m: &mut SpaceRobot| {
                    Ok(read(&m.outputs()?.tips[a]))
                })
                .unit(unit)
                .describe(text),
            );
        }
    }

    // The Model Exchange states that are no outputs: the attitude quaternion as integrated
    // and the base twist in the base frame.
    let locals: [(&str, &'static str, &str); 10] = [
        (
            "base.attitude.w",
            "1",
            "base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)",
        ),
        (
            "base.attitude.x",
            "1",
            "base attitude quaternion as integrated, x",
        ),
        (
            "base.attitude.y",
            "1",
            "base attitude quaternion as integrated, y",
        ),
        (
            "base.attitude.z",
            "1",
            "base attitude quaternion as integrated, z",
        ),
        (
            "base.body.omega.x",
            "rad/s",
            "base angular velocity in the base frame, x",
        ),
        (
            "base.body.omega.y",
            "rad/s",
            "base angular velocity in the base frame, y",
        ),
        (
            "base.body.omega.z",
            "rad/s",
            "base angular velocity in the base frame, z",
        ),
        (
            "base.body.v.x",
            "m/s",
            "velocity of the base CM in the base frame, x",
        ),
        (
            "base.body.v.y",
            "m/s",
            "velocity of the base CM in the base frame, y",
        ),
        (
            "base.body.v.z",
            "m/s",
            "velocity of the base CM in the base frame, z",
        ),
    ];
    for (i, (key, unit, text)) in locals.into_iter().enumerate() {
        let index = 3 + i;
        v.push(
            D::local(key, move |m: &mut SpaceRobot| m.state_x(index))
                .unit(unit)
                .describe(text)
                .state(index),
        );
    }
    v
}
