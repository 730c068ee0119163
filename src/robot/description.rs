//! A robot description: what the exporter reads (a URDF file for the mechanical tree plus a
//! small TOML file for what URDF cannot say) and the normalized form an FMU carries in its
//! `resources/` and reads back at instantiation.
//!
//! [`load`] turns `ROBOT.toml` + its URDF into a [`RobotDescription`]; every refusal is one
//! line naming the file (and line where one is known), the element, the rule and the fix.
//! [`RobotDescription::to_resource`] / [`RobotDescription::from_resource`] write and read the
//! normalized TOML (every value explicit, fixed joints merged, arms resolved).
//!
//! URDF rules (docs/design.md §5): the root link is the free-flying base; non-fixed joints must be
//! `revolute` or `continuous` (a revolute joint's `<limit lower upper>` is kept for the planner,
//! whose paths stay within it; the dynamics have no joint stops); `fixed` joints are merged into their parent body, and a fixed leaf at the end
//! of an arm marks its tip (without one the tip is the last link's frame origin). Each arm is
//! a chain starting on the base.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::{Arm, Base, Inertia, Joint, Link, Motor, Names, Pose, Quantity, Robot};

/// What an FMU's robot is: the robot and the defaults of everything else its FMUs declare.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotDescription {
    /// modelIdentifier of the robot FMU.
    pub model: String,
    pub description: String,
    pub robot: Robot,
    pub servo: Servo,
    pub solver: Solver,
    pub experiment: Experiment,
    /// The planner FMU, for robots that suit the paper's planner.
    pub planner: Option<Planner>,
}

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

/// The file name of the normalized description inside an FMU's `resources/`.
pub const RESOURCE_FILE: &str = "robot.toml";

/// A robot shipped with the project, `robots/<file>`.
pub fn shipped(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(file)
}

impl RobotDescription {
    /// The normalized TOML for `resources/robot.toml`.
    pub fn to_resource(&self) -> String {
        toml::to_string(self).expect("a robot description always serializes")
    }

    /// Reads a normalized description back and checks it.
    pub fn from_resource(text: &str) -> Result<Self, String> {
        let desc: RobotDescription =
            toml::from_str(text).map_err(|e| toml_error(RESOURCE_FILE, text, &e))?;
        desc.check_settings()?;
        desc.robot.validate(&ResourceNames(&desc.robot))?;
        Ok(desc)
    }

    /// The rules on the non-robot settings.
    fn check_settings(&self) -> Result<(), String> {
        check_identifier("model", &self.model)?;
        let s = &self.servo;
        for (key, v) in [("servo.kp", s.kp), ("servo.kd", s.kd), ("servo.kc", s.kc)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{key} = {v}: must be finite and >= 0"));
            }
        }
        if !(s.V_max.is_finite() && s.V_max > 0.0) {
            return Err(format!("servo.V_max = {}: must be finite and > 0", s.V_max));
        }
        if !(self.solver.rtol.is_finite() && self.solver.rtol >= 0.0) {
            return Err(format!(
                "solver.rtol = {}: must be finite and >= 0",
                self.solver.rtol
            ));
        }
        if !(self.solver.atol.is_finite() && self.solver.atol > 0.0) {
            return Err(format!(
                "solver.atol = {}: must be finite and > 0",
                self.solver.atol
            ));
        }
        let e = &self.experiment;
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
        for arm in &self.robot.arms {
            check_identifier(&format!("arms.{}", arm.name), &arm.name)?;
            check_arm_name(&arm.name)?;
        }
        if let Some(p) = &self.planner {
            check_identifier("planner.model", &p.model)?;
            if p.model == self.model {
                return Err(format!(
                    "planner.model = {:?}: the planner FMU needs a modelIdentifier of its own",
                    p.model
                ));
            }
            if !(p.T.is_finite() && p.T > 0.0) {
                return Err(format!("planner.T = {}: must be finite and > 0", p.T));
            }
            let paper = self.robot.planner_unsuitability().is_none();
            if paper && p.theta_final.len() != self.robot.arms.len() {
                return Err(format!(
                    "planner.theta_final: {} arms given, the robot has {}",
                    p.theta_final.len(),
                    self.robot.arms.len()
                ));
            }
            let n = self.robot.n_joints();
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
        }
        Ok(())
    }
}

/// Arm names that would collide with the FMUs' other variable names.
const RESERVED_ARM_NAMES: &[&str] = &[
    "base",
    "system",
    "servo",
    "solver",
    "drive",
    "V_max",
    "T",
    "t_start",
    "split_auto",
    "planning_model",
    "planner",
    "T_min",
];

fn check_arm_name(name: &str) -> Result<(), String> {
    if RESERVED_ARM_NAMES.contains(&name) {
        Err(format!(
            "arms.{name}: the arm name {name:?} is taken by the FMUs' own variables ({}); choose another",
            RESERVED_ARM_NAMES.join(", ")
        ))
    } else {
        Ok(())
    }
}

fn check_identifier(key: &str, name: &str) -> Result<(), String> {
    let mut chars = name.chars();
    let ok = matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        Ok(())
    } else {
        Err(format!(
            "{key} = {name:?}: must be an identifier (letters, digits and _, not starting with a \
             digit), as FMI structured names and C symbols need"
        ))
    }
}

// ---------------------------------------------------------------------------------------
// The user's files.

/// `ROBOT.toml` as written by a user (see the README's "Export your own robot").
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UserFile {
    model: String,
    urdf: String,
    #[serde(default)]
    description: Option<String>,
    arms: toml::Table,
    #[serde(default)]
    motor: MotorSettings,
    #[serde(default)]
    joint: BTreeMap<String, JointSettings>,
    #[serde(default)]
    servo: Servo,
    #[serde(default)]
    solver: Solver,
    #[serde(default)]
    experiment: Experiment,
    #[serde(default)]
    planner: Option<UserPlanner>,
}

#[derive(Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct MotorSettings {
    J: Option<f64>,
    b: Option<f64>,
    K: Option<f64>,
    R: Option<f64>,
    L: Option<f64>,
    N: Option<f64>,
}

#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct JointSettings {
    q0: Option<f64>,
    lock: Option<bool>,
    J: Option<f64>,
    b: Option<f64>,
    K: Option<f64>,
    R: Option<f64>,
    L: Option<f64>,
    N: Option<f64>,
}

impl JointSettings {
    fn motor(&self) -> MotorSettings {
        MotorSettings {
            J: self.J,
            b: self.b,
            K: self.K,
            R: self.R,
            L: self.L,
            N: self.N,
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct UserPlanner {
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

/// Where a message points: a file and, when known, a line.
struct Place<'a> {
    file: &'a str,
    text: &'a str,
}

impl Place<'_> {
    /// `file:line` of the first line containing every needle, or `file`.
    fn at(&self, needles: &[&str]) -> String {
        match self
            .text
            .lines()
            .position(|line| needles.iter().all(|n| line.contains(n)))
        {
            Some(i) => format!("{}:{}", self.file, i + 1),
            None => self.file.to_string(),
        }
    }

    /// `file:line` of the line that sets `key = ...`, or `file`.
    fn key(&self, key: &str) -> String {
        let sets = |line: &str| {
            line.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        };
        match self.text.lines().position(sets) {
            Some(i) => format!("{}:{}", self.file, i + 1),
            None => self.file.to_string(),
        }
    }

    /// A URDF element `<kind name="name"`.
    fn element(&self, kind: &str, name: &str) -> String {
        let quoted = [format!("name=\"{name}\""), format!("name='{name}'")];
        for q in &quoted {
            let here = self.at(&[&format!("<{kind}"), q]);
            if here != self.file {
                return here;
            }
        }
        self.file.to_string()
    }
}

fn toml_error(file: &str, text: &str, e: &toml::de::Error) -> String {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    let mut message = e.message().replace('\n', " ");
    if message.contains("expected") || message.contains("invalid") {
        message.push_str(
            " (a valid line is `key = value`: numbers as 0.5 or 1e-3, text in quotes as \"name\", \
             lists as [0.1, 0.2], tables as [motor])",
        );
    }
    match line {
        Some(l) => format!("{file}:{l}: {message}"),
        None => format!("{file}: {message}"),
    }
}

/// Reads `ROBOT.toml` and the URDF it names; refuses anything the exporter cannot honour.
pub fn load(toml_path: &Path) -> Result<RobotDescription, String> {
    let toml_name = toml_path.display().to_string();
    let text =
        std::fs::read_to_string(toml_path).map_err(|e| format!("{toml_name}: cannot read: {e}"))?;
    let user: UserFile = toml::from_str(&text).map_err(|e| toml_error(&toml_name, &text, &e))?;
    let settings = Place {
        file: &toml_name,
        text: &text,
    };
    let urdf_path = toml_path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&user.urdf);
    let urdf_name = urdf_path.display().to_string();
    let urdf_text = std::fs::read_to_string(&urdf_path).map_err(|e| {
        format!(
            "{}: urdf = {:?}: cannot read {urdf_name}: {e}",
            settings.key("urdf"),
            user.urdf
        )
    })?;
    let urdf = Place {
        file: &urdf_name,
        text: &urdf_text,
    };
    let parsed = urdf_rs::read_from_string(&urdf_text).map_err(|e| {
        let line = xml_error_line(&urdf_text).map_or(String::new(), |l| format!(":{l}"));
        format!(
            "{urdf_name}{line}: not a valid URDF: {} (the URDF format: http://wiki.ros.org/urdf/XML)",
            e.to_string().replace('\n', " ")
        )
    })?;
    let tree = Tree::new(&parsed, &urdf)?;
    let robot = build_robot(&user, &tree, &parsed, &settings, &urdf)?;
    let planner = build_planner(&user, &robot, &settings)?;
    let desc = RobotDescription {
        model: user.model.clone(),
        description: user.description.clone().unwrap_or_else(|| {
            format!(
                "Free-flying robot {} ({} arms, {} joints) with armature-controlled DC motors",
                parsed.name,
                robot.arms.len(),
                robot.n_joints()
            )
        }),
        robot,
        servo: user.servo,
        solver: user.solver,
        experiment: user.experiment,
        planner,
    };
    desc.check_settings()
        .map_err(|e| format!("{}: {e}", settings.file))?;
    let names = FileNames {
        urdf: &urdf,
        settings: &settings,
        tree: &tree,
        robot: &desc.robot,
    };
    desc.robot.validate(&names)?;
    Ok(desc)
}

/// The line of the first XML syntax error, found by reading the text with quick-xml (urdf-rs
/// reports none).
fn xml_error_line(text: &str) -> Option<usize> {
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => return None,
            Ok(_) => {}
            Err(_) => {
                let at = (reader.error_position() as usize).min(text.len());
                return Some(text[..at].matches('\n').count() + 1);
            }
        }
    }
}

/// A URDF link's inertial in some body frame: mass, CM and inertia about that CM.
#[derive(Clone, Copy)]
struct Mass {
    m: f64,
    cm: Vector3<f64>,
    inertia: Matrix3<f64>,
    /// The inertial as written, when no transform touched it (kept bit for bit).
    exact: Option<([f64; 3], Inertia)>,
}

/// A moving body of the merged tree: a root or moving-joint child link plus every link fixed
/// to it.
struct Body {
    /// The URDF link whose frame is the body frame.
    link: String,
    masses: Vec<Mass>,
    /// Fixed-joint descendants without children: `(link, position in the body frame)`.
    leaves: Vec<(String, Vector3<f64>)>,
}

/// A moving joint of the merged tree.
struct MovingJoint {
    name: String,
    parent_body: usize,
    child_body: usize,
    /// The joint frame in the parent body frame, and the URDF origin when it is that.
    origin: Isometry3<f64>,
    exact_origin: Option<Pose>,
    axis: [f64; 3],
    /// A revolute joint's `<limit lower upper>` (none for continuous joints, or `lower >= upper`).
    limits: Option<[f64; 2]>,
}

struct Tree {
    bodies: Vec<Body>,
    joints: Vec<MovingJoint>,
    /// Link name → the line of its element (for messages).
    link_of_body: Vec<String>,
}

fn pose(p: &urdf_rs::Pose) -> Pose {
    Pose {
        xyz: p.xyz.0,
        rpy: p.rpy.0,
    }
}

fn isometry(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(p.translation()),
        UnitQuaternion::from_rotation_matrix(&p.rotation()),
    )
}

fn inertial_mass(link: &urdf_rs::Link, in_body: &Isometry3<f64>, identity: bool) -> Mass {
    let i = &link.inertial;
    let tensor = Inertia {
        xx: i.inertia.ixx,
        yy: i.inertia.iyy,
        zz: i.inertia.izz,
        xy: i.inertia.ixy,
        xz: i.inertia.ixz,
        yz: i.inertia.iyz,
    };
    let origin = pose(&i.origin);
    let untouched = identity && origin.rpy == [0.0; 3];
    let frame = in_body * isometry(&origin);
    let rot = frame.rotation.to_rotation_matrix();
    Mass {
        m: i.mass.value,
        cm: if untouched {
            Vector3::from(origin.xyz)
        } else {
            frame.translation.vector
        },
        inertia: if untouched {
            tensor.matrix()
        } else {
            rot.matrix() * tensor.matrix() * rot.matrix().transpose()
        },
        exact: untouched.then_some((origin.xyz, tensor)),
    }
}

/// Every link's `<inertial>` as typed, before any merging: a fixed child's mass or tensor
/// would otherwise hide inside its parent's.
fn check_inertial(link: &urdf_rs::Link, urdf: &Place) -> Result<(), String> {
    let i = &link.inertial;
    let here = urdf.element("link", &link.name);
    let m = i.mass.value;
    if !(m.is_finite() && m >= 0.0) {
        return Err(format!(
            "{here}: link {}: <mass value=\"{m}\">: must be finite and >= 0",
            link.name
        ));
    }
    let t = &i.inertia;
    let typed = Inertia {
        xx: t.ixx,
        yy: t.iyy,
        zz: t.izz,
        xy: t.ixy,
        xz: t.ixz,
        yz: t.iyz,
    };
    typed.check().map_err(|rule| {
        let parts = ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"].map(String::from);
        format!(
            "{here}: link {}: <inertia ixx=\"{}\" iyy=\"{}\" izz=\"{}\" ixy=\"{}\" ixz=\"{}\" \
             iyz=\"{}\">: {rule}; e.g. {}",
            link.name,
            t.ixx,
            t.iyy,
            t.izz,
            t.ixy,
            t.ixz,
            t.iyz,
            super::triangle_fix(&typed, &parts)
        )
    })
}

/// Mass, CM and inertia about the CM of several inertials in one frame.
fn combine(masses: &[Mass]) -> (f64, [f64; 3], Inertia) {
    let present: Vec<&Mass> = masses
        .iter()
        .filter(|m| m.m != 0.0 || m.inertia != Matrix3::zeros())
        .collect();
    if let [only] = present.as_slice()
        && let Some((cm, inertia)) = only.exact
    {
        return (only.m, cm, inertia);
    }
    if present.is_empty() {
        return (0.0, [0.0; 3], Inertia::diagonal(0.0, 0.0, 0.0));
    }
    let m: f64 = present.iter().map(|p| p.m).sum();
    let cm = if m > 0.0 {
        present.iter().map(|p| p.cm * p.m).sum::<Vector3<f64>>() / m
    } else {
        Vector3::zeros()
    };
    let inertia = present
        .iter()
        .map(|p| {
            let d = p.cm - cm;
            p.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * p.m
        })
        .sum::<Matrix3<f64>>();
    (m, cm.into(), Inertia::from_matrix(&inertia))
}

impl Tree {
    /// Checks the URDF's tree and merges fixed joints into moving bodies.
    fn new(robot: &urdf_rs::Robot, urdf: &Place) -> Result<Tree, String> {
        let mut links: HashMap<&str, &urdf_rs::Link> = HashMap::new();
        for link in &robot.links {
            if links.insert(&link.name, link).is_some() {
                return Err(format!(
                    "{}: link {:?} is defined twice: link names must be unique",
                    urdf.element("link", &link.name),
                    link.name
                ));
            }
            check_inertial(link, urdf)?;
        }
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut parent_of: HashMap<&str, &str> = HashMap::new();
        let mut joint_names = std::collections::HashSet::new();
        for joint in &robot.joints {
            let here = urdf.element("joint", &joint.name);
            if !joint_names.insert(joint.name.as_str()) {
                return Err(format!(
                    "{here}: joint {:?} is defined twice: joint names must be unique",
                    joint.name
                ));
            }
            for (role, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
                if !links.contains_key(link.as_str()) {
                    return Err(format!(
                        "{here}: joint {}: {role} link {link:?} is not defined in the URDF",
                        joint.name
                    ));
                }
            }
            use urdf_rs::JointType::*;
            match joint.joint_type {
                Revolute | Continuous | Fixed => {}
                ref other => {
                    return Err(format!(
                        "{here}: joint {}: type {:?} is not supported: every joint must be \
                         revolute, continuous or fixed (the free-flying base is the root link \
                         itself, it needs no floating joint)",
                        joint.name,
                        format!("{other:?}").to_lowercase()
                    ));
                }
            }
            if let Some(previous) = parent_of.insert(&joint.child.link, &joint.name) {
                return Err(format!(
                    "{here}: link {:?} is the child of joints {previous} and {}: the URDF must be \
                     a tree (a loop or a second parent is not allowed)",
                    joint.child.link, joint.name
                ));
            }
            children.entry(&joint.parent.link).or_default().push(joint);
        }
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|l| !parent_of.contains_key(l))
            .collect();
        let root = match roots.as_slice() {
            [root] => *root,
            [] => {
                return Err(format!(
                    "{}: every link is some joint's child: the joints form a loop; the URDF must \
                     be a tree whose root link is the base",
                    urdf.file
                ));
            }
            many => {
                return Err(format!(
                    "{}: links {} have no parent joint: the URDF must have exactly one root link \
                     (the free-flying base); connect the others with joints",
                    urdf.element("link", many[1]),
                    many.join(", ")
                ));
            }
        };
        let mut tree = Tree {
            bodies: Vec::new(),
            joints: Vec::new(),
            link_of_body: Vec::new(),
        };
        tree.add_body(root, &links, &children);
        let visited: usize = tree.bodies.iter().map(|b| b.masses.len()).sum();
        if visited != robot.links.len() {
            return Err(format!(
                "{}: some links are not reachable from the root link {root}: the joints form a loop",
                urdf.file
            ));
        }
        Ok(tree)
    }

    /// Adds the body of `link` (and recursively what hangs on it); returns its index.
    fn add_body(
        &mut self,
        link: &str,
        links: &HashMap<&str, &urdf_rs::Link>,
        children: &HashMap<&str, Vec<&urdf_rs::Joint>>,
    ) -> usize {
        let index = self.bodies.len();
        self.bodies.push(Body {
            link: link.to_string(),
            masses: Vec::new(),
            leaves: Vec::new(),
        });
        self.link_of_body.push(link.to_string());
        // (link, its frame in the body frame, frame is the body frame itself)
        let mut stack = vec![(link.to_string(), Isometry3::identity(), true)];
        while let Some((name, frame, identity)) = stack.pop() {
            let urdf_link = links[name.as_str()];
            self.bodies[index]
                .masses
                .push(inertial_mass(urdf_link, &frame, identity));
            let kids = children
                .get(name.as_str())
                .map_or(&[][..], |v| v.as_slice());
            if kids.is_empty() && !identity {
                self.bodies[index]
                    .leaves
                    .push((name.clone(), frame.translation.vector));
            }
            for joint in kids {
                let origin = pose(&joint.origin);
                let in_body = frame * isometry(&origin);
                if joint.joint_type == urdf_rs::JointType::Fixed {
                    stack.push((joint.child.link.clone(), in_body, false));
                } else {
                    let child = self.add_body(&joint.child.link, links, children);
                    self.joints.push(MovingJoint {
                        name: joint.name.clone(),
                        parent_body: index,
                        child_body: child,
                        origin: in_body,
                        exact_origin: identity.then_some(origin),
                        axis: joint.axis.xyz.0,
                        limits: (joint.joint_type == urdf_rs::JointType::Revolute
                            && joint.limit.lower < joint.limit.upper)
                            .then_some([joint.limit.lower, joint.limit.upper]),
                    });
                }
            }
        }
        index
    }
}

fn build_robot(
    user: &UserFile,
    tree: &Tree,
    parsed: &urdf_rs::Robot,
    settings: &Place,
    urdf: &Place,
) -> Result<Robot, String> {
    // The base frame is the root frame moved to the base CM.
    let (base_mass, base_cm, base_inertia) = combine(&tree.bodies[0].masses);
    let base_cm = Vector3::from(base_cm);
    let moving: HashMap<&str, usize> = tree
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    if user.arms.is_empty() {
        return Err(format!(
            "{}: [arms] is empty: name at least one arm, e.g. `mission = \"<first joint of its chain>\"`",
            settings.file
        ));
    }
    let mut used = vec![false; tree.joints.len()];
    let mut arms = Vec::new();
    for (arm_name, value) in &user.arms {
        let here = settings.key(arm_name);
        check_identifier(&format!("arms.{arm_name}"), arm_name)
            .and_then(|()| check_arm_name(arm_name))
            .map_err(|e| format!("{here}: {e}"))?;
        let Some(start) = value.as_str() else {
            return Err(format!(
                "{here}: arms.{arm_name} = {value}: must be the name of the URDF joint that starts the arm"
            ));
        };
        let Some(&first) = moving.get(start) else {
            let fixed = parsed.joints.iter().any(|j| j.name == start);
            return Err(if fixed {
                format!(
                    "{here}: arms.{arm_name} = {start:?}: that joint is fixed; an arm starts at a \
                     revolute or continuous joint"
                )
            } else {
                let on_base: Vec<&str> = tree
                    .joints
                    .iter()
                    .filter(|j| j.parent_body == 0)
                    .map(|j| j.name.as_str())
                    .collect();
                format!(
                    "{here}: arms.{arm_name} = {start:?}: {} has no joint of that name; the moving \
                     joints on the base, where an arm can start: {}",
                    urdf.file,
                    on_base.join(", ")
                )
            });
        };
        if tree.joints[first].parent_body != 0 {
            return Err(format!(
                "{here}: arms.{arm_name} = {start:?}: its parent link {} is not on the base (root \
                 link {}): an arm starts at a joint on the base",
                tree.bodies[tree.joints[first].parent_body].link, tree.bodies[0].link
            ));
        }
        let mut chain = vec![first];
        loop {
            let last = tree.joints[*chain.last().expect("non-empty")].child_body;
            let next: Vec<usize> = (0..tree.joints.len())
                .filter(|&k| tree.joints[k].parent_body == last)
                .collect();
            match next.as_slice() {
                [] => break,
                [k] => chain.push(*k),
                many => {
                    let names: Vec<&str> =
                        many.iter().map(|&k| tree.joints[k].name.as_str()).collect();
                    return Err(format!(
                        "{}: link {} of arm {arm_name} carries several moving joints ({}): an arm \
                         is a chain; branched arms are not supported (start every arm on the base)",
                        urdf.element("link", &tree.bodies[last].link),
                        tree.bodies[last].link,
                        names.join(", ")
                    ));
                }
            }
        }
        for &k in &chain {
            if used[k] {
                return Err(format!(
                    "{here}: arms.{arm_name}: joint {} already belongs to another arm",
                    tree.joints[k].name
                ));
            }
            used[k] = true;
        }
        let last_body = &tree.bodies[tree.joints[*chain.last().expect("non-empty")].child_body];
        let tip = match last_body.leaves.as_slice() {
            [] => [0.0; 3],
            [(_, at)] => (*at).into(),
            many => {
                let names: Vec<&str> = many.iter().map(|(n, _)| n.as_str()).collect();
                return Err(format!(
                    "{}: the tip of arm {arm_name} is ambiguous: link {} carries several fixed \
                     leaf links ({}); keep one fixed leaf to mark the tip",
                    urdf.element("link", &last_body.link),
                    last_body.link,
                    names.join(", ")
                ));
            }
        };
        let mut joints = Vec::new();
        for &k in &chain {
            joints.push(build_joint(user, tree, k, base_cm, settings, urdf)?);
        }
        arms.push(Arm {
            name: arm_name.clone(),
            joints,
            tip,
        });
    }
    // the unused joint nearest the base: the one to add to [arms]
    let depth = |mut k: usize| {
        let mut d = 0;
        while let Some(parent) = (0..tree.joints.len())
            .find(|&p| tree.joints[p].child_body == tree.joints[k].parent_body)
        {
            k = parent;
            d += 1;
        }
        d
    };
    if let Some(k) = (0..tree.joints.len())
        .filter(|&k| !used[k])
        .min_by_key(|&k| depth(k))
    {
        let name = &tree.joints[k].name;
        return Err(format!(
            "{}: joint {name} belongs to no arm: every revolute or continuous joint must be in \
             an arm's chain; add the first joint of its chain to [arms] in {}",
            urdf.element("joint", name),
            settings.file
        ));
    }
    for name in user.joint.keys() {
        if !moving.contains_key(name.as_str()) {
            let fixed = parsed.joints.iter().any(|j| &j.name == name);
            return Err(format!(
                "{}: [joint.{name}]: {}",
                settings.at(&[&format!("[joint.{name}]")]),
                if fixed {
                    "that joint is fixed; start angles, locks and motors belong to moving joints"
                        .to_string()
                } else {
                    format!("{} has no joint of that name", urdf.file)
                }
            ));
        }
    }
    Ok(Robot {
        base: Base {
            mass: base_mass,
            inertia: base_inertia,
        },
        arms,
    })
}

fn build_joint(
    user: &UserFile,
    tree: &Tree,
    k: usize,
    base_cm: Vector3<f64>,
    settings: &Place,
    urdf: &Place,
) -> Result<Joint, String> {
    let mj = &tree.joints[k];
    let here = urdf.element("joint", &mj.name);
    let axis = Vector3::from(mj.axis);
    let norm = axis.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return Err(format!(
            "{here}: joint {}: axis {:?} must be a non-zero vector",
            mj.name, mj.axis
        ));
    }
    let axis: [f64; 3] = if norm == 1.0 {
        mj.axis
    } else {
        (axis / norm).into()
    };
    let mut origin = mj.exact_origin.unwrap_or_else(|| {
        let (r, p, y) = mj.origin.rotation.euler_angles();
        Pose {
            xyz: mj.origin.translation.vector.into(),
            rpy: [r, p, y],
        }
    });
    if mj.parent_body == 0 {
        origin.xyz = (Vector3::from(origin.xyz) - base_cm).into();
    }
    let (mass, cm, inertia) = combine(&tree.bodies[mj.child_body].masses);
    let set = user.joint.get(&mj.name);
    let pick = |key: &'static str, of: fn(&MotorSettings) -> Option<f64>| {
        set.and_then(|s| of(&s.motor()))
            .or_else(|| of(&user.motor))
            .ok_or_else(|| {
                format!(
                    "{}: joint {}: motor constant {key} is missing: give it in [motor] (every \
                     joint) or [joint.{}]",
                    settings.file, mj.name, mj.name
                )
            })
    };
    let motor = Motor {
        J: pick("J", |m| m.J)?,
        b: pick("b", |m| m.b)?,
        K: pick("K", |m| m.K)?,
        R: pick("R", |m| m.R)?,
        L: pick("L", |m| m.L)?,
        N: pick("N", |m| m.N)?,
    };
    Ok(Joint {
        name: mj.name.clone(),
        origin,
        axis,
        link: Link { mass, cm, inertia },
        motor,
        q0: set.and_then(|s| s.q0).unwrap_or(0.0),
        lock: set.and_then(|s| s.lock).unwrap_or(false),
        limits: mj.limits,
    })
}

fn build_planner(
    user: &UserFile,
    robot: &Robot,
    settings: &Place,
) -> Result<Option<Planner>, String> {
    let given = user.planner.as_ref();
    let model = given
        .and_then(|p| p.model.clone())
        .unwrap_or_else(|| format!("{}Planner", user.model));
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
            "{}: planner.theta_final.{arm}: absolute link angles are for the paper's planner              (planar two-link arms); give this robot's targets as [planner.q_final] {arm} =              [q1, q2, ...] (joint angles, rad)",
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
                        "{}: planner.q_final.{} = {v}: must be a list of {n} joint angles in rad                          (one per joint of the arm, from the base outwards), e.g. {} = [{}]",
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

/// Names in the user's files, for the exporter's refusals.
struct FileNames<'a> {
    urdf: &'a Place<'a>,
    settings: &'a Place<'a>,
    tree: &'a Tree,
    robot: &'a Robot,
}

impl FileNames<'_> {
    fn link(&self, a: usize, j: usize) -> String {
        let joint = &self.robot.arms[a].joints[j].name;
        let body = self
            .tree
            .joints
            .iter()
            .find(|m| &m.name == joint)
            .map_or(joint.as_str(), |m| {
                self.tree.link_of_body[m.child_body].as_str()
            });
        format!("{}: link {body}", self.urdf.element("link", body))
    }

    fn joint(&self, a: usize, j: usize) -> String {
        let joint = &self.robot.arms[a].joints[j].name;
        format!("{}: joint {joint}", self.urdf.element("joint", joint))
    }
}

impl Names for FileNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let base = &self.tree.bodies[0].link;
        match q {
            Quantity::BaseMass => format!(
                "{}: base link {base}: mass",
                self.urdf.element("link", base)
            ),
            Quantity::BaseInertia => {
                format!(
                    "{}: base link {base}: inertia",
                    self.urdf.element("link", base)
                )
            }
            Quantity::Mount(a) => format!("{}: origin", self.joint(a, 0)),
            Quantity::Origin(a, j) => format!("{}: origin", self.joint(a, j)),
            Quantity::Axis(a, j) => format!("{}: axis", self.joint(a, j)),
            Quantity::LinkMass(a, j) => format!("{}: mass", self.link(a, j)),
            Quantity::LinkCm(a, j) => format!("{}: inertial origin", self.link(a, j)),
            Quantity::LinkInertia(a, j) => format!("{}: inertia", self.link(a, j)),
            Quantity::Motor(a, j, key) => {
                let joint = &self.robot.arms[a].joints[j].name;
                let mut s = self.settings.at(&[&format!("[joint.{joint}]")]);
                if s == self.settings.file {
                    s = self.settings.at(&["[motor]"]);
                }
                let _ = write!(s, ": joint {joint}: motor {key}");
                s
            }
            Quantity::Tip(a) => format!("{}: arm {} tip", self.urdf.file, self.robot.arms[a].name),
            Quantity::StartAngle(a, j) => {
                let joint = &self.robot.arms[a].joints[j].name;
                format!(
                    "{}: [joint.{joint}] q0",
                    self.settings.at(&[&format!("[joint.{joint}]")])
                )
            }
        }
    }

    fn tensor_parts(&self, _: Quantity) -> Vec<String> {
        ["ixx", "iyy", "izz"].map(String::from).to_vec()
    }

    fn hint(&self, quantity: Quantity) -> String {
        match quantity {
            Quantity::LinkMass(..) => " (a massless frame belongs to a fixed joint)".into(),
            _ => String::new(),
        }
    }
}

/// Names in the normalized resource file (messages of an FMU whose resource is bad).
struct ResourceNames<'a>(&'a Robot);

impl Names for ResourceNames<'_> {
    fn name(&self, q: Quantity) -> String {
        let joint = |a: usize, j: usize| {
            format!(
                "{RESOURCE_FILE}: arm {} joint {}",
                self.0.arms[a].name, self.0.arms[a].joints[j].name
            )
        };
        match q {
            Quantity::BaseMass => format!("{RESOURCE_FILE}: base mass"),
            Quantity::BaseInertia => format!("{RESOURCE_FILE}: base inertia"),
            Quantity::Mount(a) | Quantity::Origin(a, 0) => format!("{} origin", joint(a, 0)),
            Quantity::Origin(a, j) => format!("{} origin", joint(a, j)),
            Quantity::Axis(a, j) => format!("{} axis", joint(a, j)),
            Quantity::LinkMass(a, j) => format!("{} link mass", joint(a, j)),
            Quantity::LinkCm(a, j) => format!("{} link cm", joint(a, j)),
            Quantity::LinkInertia(a, j) => format!("{} link inertia", joint(a, j)),
            Quantity::Motor(a, j, key) => format!("{} motor {key}", joint(a, j)),
            Quantity::Tip(a) => format!("{RESOURCE_FILE}: arm {} tip", self.0.arms[a].name),
            Quantity::StartAngle(a, j) => format!("{} q0", joint(a, j)),
        }
    }

    fn tensor_parts(&self, _: Quantity) -> Vec<String> {
        ["xx", "yy", "zz"].map(String::from).to_vec()
    }
}
