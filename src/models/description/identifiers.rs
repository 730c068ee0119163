//! The names a description gives its FMUs: the modelIdentifiers and the arm names that
//! prefix the FMI variable names must be identifiers (structured names and C symbols), and an
//! arm may not take a name the FMUs' own variables use. Imports nothing.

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

/// An arm's name: an identifier that no FMU variable outside the arm starts with.
pub(super) fn check_arm_name(name: &str) -> Result<(), String> {
    check_identifier(&format!("arms.{name}"), name)?;
    if RESERVED_ARM_NAMES.contains(&name) {
        Err(format!(
            "arms.{name}: the arm name {name:?} is taken by the FMUs' own variables ({}); choose another",
            RESERVED_ARM_NAMES.join(", ")
        ))
    } else {
        Ok(())
    }
}

/// `name`, the value of `key`, is a C identifier.
pub(super) fn check_identifier(key: &str, name: &str) -> Result<(), String> {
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
