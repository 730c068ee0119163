//! The planner FMU's defaults in a description: its modelIdentifier and the motion (duration,
//! start time, final base attitude, final angles per arm or joint, free joints), built from
//! the user's `[planner]` for the paper's planner or the general one, with their rules.
//! Imports the robot core and the error locations of `robot::description`.

use serde::{Deserialize, Serialize};

use super::identifiers::check_identifier;
use crate::robot::Robot;
use crate::robot::description::Place;

/// Defaults of the planner FMU: the motion (start angles come from the robot's `q0`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Planner {
    pub model: String,
    pub T: f64,
    pub t_start: f64,
    pub base_theta_final: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub base_roll_final: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub base_pitch_final: f64,
    /// The paper's planner (planar two-link arms): per arm in the robot's order, final
    /// absolute link angles `[θ1, θ2]`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub theta_final: Vec<[f64; 2]>,
    /// The general planner: final joint angles in the robot's joint order (empty: the start
    /// angles).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub q_final: Vec<f64>,
    /// Shape terms per joint of the general planner.
    #[serde(default = "default_terms", skip_serializing_if = "is_default_terms")]
    pub terms: i32,
    /// Per joint: its final angle is left to the solver (empty: none).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub free: Vec<bool>,
}

/// The general planner's shape terms per joint unless `[planner] terms` says otherwise.
pub const DEFAULT_TERMS: i32 = 3;

fn default_terms() -> i32 {
    DEFAULT_TERMS
}
fn is_default_terms(t: &i32) -> bool {
    *t == DEFAULT_TERMS
}
fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// `[planner]` as a user writes it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub(super) struct UserPlanner {
    model: Option<String>,
    T: Option<f64>,
    t_start: Option<f64>,
    base_theta_final: Option<f64>,
    base_roll_final: Option<f64>,
    base_pitch_final: Option<f64>,
    terms: Option<i32>,
    #[serde(default)]
    theta_final: toml::Table,
    #[serde(default)]
    q_final: toml::Table,
    #[serde(default)]
    free: Vec<String>,
}

/// The planner FMU of the robot FMU `robot_model`: `given` with the defaults filled in, for
/// the paper's planner if the robot suits it, else for the general one.
pub(super) fn build(
    given: Option<&UserPlanner>,
    robot_model: &str,
    robot: &Robot,
    settings: &Place,
) -> Result<Option<Planner>, String> {
    let model = given
        .and_then(|p| p.model.clone())
        .unwrap_or_else(|| format!("{robot_model}Planner"));
    let common = Planner {
        model,
        T: given.and_then(|p| p.T).unwrap_or(10.0),
        t_start: given.and_then(|p| p.t_start).unwrap_or(0.0),
        base_theta_final: given.and_then(|p| p.base_theta_final).unwrap_or(0.0),
        base_roll_final: given.and_then(|p| p.base_roll_final).unwrap_or(0.0),
        base_pitch_final: given.and_then(|p| p.base_pitch_final).unwrap_or(0.0),
        theta_final: Vec::new(),
        q_final: Vec::new(),
        terms: given.and_then(|p| p.terms).unwrap_or(DEFAULT_TERMS),
        free: Vec::new(),
    };
    if robot.planner_unsuitability().is_some() {
        return general_planner(given, robot, settings, common).map(Some);
    }
    let mut theta_final = Vec::new();
    for arm in &robot.arms {
        // the start's absolute link angles: mount yaw plus joint angles along the chain
        let mut theta = 0.0;
        let start: Vec<f64> = arm
            .joints
            .iter()
            .map(|j| {
                theta += j.origin.rpy[2] + j.q0;
                theta
            })
            .collect();
        let value = given.and_then(|p| p.theta_final.get(&arm.name));
        let angles = match value {
            None => [start[0], start[1]],
            Some(v) => {
                let pair = v.as_array().and_then(|a| match a.as_slice() {
                    [x, y] => Some([x.as_float()?, y.as_float()?]),
                    _ => None,
                });
                pair.ok_or_else(|| {
                    format!(
                        "{}: planner.theta_final.{} = {v}: must be [theta1, theta2] in rad",
                        settings.key(&arm.name),
                        arm.name
                    )
                })?
            }
        };
        theta_final.push(angles);
    }
    if let Some(p) = given {
        for name in p.theta_final.keys() {
            if !robot.arms.iter().any(|a| &a.name == name) {
                return Err(format!(
                    "{}: planner.theta_final.{name}: the robot has no arm {name}",
                    settings.key(name)
                ));
            }
        }
    }
    Ok(Some(Planner {
        theta_final,
        ..common
    }))
}

/// The general planner's targets: `[planner.q_final] <arm> = [q1, q2, ...]` (rad, every joint
/// of the arm) and `[planner] free = ["<URDF joint>", ...]`.
fn general_planner(
    given: Option<&UserPlanner>,
    robot: &Robot,
    settings: &Place,
    common: Planner,
) -> Result<Planner, String> {
    let Some(p) = given else {
        return Ok(common);
    };
    if let Some(arm) = p.theta_final.keys().next() {
        return Err(format!(
            "{}: planner.theta_final.{arm}: absolute link angles are for the paper's planner \
             (planar two-link arms); give this robot's targets as [planner.q_final] {arm} = \
             [q1, q2, ...] (joint angles, rad)",
            settings.key(arm)
        ));
    }
    let mut q_final: Vec<f64> = robot.joints().map(|j| j.q0).collect();
    let mut first = 0;
    for arm in &robot.arms {
        let n = arm.joints.len();
        if let Some(v) = p.q_final.get(&arm.name) {
            let values = v.as_array().and_then(|a| {
                a.iter()
                    .map(|x| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)))
                    .collect::<Option<Vec<f64>>>()
            });
            match values {
                Some(values) if values.len() == n => {
                    q_final[first..first + n].copy_from_slice(&values);
                }
                _ => {
                    return Err(format!(
                        "{}: planner.q_final.{} = {v}: must be a list of {n} joint angles in rad \
                         (one per joint of the arm, from the base outwards), e.g. {} = [{}]",
                        settings.key(&arm.name),
                        arm.name,
                        arm.name,
                        vec!["0.0"; n].join(", ")
                    ));
                }
            }
        }
        first += n;
    }
    for name in p.q_final.keys() {
        if !robot.arms.iter().any(|a| &a.name == name) {
            let arms: Vec<&str> = robot.arms.iter().map(|a| a.name.as_str()).collect();
            return Err(format!(
                "{}: planner.q_final.{name}: the robot has no arm {name} (its arms: {})",
                settings.key(name),
                arms.join(", ")
            ));
        }
    }
    let mut free = vec![false; robot.n_joints()];
    for name in &p.free {
        let k = robot.joints().position(|j| &j.name == name).ok_or_else(|| {
            let joints: Vec<&str> = robot.joints().map(|j| j.name.as_str()).collect();
            format!(
                "{}: planner.free: {name:?} is not a moving joint of the robot (its joints: {})",
                settings.key("free"),
                joints.join(", ")
            )
        })?;
        free[k] = true;
    }
    Ok(Planner {
        q_final,
        free: if free.iter().any(|f| *f) {
            free
        } else {
            Vec::new()
        },
        ..common
    })
}

/// The rules on the planner defaults of the robot FMU `robot_model`.
pub(super) fn check(p: &Planner, robot_model: &str, robot: &Robot) -> Result<(), String> {
    check_identifier("planner.model", &p.model)?;
    if p.model == robot_model {
        return Err(format!(
            "planner.model = {:?}: the planner FMU needs a modelIdentifier of its own",
            p.model
        ));
    }
    if !(p.T.is_finite() && p.T > 0.0) {
        return Err(format!("planner.T = {}: must be finite and > 0", p.T));
    }
    let paper = robot.planner_unsuitability().is_none();
    if paper && p.theta_final.len() != robot.arms.len() {
        return Err(format!(
            "planner.theta_final: {} arms given, the robot has {}",
            p.theta_final.len(),
            robot.arms.len()
        ));
    }
    let n = robot.n_joints();
    for (key, len) in [("q_final", p.q_final.len()), ("free", p.free.len())] {
        if len != 0 && len != n {
            return Err(format!(
                "planner.{key}: {len} joints given, the robot has {n}"
            ));
        }
    }
    let all = [
        p.t_start,
        p.base_theta_final,
        p.base_roll_final,
        p.base_pitch_final,
    ];
    if !all
        .iter()
        .chain(p.theta_final.iter().flatten())
        .chain(&p.q_final)
        .all(|v| v.is_finite())
    {
        return Err("planner: every angle and time must be finite".into());
    }
    Ok(())
}
