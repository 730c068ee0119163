//! FMI 3.0, Model Exchange and Co-Simulation in one FMU: the C types ([`types`]), the state
//! machine ([`machine`]), the 75 C functions ([`abi`], with the two instantiate functions from
//! [`export`]), the modelDescription.xml ([`xml`]) and [`Fmi3`], what the version-neutral layer
//! ([`crate::fmi`]) needs to know of FMI 3.0, from the same declarations as FMI 2.0. Imports the
//! neutral layer, never FMI 2.0.
//!
//! Naming: the same scalar variables with the same names as FMI 2.0 (no arrays), so that a
//! model, its documentation and a master's connections read the same in both versions. Value
//! references are unique across types (FMI 3.0 requires it): `time`, the independent variable
//! FMI 3.0 requires, is 0, and the description's variables follow from 1 in their order.

pub mod abi;
pub mod export;
pub mod machine;
pub mod types;
pub mod xml;

use crate::fmi::model::{ModelDescription, VarType, Variable};
use crate::fmi::version::{Capability, Version};

/// FMI 3.0 as the version-neutral layer sees it.
pub struct Fmi3;

impl Version for Fmi3 {
    const NAME: &'static str = "FMI 3.0";
    const PREFIX: &'static str = "fmi3";
    const FMU_STATE: &'static str = "FMUState";
    const TOKEN: &'static str = "instantiationToken";
    const TOKEN_ARGUMENT: &'static str = "instantiationToken";
    const RESOURCES_ARGUMENT: &'static str = "resourcePath";
    const TIME_VR: Option<u32> = Some(TIME_VR);

    fn value_reference(index: usize, _variable: &Variable) -> u32 {
        value_reference(index)
    }

    fn type_name(ty: VarType) -> &'static str {
        type_name(ty)
    }

    fn model_exchange_capabilities() -> Vec<Capability> {
        me_capabilities()
    }

    fn co_simulation_capabilities() -> Vec<Capability> {
        cs_capabilities()
    }

    /// FMI 3.0, section 2.5: `<arch>-<sys>`, e.g. `x86_64-linux`, `aarch64-darwin`.
    fn platform_folder() -> String {
        let arch = match std::env::consts::ARCH {
            "x86" => "x86",
            "arm" => "aarch32",
            other => other,
        };
        let os = match std::env::consts::OS {
            "macos" => "darwin",
            other => other,
        };
        format!("{arch}-{os}")
    }

    fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String> {
        xml::try_model_description_xml(desc)
    }
}

/// The value reference of `time`.
pub const TIME_VR: u32 = 0;

/// The FMI 3.0 value reference of variable `index` of a description.
pub fn value_reference(index: usize) -> u32 {
    index as u32 + 1
}

/// The FMI 3.0 element of a base type.
pub fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The capability flags common to `<ModelExchange>` and `<CoSimulation>`.
const COMMON_CAPABILITIES: &[Capability] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("providesPerElementDependencies", "false"),
];

/// `<ModelExchange>`: `needsCompletedIntegratorStep="true"` (the robot unwraps its base yaw in
/// fmi3CompletedIntegratorStep; for the other models the call does nothing).
pub fn me_capabilities() -> Vec<Capability> {
    let mut flags = COMMON_CAPABILITIES.to_vec();
    flags.extend([
        ("needsCompletedIntegratorStep", "true"),
        ("providesEvaluateDiscreteStates", "false"),
    ]);
    flags
}

/// `<CoSimulation>`: variable steps, no Event Mode, no early return, no intermediate update,
/// no output derivatives.
pub fn cs_capabilities() -> Vec<Capability> {
    let mut flags = COMMON_CAPABILITIES.to_vec();
    flags.extend([
        ("canHandleVariableCommunicationStepSize", "true"),
        ("maxOutputDerivativeOrder", "0"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
        ("providesEvaluateDiscreteStates", "false"),
    ]);
    flags
}

#[cfg(test)]
mod tests;
