//! A generic FMI layer for FMI 2.0 and FMI 3.0, each with Co-Simulation and Model Exchange. A
//! model implements [`model::Model`] (usually through the declarations of [`variables`]) and
//! describes itself with a [`model::ModelDescription`]; the layer supplies the C functions,
//! the state machines, the checks, logging, FMU state serialization and the
//! modelDescription.xml of both versions. It knows nothing about robots.
//!
//! - This module and its direct children are version-neutral: the model trait and the
//!   variable declarations, units, the FMU-state byte format, logging, the instance and the
//!   common frame of every entry point (with the C functions whose work is the same in both
//!   versions), the shared XML rules, packaging and documentation. They never import a
//!   version: what they need of one is the [`version::Version`] trait, taken as a type
//!   parameter.
//! - [`fmi2`] and [`fmi3`]: per version the C types, the state machine (its modes and each
//!   function's rule), the C functions and the modelDescription.xml writer; each implements
//!   [`version::Version`].
//!
//! The C functions are `#[no_mangle]` functions of the layer; only the instantiate functions
//! need the library's model registry and come from each version's macro,
//! [`export_fmi2!`](crate::export_fmi2) and [`export_fmi3!`](crate::export_fmi3).

pub mod calls;
pub mod documentation;
pub mod entry;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod functions;
pub mod instance;
pub mod log;
pub mod model;
pub mod package;
pub mod status;
pub mod units;
pub mod variables;
pub mod version;
pub mod xml;

pub use model::*;
pub use status::Status;
pub use variables::{Declaration, DeclaredFactory, DeclaredModel};

/// The GUID of a model: a name-based UUID (v5) of its whole description, so that any change
/// of the variable table or defaults gives a new GUID and an old binary refuses a new XML.
/// FMI 3.0 uses it as the instantiation token.
pub fn guid(description: &ModelDescription) -> String {
    let namespace = uuid::Uuid::from_bytes(*b"spacerobot-fmu\x00\x02");
    let id = uuid::Uuid::new_v5(&namespace, format!("{description:?}").as_bytes());
    format!("{{{id}}}")
}

/// Log categories of the layer itself, declared in every modelDescription.xml before the
/// model's own. Errors are always logged, whatever fmi2SetDebugLogging / fmi3SetDebugLogging
/// say.
pub const LAYER_LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: illegal calls, bad arguments, refused values",
    ),
    ("logStatusWarning", "Warnings"),
    ("logStatusFatal", "Fatal errors (a panic inside the FMU)"),
    ("logCalls", "Every FMI function call with its arguments"),
];
