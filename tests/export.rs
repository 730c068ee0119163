//! The exporter: both shipped robots export; every kind of bad input is refused with one line
//! naming the file, the element and the rule, and nothing is written.

use std::path::{Path, PathBuf};
use std::process::Command;

use spacerobot_fmu::export::export;
use spacerobot_fmu::fmi::package::cdylib_file_name;
use spacerobot_fmu::robot::description::shipped;

/// The cdylib cargo built with the rlib this test links (see tests/fmi_import.rs).
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent().expect("a directory").join(cdylib_file_name())
}

struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let dir =
            std::env::temp_dir().join(format!("spacerobot-export-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn paper_files() -> (String, String) {
    let read = |f: &str| std::fs::read_to_string(shipped(f)).unwrap();
    (read("paper.toml"), read("paper.urdf"))
}

/// Writes `toml` and `urdf` as paper.toml / paper.urdf into a fresh folder and exports them
/// into its `out/`; returns the refusal and checks that nothing was written.
fn refusal(tag: &str, toml: &str, urdf: &str) -> String {
    let dir = TempDir::new(tag);
    std::fs::write(dir.0.join("paper.toml"), toml).unwrap();
    std::fs::write(dir.0.join("paper.urdf"), urdf).unwrap();
    let out = dir.0.join("out");
    let err = match export(&dir.0.join("paper.toml"), &out, &cdylib()) {
        Ok(_) => panic!("{tag}: accepted"),
        Err(e) => e,
    };
    let written: Vec<_> = std::fs::read_dir(&out)
        .map(|d| d.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    assert!(written.is_empty(), "{tag}: wrote {written:?}");
    assert!(!err.contains('\n'), "{tag}: not one line: {err}");
    err
}

fn assert_mentions(tag: &str, err: &str, needles: &[&str]) {
    for n in needles {
        assert!(err.contains(n), "{tag}: {n:?} missing in: {err}");
    }
}

/// A bad TOML refused with these words in the message.
fn refuses_toml(tag: &str, edit: impl Fn(&str) -> String, needles: &[&str]) {
    let (toml, urdf) = paper_files();
    let edited = edit(&toml);
    assert_ne!(edited, toml, "{tag}: the edit changed nothing");
    let err = refusal(tag, &edited, &urdf);
    assert_mentions(tag, &err, needles);
}

/// A bad URDF refused with these words in the message.
fn refuses_urdf(tag: &str, edit: impl Fn(&str) -> String, needles: &[&str]) {
    let (toml, urdf) = paper_files();
    let edited = edit(&urdf);
    assert_ne!(edited, urdf, "{tag}: the edit changed nothing");
    let err = refusal(tag, &toml, &edited);
    assert_mentions(tag, &err, needles);
}

#[test]
fn both_shipped_robots_export() {
    let dir = TempDir::new("shipped");
    let paper = export(&shipped("paper.toml"), &dir.0, &cdylib()).unwrap();
    let names: Vec<_> = paper
        .written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["SpaceRobot.fmu", "PolynomialPlanner.fmu"]);
    let servicer = export(&shipped("example3d.toml"), &dir.0, &cdylib()).unwrap();
    assert_eq!(
        servicer.written,
        [
            dir.0.join("Servicer.fmu"),
            dir.0.join("ServicerPlanner.fmu")
        ]
    );
    for f in [
        "SpaceRobot.fmu",
        "PolynomialPlanner.fmu",
        "Servicer.fmu",
        "ServicerPlanner.fmu",
    ] {
        assert!(dir.0.join(f).is_file());
    }
    let leftovers: Vec<_> = std::fs::read_dir(&dir.0)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "partial"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn malformed_files_are_refused_with_their_line() {
    refuses_toml(
        "toml-syntax",
        |t| t.replace("urdf = \"paper.urdf\"", "urdf = [\"paper.urdf\""),
        &["paper.toml:5:", "expected `,`"],
    );
    refuses_toml(
        "toml-unquoted",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "mission = mission_shoulder",
            )
        },
        &[
            "string values must be quoted",
            "(a valid line is `key = value`: numbers as 0.5 or 1e-3, text in quotes as \"name\", \
             lists as [0.1, 0.2], tables as [motor])",
        ],
    );
    refuses_urdf(
        "urdf-syntax",
        |u| {
            u.replace(
                "</link>\n\n  <joint name=\"mission_shoulder\"",
                "\n\n  <joint name=\"mission_shoulder\"",
            )
        },
        &["paper.urdf:", "not a valid URDF"],
    );
    refuses_urdf(
        "urdf-value",
        |u| u.replacen("<mass value=\"4\"/>", "<mass value=\"four\"/>", 1),
        &["paper.urdf", "not a valid URDF"],
    );
}

/// Every `<inertial>` is checked as typed, before fixed joints merge it: a negative mass on a
/// fixed child (merged into its parent) and a non-physical tensor on a moving link.
#[test]
fn inertials_are_checked_as_typed_before_merging() {
    refuses_urdf(
        "merged-negative-mass",
        |u| {
            u.replace(
                "<link name=\"mission_gripper\"/>",
                "<link name=\"mission_gripper\"><inertial><mass value=\"-0.1\"/>\
                 <inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>\
                 </inertial></link>",
            )
        },
        &[
            "paper.urdf:48:",
            "link mission_gripper: <mass value=\"-0.1\">: must be finite and >= 0",
        ],
    );
    refuses_urdf(
        "moving-bad-tensor",
        |u| {
            u.replacen(
                "<inertia ixx=\"0.03\" iyy=\"0.03\" izz=\"0.03\"",
                "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.03\"",
                1,
            )
        },
        &[
            "paper.urdf:22:",
            "link mission_link1: <inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.03\"",
            "triangle inequality",
        ],
    );
}

/// Motor constants that overflow the model (`N² J`) are refused at export with the FMU's own
/// message, not at the FMU's `fmi2DoStep` (a huge `K` alone overflows nothing at rest: the FMU
/// runs its defaults, and export accepts it).
#[test]
fn overflowing_motor_constants_are_refused_at_export() {
    for key in ["J", "N"] {
        refuses_toml(
            &format!("overflow-{key}"),
            |t| {
                let start = t.find("[motor]").unwrap();
                let line = t[start..]
                    .lines()
                    .find(|l| l.starts_with(&format!("{key} =")))
                    .unwrap();
                t.replacen(line, &format!("{key} = 1e308"), 1)
            },
            &[
                "paper.toml: the robot FMU would refuse its own defaults:",
                "N² J must stay finite",
            ],
        );
    }
}

#[test]
fn missing_files_are_refused() {
    let dir = TempDir::new("missing");
    let err = export(&dir.0.join("nothing.toml"), &dir.0, &cdylib()).unwrap_err();
    assert_mentions("toml", &err, &["nothing.toml", "cannot read"]);
    refuses_toml(
        "urdf-missing",
        |t| t.replace("urdf = \"paper.urdf\"", "urdf = \"other.urdf\""),
        &["paper.toml:4:", "other.urdf", "cannot read"],
    );
}

#[test]
fn unknown_keys_are_refused() {
    refuses_toml(
        "top-level",
        |t| {
            t.replace(
                "model = \"SpaceRobot\"",
                "model = \"SpaceRobot\"\ncolour = \"red\"",
            )
        },
        &["paper.toml:4:", "unknown field `colour`"],
    );
    refuses_toml(
        "in-joint",
        |t| {
            t.replace(
                "q0 = 0.5235987755982988\n",
                "q0 = 0.5235987755982988\ndamping = 1.0\n",
            )
        },
        &["paper.toml:", "unknown field `damping`"],
    );
    refuses_toml(
        "in-motor",
        |t| t.replace("N = 1.0", "N = 1.0\nKt = 0.01"),
        &["unknown field `Kt`"],
    );
}

#[test]
fn unknown_joint_and_arm_names_are_refused() {
    refuses_toml(
        "joint-table",
        |t| t.replace("[joint.mission_elbow]", "[joint.mission_wrist]"),
        &[
            "paper.toml:",
            "[joint.mission_wrist]",
            "no joint of that name",
        ],
    );
    refuses_toml(
        "arm-start",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "mission = \"mision_shoulder\"",
            )
        },
        &[
            "paper.toml:",
            "arms.mission",
            "\"mision_shoulder\"",
            "no joint of that name; the moving joints on the base, where an arm can start: \
             mission_shoulder, balance_shoulder",
        ],
    );
    refuses_toml(
        "arm-on-fixed",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "mission = \"mission_tip\"",
            )
        },
        &[
            "arms.mission",
            "fixed",
            "starts at a revolute or continuous joint",
        ],
    );
    refuses_toml(
        "arm-not-on-base",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "mission = \"mission_elbow\"",
            )
        },
        &[
            "arms.mission",
            "not on the base",
            "starts at a joint on the base",
        ],
    );
    refuses_toml(
        "planner-arm",
        |t| t.replace("balance = [2.443", "balence = [2.443"),
        &["planner.theta_final.balence", "no arm balence"],
    );
}

#[test]
fn unsupported_joint_types_are_refused_at_their_line() {
    for kind in ["prismatic", "planar", "floating"] {
        let err = {
            let (toml, urdf) = paper_files();
            let edited = urdf.replace(
                "<joint name=\"mission_elbow\" type=\"continuous\">",
                &format!("<joint name=\"mission_elbow\" type=\"{kind}\">"),
            );
            refusal(kind, &toml, &edited)
        };
        let line = paper_files()
            .1
            .lines()
            .position(|l| l.contains("<joint name=\"mission_elbow\""))
            .unwrap()
            + 1;
        assert_mentions(
            kind,
            &err,
            &[
                &format!("paper.urdf:{line}:"),
                "mission_elbow",
                &format!("type \"{kind}\" is not supported"),
                "revolute, continuous or fixed",
            ],
        );
    }
}

#[test]
fn a_joint_in_no_arm_is_refused() {
    refuses_toml(
        "no-arm",
        |t| t.replace("balance = \"balance_shoulder\"\n", ""),
        &[
            "paper.urdf:",
            "joint balance_shoulder belongs to no arm",
            "add the first joint",
        ],
    );
}

#[test]
fn loops_and_second_roots_are_refused() {
    refuses_urdf(
        "second-parent",
        |u| {
            u.replace(
                "<parent link=\"mission_link2\"/>\n    <child link=\"mission_gripper\"/>",
                "<parent link=\"mission_link2\"/>\n    <child link=\"balance_link1\"/>",
            )
        },
        &["paper.urdf:", "balance_link1", "must be a tree"],
    );
    refuses_urdf(
        "loop",
        |u| {
            u.replace(
                "<link name=\"balance_gripper\"/>",
                "<link name=\"balance_gripper\"/>\n  <joint name=\"closing\" type=\"fixed\">\n    \
                 <parent link=\"balance_gripper\"/>\n    <child link=\"base\"/>\n  </joint>",
            )
        },
        &["paper.urdf", "loop", "must be a tree"],
    );
    refuses_urdf(
        "two-roots",
        |u| {
            u.replace(
                "<link name=\"balance_gripper\"/>",
                "<link name=\"balance_gripper\"/>\n  <link name=\"spare\"/>",
            )
        },
        &["paper.urdf:", "exactly one root link", "spare"],
    );
}

#[test]
fn non_physical_inertia_is_refused_with_the_fix() {
    refuses_urdf(
        "not-psd",
        |u| {
            u.replacen(
                "ixx=\"0.03\" iyy=\"0.03\" izz=\"0.03\" ixy=\"0\"",
                "ixx=\"0.03\" iyy=\"0.03\" izz=\"0.03\" ixy=\"0.05\"",
                1,
            )
        },
        &[
            "paper.urdf:",
            "link mission_link1",
            "inertia",
            "positive semi-definite",
        ],
    );
    refuses_urdf(
        "triangle",
        |u| {
            u.replacen(
                "ixx=\"0.4\" iyy=\"0.4\" izz=\"0.4\"",
                "ixx=\"0.4\" iyy=\"0.4\" izz=\"300\"",
                1,
            )
        },
        &[
            "paper.urdf:",
            "link base: <inertia ixx=\"0.4\" iyy=\"0.4\" izz=\"300\"",
            "triangle inequality",
            "raise ixx and iyy with izz, or lower izz",
        ],
    );
    refuses_urdf(
        "massless",
        |u| {
            u.replacen(
                "<mass value=\"0.2942\"/>\n      <inertia ixx=\"0.02\" iyy=\"0.02\" izz=\"0.02\"",
                "<mass value=\"0\"/>\n      <inertia ixx=\"0\" iyy=\"0\" izz=\"0\"",
                1,
            )
        },
        &[
            "paper.urdf:",
            "link mission_link2",
            "mass = 0",
            "fixed joint",
        ],
    );
}

#[test]
fn names_that_are_not_fmi_structured_names_are_refused() {
    refuses_toml(
        "arm-name",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "mission-arm = \"mission_shoulder\"",
            )
        },
        &["arms.mission-arm", "must be an identifier"],
    );
    refuses_toml(
        "reserved-arm-name",
        |t| {
            t.replace(
                "mission = \"mission_shoulder\"",
                "base = \"mission_shoulder\"",
            )
        },
        &["arms.base", "taken by the FMUs' own variables"],
    );
    refuses_toml(
        "model-name",
        |t| t.replace("model = \"SpaceRobot\"", "model = \"Space Robot\""),
        &["model = \"Space Robot\"", "must be an identifier"],
    );
}

#[test]
fn missing_motor_constants_are_refused() {
    refuses_toml(
        "no-K",
        |t| t.replace("K = 0.01\n", ""),
        &["motor constant K is missing", "[motor]"],
    );
}

#[test]
fn the_command_line_refuses_in_one_line_and_exits_non_zero() {
    let dir = TempDir::new("cli");
    let (toml, urdf) = paper_files();
    std::fs::write(
        dir.0.join("paper.toml"),
        toml.replace("[joint.mission_elbow]", "[joint.nope]"),
    )
    .unwrap();
    std::fs::write(dir.0.join("paper.urdf"), urdf).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_spacerobot-fmu"))
        .args(["export", "paper.toml", "--out", "out", "--lib"])
        .arg(cdylib())
        .current_dir(&dir.0)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("spacerobot-fmu: paper.toml:"),
        "{stderr}"
    );
    assert!(!Path::new(&dir.0.join("out")).exists());
}
