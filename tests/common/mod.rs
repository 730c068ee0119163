//! An FMU instance of a robot description driven through the exported C functions, for the
//! integration tests (its log messages recorded).

#![allow(dead_code)] // each test file uses a part

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use spacerobot_fmu::fmi::fmi2::abi::instantiate_with_sink;
use spacerobot_fmu::fmi::fmi2::types::{fmi2CoSimulation, fmi2Component};
use spacerobot_fmu::fmi::{ModelDescription, ModelFactory, Status, guid};
use spacerobot_fmu::models::description::{RobotDescription, load};
use spacerobot_fmu::models::{self as dll, polynomial_planner, space_robot};
use spacerobot_fmu::robot::description::{RESOURCE_FILE, shipped};

pub fn shipped_robot(file: &str) -> RobotDescription {
    load(&shipped(file)).expect("a shipped robot loads")
}

/// The cdylib of this crate built together with the rlib a test links: cargo leaves it in
/// `<target>/<profile>/deps/`, beside the test executable.
pub fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let lib = exe
        .parent()
        .expect("test executable has a directory")
        .join(spacerobot_fmu::fmi::package::cdylib_file_name());
    assert!(lib.is_file(), "{} is missing", lib.display());
    lib
}

pub struct TempDir(pub PathBuf);

impl TempDir {
    pub fn new(tag: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("spacerobot-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub struct Fmu {
    pub c: fmi2Component,
    pub vr: HashMap<String, u32>,
    pub messages: Arc<Mutex<Vec<String>>>,
    _resources: TempDir,
}

/// Which FMU of a robot description.
#[derive(Clone, Copy, PartialEq)]
pub enum Kind {
    Robot,
    Planner,
}

impl Fmu {
    /// An instance of the robot (or planner) FMU of `desc`, its description written to a
    /// resources folder of its own.
    pub fn new(desc: &RobotDescription, kind: Kind, tag: &str) -> Fmu {
        Fmu::of_type(desc, kind, tag, fmi2CoSimulation)
    }

    /// An instance of `fmu_type` (fmi2CoSimulation or fmi2ModelExchange).
    pub fn of_type(desc: &RobotDescription, kind: Kind, tag: &str, fmu_type: i32) -> Fmu {
        let resources = TempDir::new(tag);
        std::fs::write(resources.0.join(RESOURCE_FILE), desc.to_resource()).unwrap();
        let description: ModelDescription = match kind {
            Kind::Robot => space_robot::factory(desc).description().clone(),
            Kind::Planner => polynomial_planner::factory(desc)
                .unwrap()
                .description()
                .clone(),
        };
        let messages: Arc<Mutex<Vec<String>>> = Arc::default();
        let sink_messages = messages.clone();
        let instance = instantiate_with_sink(
            dll::ALL,
            Some(tag),
            fmu_type,
            Some(&guid(&description)),
            Some(&format!("file://{}", resources.0.display())),
            false,
            false,
            Box::new(move |_, _, m| sink_messages.lock().unwrap().push(m.to_string())),
        )
        .expect("instantiates");
        Fmu {
            c: Box::into_raw(instance) as fmi2Component,
            vr: description
                .variables
                .iter()
                .map(|v| (v.name.clone(), v.vr))
                .collect(),
            messages,
            _resources: resources,
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        *self
            .vr
            .get(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    pub fn set(&self, name: &str, value: f64) -> Status {
        let vr = [self.vr(name)];
        unsafe { dll::fmi2SetReal(self.c, vr.as_ptr(), 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> Status {
        let vr = [self.vr(name)];
        unsafe { dll::fmi2SetInteger(self.c, vr.as_ptr(), 1, &value) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let vr = [self.vr(name)];
        let mut value = f64::NAN;
        let status = unsafe { dll::fmi2GetReal(self.c, vr.as_ptr(), 1, &mut value) };
        assert_eq!(status, Status::OK, "get {name}");
        value
    }

    /// setupExperiment, enter and exit initialization mode; the status of the exit.
    pub fn init(&self) -> Status {
        unsafe {
            assert_eq!(
                dll::fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0),
                Status::OK
            );
            assert_eq!(dll::fmi2EnterInitializationMode(self.c), Status::OK);
            dll::fmi2ExitInitializationMode(self.c)
        }
    }

    pub fn step(&self, t: f64, h: f64) -> Status {
        unsafe { dll::fmi2DoStep(self.c, t, h, 1) }
    }

    pub fn log(&self) -> String {
        self.messages.lock().unwrap().join("\n")
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { dll::fmi2FreeInstance(self.c) };
    }
}
