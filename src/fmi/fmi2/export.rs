//! [`export_fmi2!`](crate::export_fmi2): `fmi2Instantiate`, the only FMI 2.0 C symbol that
//! needs the library's model registry (every other one is a `#[no_mangle]` function of
//! [`super::abi`]). Invoke it exactly once per cdylib.

/// Emit `fmi2Instantiate` serving the models of `$registry: &'static [ModelEntry]` (the
/// instance picks its model by GUID), and re-export the other FMI 2.0 C functions beside it.
#[macro_export]
macro_rules! export_fmi2 {
    ($registry:expr) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_exports {
            #[allow(unused_imports)]
            use super::*;
            use $crate::fmi::fmi2::types::*;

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
        }
        pub use fmi2_exports::*;
        pub use $crate::fmi::fmi2::abi::*;
    };
}
