//! What the version-neutral layer needs to know of an FMI version: its names, how it numbers
//! and spells the variables, its capability flags, its platform folder and its
//! modelDescription.xml writer. `fmi2/` and `fmi3/` implement [`Version`]; the neutral code
//! (instances, documentation, packaging) takes a version as a type parameter and never names
//! one.

use super::model::{ModelDescription, VarType, Variable};

/// A capability flag of `<ModelExchange>` or `<CoSimulation>`: `(attribute, value)`.
pub type Capability = (&'static str, &'static str);

/// One FMI version, as the neutral layer sees it.
pub trait Version: 'static {
    /// "FMI 2.0" or "FMI 3.0", for messages and documentation.
    const NAME: &'static str;
    /// The prefix of the version's function names: "fmi2" or "fmi3".
    const PREFIX: &'static str;
    /// How the version spells "FMU state" in function and argument names: "FMUstate" or
    /// "FMUState".
    const FMU_STATE: &'static str;
    /// What the version calls a model's GUID: "GUID" or "instantiationToken".
    const TOKEN: &'static str;
    /// The instantiate functions' argument that carries the GUID.
    const TOKEN_ARGUMENT: &'static str;
    /// The instantiate functions' argument that locates the resources.
    const RESOURCES_ARGUMENT: &'static str;
    /// The value reference of the independent variable `time` where the version declares it
    /// before the description's variables (FMI 3.0 requires one).
    const TIME_VR: Option<u32>;

    /// The value reference of variable `index` of a description.
    fn value_reference(index: usize, variable: &Variable) -> u32;

    /// The version's element of a base type ("Real", "Float64", ...).
    fn type_name(ty: VarType) -> &'static str;

    /// The `<ModelExchange>` flags; the layer's behaviour must match them exactly.
    fn model_exchange_capabilities() -> Vec<Capability>;

    /// The `<CoSimulation>` flags; the layer's behaviour must match them exactly.
    fn co_simulation_capabilities() -> Vec<Capability>;

    /// The folder under `binaries/` for the machine this runs on.
    fn platform_folder() -> String;

    /// The modelDescription.xml of `desc`, or every problem found in it, one per line.
    fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String>;
}

/// A version for the neutral layer's own tests: FMI 2.0's numbering and names, a stand-in
/// XML that only the shared rules ([`super::xml::check_description`]) guard.
#[cfg(test)]
pub(crate) struct TestVersion;

#[cfg(test)]
impl Version for TestVersion {
    const NAME: &'static str = "FMI test";
    const PREFIX: &'static str = "fmiTest";
    const FMU_STATE: &'static str = "FMUstate";
    const TOKEN: &'static str = "GUID";
    const TOKEN_ARGUMENT: &'static str = "guid";
    const RESOURCES_ARGUMENT: &'static str = "resources";
    const TIME_VR: Option<u32> = None;

    fn value_reference(_index: usize, variable: &Variable) -> u32 {
        variable.vr
    }

    fn type_name(_ty: VarType) -> &'static str {
        "Scalar"
    }

    fn model_exchange_capabilities() -> Vec<Capability> {
        vec![("canGetAndSetFMUstate", "true")]
    }

    fn co_simulation_capabilities() -> Vec<Capability> {
        vec![("canHandleVariableCommunicationStepSize", "true")]
    }

    fn platform_folder() -> String {
        "test-platform".into()
    }

    fn try_model_description_xml(desc: &ModelDescription) -> Result<String, String> {
        let problems = super::xml::check_description(desc);
        if problems.is_empty() {
            Ok(format!("<model id=\"{}\"/>\n", desc.model_identifier))
        } else {
            Err(problems.join("\n"))
        }
    }
}
