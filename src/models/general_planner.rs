//! `<model>Planner.fmu` for any robot: the general planner (docs/design.md §4b), whose outputs are
//! the robot FMU's servo inputs of the same names and the planned base attitude.

use std::sync::Arc;

use super::PlanClock;
use super::description::{Planner, RobotDescription};
use super::robot_parameters::{self, FmiNames, MOTOR};
use crate::fmi::{
    Behaviour, Causality, Declaration, DeclaredFactory, DeclaredModel, Log, ModelDescription,
    ModelEntry, ModelFactory, Severity,
};
use crate::planner::general::{
    GeneralPlan, GeneralSample, GeneralSpec, Refusal, TERMS, plan_general,
};
use crate::robot::Robot;

pub const ENTRY: ModelEntry = ModelEntry {
    name: "the general planner of resources/robot.toml",
    load: |resources| {
        let desc = super::robot_description(resources)?;
        Ok(Arc::new(factory(&desc)?) as Arc<dyn ModelFactory>)
    },
};

/// The description's defaults: start at the robot's start state (base level, yaw 0).
fn spec_of(desc: &RobotDescription, planner: &Planner) -> GeneralSpec {
    let q_start: Vec<f64> = desc.robot.joints().map(|j| j.q0).collect();
    let q_final = if planner.q_final.is_empty() {
        q_start.clone()
    } else {
        planner.q_final.clone()
    };
    let n = q_start.len();
    GeneralSpec {
        t_start: planner.t_start,
        duration: planner.T,
        terms: planner.terms,
        attitude_start: [0.0; 3],
        attitude_final: [
            planner.base_roll_final,
            planner.base_pitch_final,
            planner.base_theta_final,
        ],
        q_start,
        q_final,
        free: if planner.free.is_empty() {
            vec![false; n]
        } else {
            planner.free.clone()
        },
        v_max: desc.servo.V_max,
    }
}

/// The plan a description's general planner FMU makes with its default parameters.
pub fn default_spec(desc: &RobotDescription) -> Option<GeneralSpec> {
    desc.planner.as_ref().map(|p| spec_of(desc, p))
}

/// `<arm>.<key>[i]` of joint `k` (robot order).
pub(crate) fn joint_variable(robot: &Robot, k: usize, key: &str) -> String {
    let (a, j) = robot.joint_indices().nth(k).expect("a joint of the robot");
    format!("{}.{key}[{}]", robot.arms[a].name, j + 1)
}

/// A refusal of the general planner in the FMU's names.
pub(crate) fn refusal_message(robot: &Robot, refusal: &Refusal) -> String {
    let joint = |k: usize| {
        let name = &robot.joints().nth(k).expect("a joint").name;
        format!("joint {name} ({})", joint_variable(robot, k, "q"))
    };
    let parameter = |key: &str| {
        match key {
            "terms" => "planner.terms",
            "attitude_start" => "base.roll_start|pitch_start|theta_start",
            "attitude_final" => "base.roll_final|pitch_final|theta_final",
            "q_start" => "<arm>.q_start[i]",
            "q_final" => "<arm>.q_final[i]",
            other => other,
        }
        .to_string()
    };
    refusal.message(&joint, &parameter)
}

pub struct GeneralPlanner {
    robot: Robot,
    parameters: GeneralSpec,
    clock: PlanClock,
    plan: Option<GeneralPlan>,
    sample: GeneralSample,
}

impl GeneralPlanner {
    fn plan(&mut self) -> Result<&GeneralPlan, String> {
        if self.plan.is_none() {
            self.robot.validate(&FmiNames(&self.robot))?;
            let plan = plan_general(&self.robot, &self.parameters)
                .map_err(|r| refusal_message(&self.robot, &r))?;
            self.sample = plan.new_sample();
            self.plan = Some(plan);
            self.clock.fresh = false;
        }
        Ok(self.plan.as_ref().expect("built above"))
    }

    fn sample(&mut self) -> Result<&GeneralSample, String> {
        self.plan()?;
        if !self.clock.fresh {
            let plan = self.plan.as_ref().expect("built by plan()");
            plan.sample_into(self.clock.time, &mut self.sample);
            self.clock.fresh = true;
        }
        Ok(&self.sample)
    }
}

impl DeclaredModel for GeneralPlanner {
    fn changed(&mut self, _causality: Causality) {
        self.plan = None;
    }

    fn save_dynamics(&self) -> Vec<u8> {
        self.clock.save()
    }

    fn restore_dynamics(&mut self, bytes: &[u8], initialized: bool) -> Result<(), String> {
        self.clock.restore(bytes, "planner")?;
        if initialized {
            self.plan()?;
        }
        Ok(())
    }
}

impl Behaviour for GeneralPlanner {
    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64) {
        self.clock.set(start_time);
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> Result<(), String> {
        let summary = self.plan()?.summary();
        log.log(Severity::Info, "logModel", &summary);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        self.clock.step(self.plan.is_some(), t, h)
    }

    fn set_time(&mut self, time: f64) {
        self.clock.set(time);
    }
}

/// The general planner FMU of a description (every description with a `[planner]`).
pub fn factory(desc: &RobotDescription) -> Result<DeclaredFactory<GeneralPlanner>, String> {
    let planner = desc
        .planner
        .as_ref()
        .ok_or("the description has no [planner]")?;
    if desc.robot.planner_unsuitability().is_none() {
        return Err("a robot that suits the paper's planner gets PolynomialPlanner (its planning_model = 3 is this method)".into());
    }
    let meta = ModelDescription {
        model_name: planner.model.clone(),
        model_identifier: planner.model.clone(),
        description: format!(
            "Polynomial path planner for {}: joint paths whose zero-momentum base rotation ends \
             exactly on a 3D target attitude",
            desc.model
        ),
        version: env!("CARGO_PKG_VERSION").into(),
        default_experiment: super::experiment(desc),
        log_categories: vec![(
            "logModel".into(),
            "Model messages: the solve's residual, iterations and T_min".into(),
        )],
        variables: Vec::new(),
        identity: desc.to_resource(),
        provides_derivatives: false,
    };
    let parameters = spec_of(desc, planner);
    let robot = desc.robot.clone();
    let make = move || GeneralPlanner {
        robot: robot.clone(),
        parameters: parameters.clone(),
        clock: PlanClock::default(),
        plan: None,
        sample: GeneralSample::default(),
    };
    let variables = robot_parameters::planner_variables(&desc.robot, declarations(&desc.robot));
    Ok(DeclaredFactory::new(meta, variables, make))
}

fn robot(m: &mut GeneralPlanner) -> &mut Robot {
    &mut m.robot
}

fn parameters(m: &mut GeneralPlanner) -> &mut GeneralSpec {
    &mut m.parameters
}

/// Every variable of the general planner FMU, in the order of their value references.
fn declarations(robot_desc: &Robot) -> Vec<Declaration<GeneralPlanner>> {
    type D = Declaration<GeneralPlanner>;
    type P = GeneralPlanner;
    let mut v: Vec<D> = robot_parameters::inertial(robot_desc, robot);
    v.extend(robot_parameters::mounts(robot_desc, robot));
    v.extend(robot_parameters::motors(robot_desc, robot, MOTOR));
    v.push(
        D::parameter("V_max", |m: &mut P| &mut parameters(m).v_max)
            .unit("V")
            .describe("motor voltage limit of the servo (T_min keeps the feedforward within it)")
            .min(0.0),
    );
    v.push(
        D::parameter("t_start", |m: &mut P| &mut parameters(m).t_start)
            .unit("s")
            .describe("start of the motion"),
    );
    v.push(
        D::parameter("T", |m: &mut P| &mut parameters(m).duration)
            .unit("s")
            .describe("duration of the motion (at least T_min)")
            .min(0.0),
    );
    v.push(
        D::parameter("planner.terms", |m: &mut P| &mut parameters(m).terms)
            .describe("polynomial shape terms per joint (the unknowns of the solve)")
            .min(*TERMS.start() as f64)
            .max(*TERMS.end() as f64),
    );
    let angles = [
        ("roll", 0, "roll"),
        ("pitch", 1, "pitch"),
        ("theta", 2, "yaw"),
    ];
    for (end, which, when) in [("start", false, "start"), ("final", true, "end")] {
        for (key, c, text) in angles {
            v.push(
                D::parameter(format!("base.{key}_{end}"), move |m: &mut P| {
                    let p = parameters(m);
                    if which {
                        &mut p.attitude_final[c]
                    } else {
                        &mut p.attitude_start[c]
                    }
                })
                .unit("rad")
                .describe(format!(
                    "base attitude at the {when}: {text} of the ZYX angles"
                )),
            );
        }
    }
    for k in 0..robot_desc.n_joints() {
        let name = &robot_desc.joints().nth(k).expect("joint").name;
        v.push(
            D::parameter(
                joint_variable(robot_desc, k, "q_start"),
                move |m: &mut P| &mut parameters(m).q_start[k],
            )
            .unit("rad")
            .describe(format!("angle of joint {name} at the start")),
        );
        v.push(
            D::parameter(
                joint_variable(robot_desc, k, "q_final"),
                move |m: &mut P| &mut parameters(m).q_final[k],
            )
            .unit("rad")
            .describe(format!(
                "angle of joint {name} at the end (free joints: ignored)"
            )),
        );
        v.push(
            D::parameter(joint_variable(robot_desc, k, "free"), move |m: &mut P| {
                &mut parameters(m).free[k]
            })
            .describe(format!(
                "the final angle of joint {name} is left to the solver (a reaction wheel)"
            )),
        );
    }

    // Calculated parameters: what the solve found.
    v.push(
        D::calculated("planner.residual", |m: &mut P| {
            Ok(m.plan()?.report().residual)
        })
        .unit("rad")
        .describe("final base attitude error of the plan (at most 1e-10)"),
    );
    v.push(
        D::calculated("planner.iterations", |m: &mut P| {
            Ok(i32::try_from(m.plan()?.report().iterations).unwrap_or(i32::MAX))
        })
        .describe("Gauss-Newton iterations of the solve"),
    );
    v.push(
        D::calculated("planner.sigma_min", |m: &mut P| {
            Ok(m.plan()?.report().singular_values[2])
        })
        .unit("rad")
        .describe(
            "smallest singular value of the weighted attitude Jacobian (0: an axis the joints \
                 cannot turn the base about)",
        ),
    );
    v.push(
        D::calculated("T_min", |m: &mut P| Ok(m.plan()?.report().t_min))
            .unit("s")
            .describe("shortest duration at which the feedforward voltage stays within V_max"),
    );
    for k in 0..robot_desc.n_joints() {
        v.push(
            D::calculated(
                joint_variable(robot_desc, k, "q_final_used"),
                move |m: &mut P| Ok(m.plan()?.report().q_final[k]),
            )
            .unit("rad")
            .describe("final angle of the plan (a free joint's: the solver's)"),
        );
    }

    // Outputs.
    let refs: [(&str, &'static str, &str); 5] = [
        ("q_ref", "rad", "reference joint angle"),
        ("dq_ref", "rad/s", "reference joint rate"),
        ("ddq_ref", "rad/s2", "reference joint acceleration"),
        ("dddq_ref", "rad/s3", "reference joint jerk"),
        ("ddddq_ref", "rad/s4", "reference joint snap"),
    ];
    for (order, (key, unit, text)) in refs.into_iter().enumerate() {
        for k in 0..robot_desc.n_joints() {
            let name = &robot_desc.joints().nth(k).expect("joint").name;
            v.push(
                D::output(joint_variable(robot_desc, k, key), move |m: &mut P| {
                    Ok(m.sample()?.joints[k][order])
                })
                .unit(unit)
                .describe(format!("{text} of joint {name}")),
            );
        }
    }
    for (c, key) in ["w", "x", "y", "z"].into_iter().enumerate() {
        v.push(
            D::output(format!("base.quaternion_plan.{key}"), move |m: &mut P| {
                Ok(m.sample()?.quaternion[c])
            })
            .unit("1")
            .describe(format!(
                "planned base attitude quaternion (base to inertial), {key}"
            )),
        );
    }
    for (key, c, text) in angles {
        v.push(
            D::output(format!("base.{key}_plan"), move |m: &mut P| {
                Ok(m.sample()?.rpy[c])
            })
            .unit("rad")
            .describe(format!("planned base attitude: {text} of the ZYX angles")),
        );
    }
    v
}
