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
