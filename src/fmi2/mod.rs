//! A generic FMI 2.0 Co-Simulation layer. A model implements [`model::Model`] and describes
//! itself with a [`model::ModelDescription`]; this module supplies the 34 C functions, the
//! state machine, the checks, logging, FMU state serialization and the modelDescription.xml.
//! It knows nothing about robots.

pub mod documentation;
pub mod model;
pub mod package;
pub mod units;
pub mod variables;
pub mod xml;

pub use model::*;
pub use variables::{Declaration, DeclaredFactory, DeclaredModel};

/// The GUID of a model: a name-based UUID (v5) of its whole description, so that any change
/// of the variable table or defaults gives a new GUID and an old binary refuses a new XML.
pub fn guid(description: &ModelDescription) -> String {
    let namespace = uuid::Uuid::from_bytes(*b"spacerobot-fmu\x00\x02");
    let id = uuid::Uuid::new_v5(&namespace, format!("{description:?}").as_bytes());
    format!("{{{id}}}")
}

/// Log categories of the layer itself, declared in every modelDescription.xml before the
/// model's own. Errors are always logged, whatever `fmi2SetDebugLogging` says.
pub const LAYER_LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: illegal calls, bad arguments, refused values",
    ),
    ("logStatusWarning", "Warnings"),
    ("logStatusFatal", "Fatal errors (a panic inside the FMU)"),
    ("logCalls", "Every FMI function call with its arguments"),
];

/// The `<CoSimulation>` capability flags. The layer's behaviour must match them exactly
/// (e.g. `canInterpolateInputs="false"`: fmi2SetRealInputDerivatives is refused).
pub const CS_CAPABILITIES: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "false"),
    ("maxOutputDerivativeOrder", "0"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

pub mod abi;
pub mod export;
pub mod instance;
pub mod log;
pub mod state;

#[cfg(test)]
mod tests;
