//! FMI 2.0, Model Exchange and Co-Simulation in one FMU: the C types ([`types`]), the state
//! machine ([`machine`]), the 44 C functions ([`abi`], with `fmi2Instantiate` from
//! [`export`]), the modelDescription.xml ([`xml`]) and [`Fmi2`], what the version-neutral layer
//! ([`crate::fmi`]) needs to know of FMI 2.0. Imports the neutral layer, never FMI 3.0.

pub mod abi;
pub mod export;
pub mod machine;
pub mod types;
pub mod xml;

use crate::fmi::model::{ModelDescription, VarType, Variable};
use crate::fmi::version::{Capability, Version};

/// FMI 2.0 as the version-neutral layer sees it.
pub struct Fmi2;

impl Version for Fmi2 {
    const NAME: &'static str = "FMI 2.0";
    const PREFIX: &'static str = "fmi2";
    const FMU_STATE: &'static str = "FMUstate";
    const TOKEN: &'static str = "GUID";
    const TOKEN_ARGUMENT: &'static str = "fmuGUID";
    const RESOURCES_ARGUMENT: &'static str = "fmuResourceLocation";
    const TIME_VR: Option<u32> = None;

    /// The description's own value references, unique per base type.
    fn value_reference(_index: usize, variable: &Variable) -> u32 {
        variable.vr
    }

    fn type_name(ty: VarType) -> &'static str {
        type_name(ty)
    }

    fn model_exchange_capabilities() -> Vec<Capability> {
        ME_CAPABILITIES.to_vec()
    }

    fn co_simulation_capabilities() -> Vec<Capability> {
        CS_CAPABILITIES.to_vec()
    }

    /// FMI 2.0, section 2.3: `linux64`, `darwin64`, `win64`, ...
    fn platform_folder() -> String {
        let folder = match (std::env::consts::OS, std::env::consts::ARCH) {
            ("linux", "x86_64" | "aarch64") => "linux64",
            ("linux", _) => "linux32",
            ("macos", _) => "darwin64",
            ("windows", "x86_64" | "aarch64") => "win64",
            ("windows", _) => "win32",
            (os, _) => os,
        };
        folder.to_string()
    }

    fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String> {
        xml::try_model_description_xml(desc)
    }
}

/// The FMI 2.0 element of a base type.
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The `<CoSimulation>` capability flags. The layer's behaviour must match them exactly
/// (e.g. `canInterpolateInputs="false"`: fmi2SetRealInputDerivatives is refused).
pub const CS_CAPABILITIES: &[Capability] = &[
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

/// The `<ModelExchange>` capability flags. `completedIntegratorStepNotNeeded="false"`: the
/// importer calls fmi2CompletedIntegratorStep after every accepted step (the robot unwraps
/// its base yaw there; for the other models the call does nothing).
pub const ME_CAPABILITIES: &[Capability] = &[
    ("needsExecutionTool", "false"),
    ("completedIntegratorStepNotNeeded", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

#[cfg(test)]
mod tests;
