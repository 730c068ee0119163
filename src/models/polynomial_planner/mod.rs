//! PolynomialPlanner.fmu: the paper's polynomial path planner (section 3) for a planar robot
//! with two-link arms, whose outputs are the robot FMU's servo inputs of the same names. The
//! planner's refusals and log name its parameters here, as this FMU's variables
//! ([`PlanNames`] for [`FmiNames`]).

use std::sync::Arc;

use super::PlanClock;
use super::description::{Planner, RobotDescription};
use super::robot_parameters::{self, FmiNames};
use crate::fmi::{
    Behaviour, Causality, Declaration, DeclaredFactory, DeclaredModel, Log, ModelDescription,
    ModelEntry, ModelFactory, Severity,
};
use crate::planner::general::{GeneralPlan, GeneralSample, GeneralSpec, TERMS, plan_general};
use crate::planner::{
    self, ArmSample, ArmSpec, Parameter, Plan, PlanNames, PlanSpec, PlanningModel, Refusal, Sample,
    Setting,
};
use crate::robot::Robot;

pub const ENTRY: ModelEntry = ModelEntry {
    name: "the planner of resources/robot.toml",
    load: |resources| {
        let desc = super::robot_description(resources)?;
        Ok(Arc::new(factory(&desc)?) as Arc<dyn ModelFactory>)
    },
};

/// `planning_model` values.
pub const PAPER_MODEL: i32 = 1;
pub const EXACT_MODEL: i32 = 2;
/// The general method (the planner of every other robot) on the paper's robot.
pub const GENERAL_MODEL: i32 = 3;

/// The paper planner's parameters and settings by their variable names.
impl PlanNames for FmiNames<'_> {
    fn parameter(&self, parameter: Parameter) -> String {
        let arm = |a: usize| &self.0.arms[a].name;
        match parameter {
            Parameter::Duration => "T".into(),
            Parameter::TStart => "t_start".into(),
            Parameter::BaseThetaStart => "base.theta_start".into(),
            Parameter::BaseThetaFinal => "base.theta_final".into(),
            Parameter::ThetaStart(a, link) => format!("{}.theta_start[{link}]", arm(a)),
            Parameter::ThetaFinal(a, link) => format!("{}.theta_final[{link}]", arm(a)),
            Parameter::B4(a) => format!("{}.b4", arm(a)),
            Parameter::Share(a) => format!("{}.share", arm(a)),
        }
    }

    fn setting(&self, setting: Setting) -> String {
        match setting {
            Setting::SplitAuto => "split_auto = true".into(),
            Setting::PaperModel => format!("planning_model = {PAPER_MODEL}"),
            Setting::ExactModel => format!("planning_model = {EXACT_MODEL}"),
        }
    }
}

/// A refusal of the paper's planner in the FMU's names.
pub fn refusal_message(robot: &Robot, refusal: &Refusal) -> String {
    refusal.message(robot, &FmiNames(robot))
}

/// The paper planner's initialization log in the FMU's names.
pub fn summary(robot: &Robot, plan: &Plan) -> String {
    plan.summary(&FmiNames(robot))
}

/// The plan's own parameters.
#[derive(Clone, Debug, PartialEq)]
struct PlanParameters {
    model: i32,
    t_start: f64,
    duration: f64,
    base_theta_start: f64,
    base_theta_final: f64,
    split_auto: bool,
    arms: Vec<ArmParameters>,
    /// Planning model 3: shape terms per joint and the servo's voltage limit.
    terms: i32,
    v_max: f64,
}

#[derive(Clone, Debug, PartialEq)]
struct ArmParameters {
    theta_start: [f64; 2],
    theta_final: [f64; 2],
    b4_auto: bool,
    b4: f64,
    share: f64,
}

impl PlanParameters {
    /// The description's motion from the robot's start angles; `b4` and the split chosen by
    /// the planner (the given `b4` defaults to the paper's printed 20, which is infeasible).
    fn of(desc: &RobotDescription, planner: &Planner) -> Self {
        PlanParameters {
            model: EXACT_MODEL,
            t_start: planner.t_start,
            duration: planner.T,
            base_theta_start: 0.0,
            base_theta_final: planner.base_theta_final,
            split_auto: true,
            terms: planner.terms,
            v_max: desc.servo.V_max,
            arms: desc
                .robot
                .arms
                .iter()
                .zip(&planner.theta_final)
                .map(|(arm, theta_final)| {
                    let theta1 = arm.joints[0].origin.rpy[2] + arm.joints[0].q0;
                    let theta2 = theta1 + arm.joints[1].origin.rpy[2] + arm.joints[1].q0;
                    ArmParameters {
                        theta_start: [theta1, theta2],
                        theta_final: *theta_final,
                        b4_auto: true,
                        b4: 20.0,
                        share: 0.0,
                    }
                })
                .collect(),
        }
    }

    /// The planner's specification: a given `b4` or share only where not automatic.
    fn spec(&self) -> PlanSpec {
        PlanSpec {
            model: if self.model == PAPER_MODEL {
                PlanningModel::Paper
            } else {
                PlanningModel::Exact
            },
            t_start: self.t_start,
            duration: self.duration,
            base_theta_start: self.base_theta_start,
            base_theta_final: self.base_theta_final,
            arms: self
                .arms
                .iter()
                .map(|arm| ArmSpec {
                    theta_start: arm.theta_start,
                    theta_final: arm.theta_final,
                    b4: (!arm.b4_auto).then_some(arm.b4),
                    share: (!self.split_auto).then_some(arm.share),
                })
                .collect(),
        }
    }
}

impl PlanParameters {
    /// Planning model 3's specification: the same motion in joint angles, `q1 = θ1 − θ0 − ψ1`,
    /// `q2 = θ2 − θ1 − ψ2`, and the base turning about z.
    fn general_spec(&self, robot: &Robot) -> GeneralSpec {
        let mut q_start = Vec::new();
        let mut q_final = Vec::new();
        for (arm, p) in robot.arms.iter().zip(&self.arms) {
            let psi = [arm.joints[0].origin.rpy[2], arm.joints[1].origin.rpy[2]];
            let q = |theta: [f64; 2], base: f64| {
                [theta[0] - base - psi[0], theta[1] - theta[0] - psi[1]]
            };
            q_start.extend(q(p.theta_start, self.base_theta_start));
            q_final.extend(q(p.theta_final, self.base_theta_final));
        }
        GeneralSpec {
            t_start: self.t_start,
            duration: self.duration,
            terms: self.terms,
            attitude_start: [0.0, 0.0, self.base_theta_start],
            attitude_final: [0.0, 0.0, self.base_theta_final],
            free: vec![false; q_start.len()],
            q_start,
            q_final,
            v_max: self.v_max,
        }
    }
}

/// The plan of planning model 3 with the description's default motion.
pub fn default_general_spec(desc: &RobotDescription) -> Option<GeneralSpec> {
    desc.planner
        .as_ref()
        .map(|p| PlanParameters::of(desc, p).general_spec(&desc.robot))
}

/// The plan a description's planner FMU makes with its default parameters.
pub fn default_spec(desc: &RobotDescription) -> Option<PlanSpec> {
    desc.planner
        .as_ref()
        .map(|p| PlanParameters::of(desc, p).spec())
}

pub struct PolynomialPlanner {
    robot: Robot,
    parameters: PlanParameters,
    clock: PlanClock,
    /// Built at exitInitializationMode, or lazily in initialization mode for the outputs and
    /// calculated parameters; dropped when a parameter changes before that.
    plan: Option<Planned>,
    sample: Sample,
    general_sample: GeneralSample,
}

/// The plan of planning models 1 and 2 (the paper's method) or 3 (the general one).
enum Planned {
    Paper(Plan),
    General(GeneralPlan),
}

impl PolynomialPlanner {
    fn planned(&mut self) -> Result<&Planned, String> {
        if self.plan.is_none() {
            self.robot.validate(&FmiNames(&self.robot))?;
            let planned = if self.parameters.model == GENERAL_MODEL {
                let plan = plan_general(&self.robot, &self.parameters.general_spec(&self.robot))
                    .map_err(|r| super::general_planner::refusal_message(&self.robot, &r))?;
                self.general_sample = plan.new_sample();
                self.sample = Sample {
                    arms: vec![ArmSample::default(); self.robot.arms.len()],
                    ..Sample::default()
                };
                Planned::General(plan)
            } else {
                let plan = planner::plan(&self.robot, &self.parameters.spec())
                    .map_err(|r| refusal_message(&self.robot, &r))?;
                self.sample = plan.new_sample();
                Planned::Paper(plan)
            };
            self.plan = Some(planned);
            self.clock.fresh = false;
        }
        Ok(self.plan.as_ref().expect("built above"))
    }

    /// The paper method's plan (`None` in planning model 3).
    fn plan(&mut self) -> Result<Option<&Plan>, String> {
        Ok(match self.planned()? {
            Planned::Paper(plan) => Some(plan),
            Planned::General(_) => None,
        })
    }

    /// The general method's plan (`None` in planning models 1 and 2).
    fn general(&mut self) -> Result<Option<&GeneralPlan>, String> {
        Ok(match self.planned()? {
            Planned::General(plan) => Some(plan),
            Planned::Paper(_) => None,
        })
    }

    fn sample(&mut self) -> Result<&Sample, String> {
        self.planned()?;
        if !self.clock.fresh {
            match self.plan.as_ref().expect("built by planned()") {
                Planned::Paper(plan) => plan.sample_into(self.clock.time, &mut self.sample),
                Planned::General(plan) => {
                    plan.sample_into(self.clock.time, &mut self.general_sample);
                    paper_sample(&self.robot, &self.general_sample, &mut self.sample);
                }
            }
            self.clock.fresh = true;
        }
        Ok(&self.sample)
    }
}

/// The general method's references in the paper FMU's outputs: absolute link angles
/// `θ1 = θ0 + ψ1 + q1`, `θ2 = θ1 + ψ2 + q2` with `θ0` the planned yaw, `c = cos(θ2 − θ1)`;
/// the per-arm shares are the paper method's and stay 0 here (the general method integrates
/// the coupled robot's attitude as a whole).
fn paper_sample(robot: &Robot, general: &GeneralSample, out: &mut Sample) {
    out.base_theta_plan = general.rpy[2];
    for (a, (arm, sample)) in robot.arms.iter().zip(out.arms.iter_mut()).enumerate() {
        let (j1, j2) = (&general.joints[2 * a], &general.joints[2 * a + 1]);
        let psi = [arm.joints[0].origin.rpy[2], arm.joints[1].origin.rpy[2]];
        sample.q_ref = [j1[0], j2[0]];
        sample.dq_ref = [j1[1], j2[1]];
        sample.ddq_ref = [j1[2], j2[2]];
        sample.dddq_ref = [j1[3], j2[3]];
        sample.ddddq_ref = [j1[4], j2[4]];
        let theta1 = general.rpy[2] + psi[0] + j1[0];
        let theta2 = theta1 + psi[1] + j2[0];
        sample.theta_ref = [theta1, theta2];
        sample.share = 0.0;
        sample.c = (theta2 - theta1).cos();
    }
}

impl DeclaredModel for PolynomialPlanner {
    fn changed(&mut self, _causality: Causality) {
        self.plan = None;
    }

    fn save_dynamics(&self) -> Vec<u8> {
        self.clock.save()
    }

    fn restore_dynamics(&mut self, bytes: &[u8], initialized: bool) -> Result<(), String> {
        self.clock.restore(bytes, "PolynomialPlanner")?;
        if initialized {
            self.planned()?;
        }
        Ok(())
    }
}

impl Behaviour for PolynomialPlanner {
    fn setup_experiment(&mut self, _tolerance: Option<f64>, start_time: f64) {
        self.clock.set(start_time);
    }

    fn exit_initialization(&mut self, log: &mut dyn Log) -> Result<(), String> {
        self.planned()?;
        let summary = match self.plan.as_ref().expect("built by planned()") {
            Planned::Paper(plan) => summary(&self.robot, plan),
            Planned::General(plan) => plan.summary(),
        };
        log.log(Severity::Info, "logModel", &summary);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        self.clock.step(self.plan.is_some(), t, h)
    }

    /// Model Exchange: the outputs are closed-form functions of the importer's time.
    fn set_time(&mut self, time: f64) {
        self.clock.set(time);
    }
}

/// The planner FMU's model type for a robot description; `Err` if the description has no
/// planner (the robot does not suit the paper's planner).
pub fn factory(desc: &RobotDescription) -> Result<DeclaredFactory<PolynomialPlanner>, String> {
    if let Some(why) = desc.robot.planner_unsuitability() {
        return Err(why);
    }
    let planner = desc
        .planner
        .as_ref()
        .ok_or("the description has no [planner]")?;
    let meta = ModelDescription {
        model_name: planner.model.clone(),
        model_identifier: planner.model.clone(),
        description: "Polynomial path planner for the planar dual-arm free-floating robot \
                      (Rathee & Pathak 2015 section 3, after Papadopoulos et al. 2005)"
            .into(),
        version: env!("CARGO_PKG_VERSION").into(),
        default_experiment: super::experiment(desc),
        log_categories: vec![(
            "logModel".into(),
            "Model messages: feasibility analysis, chosen b4 and split".into(),
        )],
        variables: Vec::new(),
        identity: desc.to_resource(),
        provides_derivatives: false,
    };
    let parameters = PlanParameters::of(desc, planner);
    let robot = desc.robot.clone();
    let make = move || PolynomialPlanner {
        robot: robot.clone(),
        parameters: parameters.clone(),
        clock: PlanClock::default(),
        plan: None,
        sample: Sample::default(),
        general_sample: GeneralSample::default(),
    };
    let variables = robot_parameters::planner_variables(&desc.robot, declarations(&desc.robot));
    Ok(DeclaredFactory::new(meta, variables, make))
}

fn robot(m: &mut PolynomialPlanner) -> &mut Robot {
    &mut m.robot
}

/// Every variable of the planner FMU, in the order of their value references.
fn declarations(robot_desc: &Robot) -> Vec<Declaration<PolynomialPlanner>> {
    type D = Declaration<PolynomialPlanner>;
    type P = PolynomialPlanner;
    let mut v: Vec<D> = robot_parameters::inertial(robot_desc, robot);
    v.push(
        D::parameter("planning_model", |m: &mut P| &mut m.parameters.model)
            .describe(
                "1 = the paper's simplified model (eq. 17: each arm alone, shoulder at the base CM, \
                 no rotors); 2 = exact: the full robot's zero-momentum map (arms coupled, mounts, \
                 CM offsets, rotors and gears), the real base ends on base.theta_final; 3 = the \
                 general method (the planner of every robot): polynomial joint paths solved on the \
                 exact map, C4-smooth at both ends",
            )
            .min(PAPER_MODEL as f64)
            .max(GENERAL_MODEL as f64),
    );
    v.extend(robot_parameters::mounts(robot_desc, robot));
    v.extend(robot_parameters::motors(
        robot_desc,
        robot,
        robot_parameters::ROTOR,
    ));
    v.push(
        D::parameter("t_start", |m: &mut P| &mut m.parameters.t_start)
            .unit("s")
            .describe("start of the motion"),
    );
    v.push(
        D::parameter("T", |m: &mut P| &mut m.parameters.duration)
            .unit("s")
            .describe("duration of the motion")
            .min(0.0),
    );
    v.push(
        D::parameter("base.theta_start", |m: &mut P| {
            &mut m.parameters.base_theta_start
        })
        .unit("rad")
        .describe("base attitude at the start"),
    );
    v.push(
        D::parameter("base.theta_final", |m: &mut P| {
            &mut m.parameters.base_theta_final
        })
        .unit("rad")
        .describe("desired base attitude at the end"),
    );
    v.push(
        D::parameter("split_auto", |m: &mut P| &mut m.parameters.split_auto).describe(
            "split the base rotation between the arms automatically (largest feasibility margin); \
             false: use <arm>.share",
        ),
    );
    for (a, arm) in robot_desc.arms.iter().enumerate() {
        let n = &arm.name;
        for j in 0..2 {
            v.push(
                D::parameter(format!("{n}.theta_start[{}]", j + 1), move |m: &mut P| {
                    &mut m.parameters.arms[a].theta_start[j]
                })
                .unit("rad")
                .describe("absolute link angle at the start"),
            );
        }
        for j in 0..2 {
            v.push(
                D::parameter(format!("{n}.theta_final[{}]", j + 1), move |m: &mut P| {
                    &mut m.parameters.arms[a].theta_final[j]
                })
                .unit("rad")
                .describe("absolute link angle at the end"),
            );
        }
        v.push(
            D::parameter(format!("{n}.b4_auto"), move |m: &mut P| &mut m.parameters.arms[a].b4_auto)
                .describe(
                    "choose b4 by the paper's rule (largest range of final base attitudes); false: use b4",
                ),
        );
        v.push(
            D::parameter(format!("{n}.b4"), move |m: &mut P| {
                &mut m.parameters.arms[a].b4
            })
            .unit("kg.m2")
            .describe("leading coefficient of the quartic u = g(w)"),
        );
        v.push(
            D::parameter(format!("{n}.share"), move |m: &mut P| {
                &mut m.parameters.arms[a].share
            })
            .unit("rad")
            .describe("this arm's share of the base rotation when split_auto = false"),
        );
    }

    // Calculated parameters: what initialization decided.
    for (a, arm) in robot_desc.arms.iter().enumerate() {
        v.push(
            D::calculated(format!("{}.b4_used", arm.name), move |m: &mut P| {
                Ok(m.plan()?.map_or(0.0, |p| p.arms()[a].b4))
            })
            .unit("kg.m2")
            .describe("b4 used by the plan"),
        );
        v.push(
            D::calculated(format!("{}.share_used", arm.name), move |m: &mut P| {
                Ok(m.plan()?.map_or(0.0, |p| p.arms()[a].share))
            })
            .unit("rad")
            .describe("this arm's share of the base rotation used by the plan"),
        );
    }
    v.push(
        D::calculated("base.theta_final_min", |m: &mut P| {
            let start = m.parameters.base_theta_start;
            Ok(m.plan()?.map_or(0.0, |p| start + p.reachable_total().0))
        })
        .unit("rad")
        .describe("smallest reachable final base attitude (in the planning model)"),
    );
    v.push(
        D::calculated("base.theta_final_max", |m: &mut P| {
            let start = m.parameters.base_theta_start;
            Ok(m.plan()?.map_or(0.0, |p| start + p.reachable_total().1))
        })
        .unit("rad")
        .describe("largest reachable final base attitude (in the planning model)"),
    );

    // Outputs.
    type Read = fn(&crate::planner::ArmSample, usize) -> f64;
    let refs: [(&str, &'static str, &str, Read); 6] = [
        ("q_ref", "rad", "reference relative joint angle", |s, j| {
            s.q_ref[j]
        }),
        (
            "dq_ref",
            "rad/s",
            "reference relative joint rate",
            |s, j| s.dq_ref[j],
        ),
        (
            "ddq_ref",
            "rad/s2",
            "reference relative joint acceleration",
            |s, j| s.ddq_ref[j],
        ),
        (
            "dddq_ref",
            "rad/s3",
            "reference relative joint jerk",
            |s, j| s.dddq_ref[j],
        ),
        (
            "ddddq_ref",
            "rad/s4",
            "reference relative joint snap",
            |s, j| s.ddddq_ref[j],
        ),
        ("theta_ref", "rad", "planned absolute link angle", |s, j| {
            s.theta_ref[j]
        }),
    ];
    for (key, unit, text, read) in refs {
        for (a, arm) in robot_desc.arms.iter().enumerate() {
            for j in 0..2 {
                v.push(
                    D::output(
                        format!("{}.{key}[{}]", arm.name, j + 1),
                        move |m: &mut P| Ok(read(&m.sample()?.arms[a], j)),
                    )
                    .unit(unit)
                    .describe(text),
                );
            }
        }
    }
    v.push(
        D::output("base.theta_plan", |m: &mut P| {
            Ok(m.sample()?.base_theta_plan)
        })
        .unit("rad")
        .describe("planned base attitude (model 2: the exact one along the planned motion)"),
    );
    for (a, arm) in robot_desc.arms.iter().enumerate() {
        v.push(
            D::output(format!("{}.theta0_share", arm.name), move |m: &mut P| {
                Ok(m.sample()?.arms[a].share)
            })
            .unit("rad")
            .describe(
                "this arm's contribution to the base rotation so far (model 2: the base rate its joint \
                 rates cause through the coupled momentum map; model 1: its share in the paper model)",
            ),
        );
        v.push(
            D::output(format!("{}.c", arm.name), move |m: &mut P| {
                Ok(m.sample()?.arms[a].c)
            })
            .unit("1")
            .describe("argument of acos in eq. (23); must stay in [-1, 1]"),
        );
    }
    v.extend(general_declarations(robot_desc));
    v
}

/// Planning model 3's own parameters and results, after every other variable (the value
/// references of models 1 and 2 stay as they were).
fn general_declarations(robot_desc: &Robot) -> Vec<Declaration<PolynomialPlanner>> {
    type D = Declaration<PolynomialPlanner>;
    type P = PolynomialPlanner;
    let mut v = vec![
        D::parameter("planner.terms", |m: &mut P| &mut m.parameters.terms)
            .describe("planning model 3: polynomial shape terms per joint")
            .min(*TERMS.start() as f64)
            .max(*TERMS.end() as f64),
        D::parameter("V_max", |m: &mut P| &mut m.parameters.v_max)
            .unit("V")
            .describe("planning model 3: motor voltage limit of the servo (for T_min)")
            .min(0.0),
    ];
    v.extend(robot_parameters::motors(
        robot_desc,
        robot,
        &["b", "K", "R", "L"],
    ));
    type Read = fn(&GeneralPlan) -> f64;
    let results: [(&str, &'static str, &str, Read); 3] = [
        (
            "planner.residual",
            "rad",
            "planning model 3: final base attitude error of the plan",
            |p| p.report().residual,
        ),
        (
            "planner.sigma_min",
            "rad",
            "planning model 3: smallest singular value of the attitude Jacobian (0 here: roll and \
             pitch of a planar robot cannot be turned)",
            |p| p.report().singular_values[2],
        ),
        (
            "T_min",
            "s",
            "planning model 3: shortest duration at which the feedforward voltage stays within V_max",
            |p| p.report().t_min,
        ),
    ];
    for (name, unit, text, read) in results {
        v.push(
            D::calculated(name, move |m: &mut P| Ok(m.general()?.map_or(0.0, read)))
                .unit(unit)
                .describe(format!("{text} (0 in models 1 and 2)")),
        );
    }
    v.push(
        D::calculated("planner.iterations", |m: &mut P| {
            Ok(m.general()?.map_or(0, |p| {
                i32::try_from(p.report().iterations).unwrap_or(i32::MAX)
            }))
        })
        .describe("planning model 3: Gauss-Newton iterations of the solve (0 in models 1 and 2)"),
    );
    v
}

#[cfg(test)]
mod tests;
