//! The description's two readers of `ROBOT.toml` agree, and the normalized resource reads
//! back as written.

use super::{RobotDescription, load};
use crate::robot::description::{self as robot_description, shipped};

#[test]
fn the_robot_keys_and_the_settings_keys_read_the_same_file() {
    for file in ["paper.toml", "example3d.toml"] {
        let desc = load(&shipped(file)).unwrap();
        let robot = robot_description::load(&shipped(file)).unwrap().robot;
        assert_eq!(desc.robot, robot, "{file}");
    }
}

#[test]
fn the_resource_reads_back_as_written() {
    for file in ["paper.toml", "example3d.toml"] {
        let desc = load(&shipped(file)).unwrap();
        let text = desc.to_resource();
        let back = RobotDescription::from_resource(&text).unwrap();
        assert_eq!(back, desc, "{file}");
        assert_eq!(back.to_resource(), text, "{file}");
    }
}

/// `ROBOT.toml` text in a fresh folder beside a copy of the shipped URDF it names; loaded.
fn load_text(tag: &str, text: &str, urdf: &str) -> Result<RobotDescription, String> {
    let dir = std::env::temp_dir().join(format!("spacerobot-desc-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(shipped(urdf), dir.join(urdf)).unwrap();
    std::fs::write(dir.join("robot.toml"), text).unwrap();
    let result = load(&dir.join("robot.toml"));
    let _ = std::fs::remove_dir_all(&dir);
    result
}

#[test]
fn the_general_planners_target_refusals_read_as_one_sentence() {
    let text = std::fs::read_to_string(shipped("example3d.toml")).unwrap();
    let theta = text.replace(
        "[planner.q_final]",
        "[planner.theta_final]\ngrapple = [0.1, 0.2]\n\n[planner.q_final]",
    );
    let short = text.replace("grapple = [0.3, -0.6, 1.5, 0.0]", "grapple = [0.3]");
    for (tag, edited, words) in [
        (
            "theta",
            theta,
            "are for the paper's planner (planar two-link arms); give",
        ),
        (
            "short",
            short,
            "joint angles in rad (one per joint of the arm",
        ),
    ] {
        let err = load_text(tag, &edited, "example3d.urdf").unwrap_err();
        assert!(err.contains(words), "{tag}: {err}");
        assert!(!err.contains("  "), "{tag}: {err}");
    }
}
