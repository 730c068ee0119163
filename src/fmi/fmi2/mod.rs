//! FMI 2.0, Model Exchange and Co-Simulation in one FMU: the C types ([`types`]), the state
//! machine ([`machine`]), the 44 C functions ([`abi`]) and the modelDescription.xml ([`xml`]).
//! Everything version-neutral lives in [`crate::fmi`].

pub mod abi;
pub mod machine;
pub mod types;
pub mod xml;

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

/// The `<ModelExchange>` capability flags. `completedIntegratorStepNotNeeded="false"`: the
/// importer calls fmi2CompletedIntegratorStep after every accepted step (the robot unwraps
/// its base yaw there; for the other models the call does nothing).
pub const ME_CAPABILITIES: &[(&str, &str)] = &[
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
