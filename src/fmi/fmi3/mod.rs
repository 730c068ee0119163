//! FMI 3.0, Model Exchange and Co-Simulation in one FMU: the C types ([`types`]), the state
//! machine ([`machine`]), the 75 C functions ([`abi`]) and the modelDescription.xml ([`xml`]),
//! from the same declarations as FMI 2.0.
//!
//! Naming: the same scalar variables with the same names as FMI 2.0 (no arrays), so that a
//! model, its documentation and a master's connections read the same in both versions. Value
//! references are unique across types (FMI 3.0 requires it): `time`, the independent variable
//! FMI 3.0 requires, is 0, and the description's variables follow from 1 in their order.

pub mod abi;
pub mod machine;
pub mod types;
pub mod xml;

use crate::fmi::model::VarType;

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
const COMMON_CAPABILITIES: &[(&str, &str)] = &[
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
pub fn me_capabilities() -> Vec<(&'static str, &'static str)> {
    let mut flags = COMMON_CAPABILITIES.to_vec();
    flags.extend([
        ("needsCompletedIntegratorStep", "true"),
        ("providesEvaluateDiscreteStates", "false"),
    ]);
    flags
}

/// `<CoSimulation>`: variable steps, no Event Mode, no early return, no intermediate update,
/// no output derivatives.
pub fn cs_capabilities() -> Vec<(&'static str, &'static str)> {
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
