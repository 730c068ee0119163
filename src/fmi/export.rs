//! [`export_fmi!`](crate::export_fmi): the instantiate functions of both FMI versions, the only
//! C symbols that need the library's model registry (every other FMI function is a
//! `#[no_mangle]` function of the layer). Invoke it exactly once per cdylib.

/// Emit `fmi2Instantiate`, `fmi3InstantiateModelExchange` and `fmi3InstantiateCoSimulation`
/// serving the models of `$registry: &'static [ModelEntry]` (the instance picks its model by
/// GUID), and re-export the layer's other C functions beside them.
#[macro_export]
macro_rules! export_fmi {
    ($registry:expr) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi_exports {
            #[allow(unused_imports)]
            use super::*;
            use $crate::fmi::fmi2::types::*;
            use $crate::fmi::fmi3::types::*;

            const REGISTRY: &'static [$crate::fmi::ModelEntry] = $registry;

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    $crate::fmi::fmi2::abi::instantiate(
                        REGISTRY,
                        instance_name,
                        fmu_type,
                        guid,
                        resource_location,
                        functions,
                        visible,
                        logging_on,
                    )
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                resource_path: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe {
                    $crate::fmi::fmi3::abi::instantiate_model_exchange(
                        REGISTRY,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        visible,
                        logging_on,
                        instance_environment,
                        log_message,
                    )
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                resource_path: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required_intermediate_variables: *const fmi3ValueReference,
                n_required_intermediate_variables: usize,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    $crate::fmi::fmi3::abi::instantiate_co_simulation(
                        REGISTRY,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        visible,
                        logging_on,
                        event_mode_used,
                        early_return_allowed,
                        required_intermediate_variables,
                        n_required_intermediate_variables,
                        instance_environment,
                        log_message,
                        intermediate_update,
                    )
                }
            }
        }
        pub use fmi_exports::*;
        pub use $crate::fmi::fmi2::abi::*;
        pub use $crate::fmi::fmi3::abi::*;
    };
}
