//! [`export_fmi3!`](crate::export_fmi3): `fmi3InstantiateModelExchange` and
//! `fmi3InstantiateCoSimulation`, the only FMI 3.0 C symbols that need the library's model
//! registry (every other one is a `#[no_mangle]` function of [`super::abi`]). Invoke it exactly
//! once per cdylib.

/// Emit `fmi3InstantiateModelExchange` and `fmi3InstantiateCoSimulation` serving the models of
/// `$registry: &'static [ModelEntry]` (the instance picks its model by instantiation token),
/// and re-export the other FMI 3.0 C functions beside them.
#[macro_export]
macro_rules! export_fmi3 {
    ($registry:expr) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi3_exports {
            #[allow(unused_imports)]
            use super::*;
            use $crate::fmi::fmi3::types::*;

            const REGISTRY: &'static [$crate::fmi::ModelEntry] = $registry;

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
        pub use fmi3_exports::*;
        pub use $crate::fmi::fmi3::abi::*;
    };
}
