//! Benchmarks of the dynamics core and of the SpaceRobot FMU through its C entry points:
//! - `rhs/default/{voltage,servo}`: one right-hand-side evaluation of the paper robot, and
//!   `rhs/example3d/...` of the shipped 3D servicer (3 arms, 10 joints);
//! - `advance_1ms/default/...`: one 1 ms `Simulator::advance` continuing a running
//!   simulation, with the inputs held (`held`: the first stage is reused) or new every step;
//! - `fmi2DoStep_1ms/{paper,example3d}/...`: one 1 ms `fmi2DoStep` of a robot FMU called through the
//!   exported `extern "C"` functions (with fmi-sys's variadic C logger installed), voltage
//!   drive with held or changing voltages, and the servo tracking a moving reference (every
//!   reference input the demo's planner feeds, `q_ref` to `ddddq_ref`; the `fmi2SetReal` of
//!   the new inputs is timed with the step);
//! - `run_10s/paper/planner_servo`: the paper's 10 s scenario through the C ABI, the planner
//!   FMU feeding the robot FMU in servo drive each 1 ms as the demo couples them, and
//!   `run_10s/example3d/servo`: 10 s of the 3D servicer following a moving reference (one
//!   sample is a whole run, 10 samples);
//! - `rhs/arms_x_links/AxL`: the RHS for 2–4 arms of 2–7 links (how the cost grows);
//! - `fmi2GetDerivatives/paper/{voltage,servo}`: Model Exchange, one right-hand side through
//!   the C ABI as an importer's solver asks for it (`fmi2SetContinuousStates` of a new state,
//!   then `fmi2GetDerivatives`);
//! - `fmi3DoStep_1ms/paper/...`: one 1 ms `fmi3DoStep`, as `fmi2DoStep_1ms/paper/...`;
//! - `planner/{plan,sample}/{paper,exact}`: planning at initialization and one sample of the
//!   references, in each planning model.
//!
//! Running simulations start from a warm state (100 steps in, the step-size guess adapted) and
//! are rewound to it every 100 steps (outside the timing) so that every sample sees the same
//! kind of motion.

use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use spacerobot_fmu::dynamics::{
    BasePose, CpuPath, Drive, Inputs, ServoGains, Simulator, State, Tolerance,
};
use spacerobot_fmu::fmi::fmi2::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2String,
};
use spacerobot_fmu::fmi::{ModelDescription, ModelFactory, Status};
use spacerobot_fmu::models::description::{RobotDescription, load};
use spacerobot_fmu::models::{self as dll, polynomial_planner, space_robot};
use spacerobot_fmu::robot::description::{RESOURCE_FILE, shipped};
use spacerobot_fmu::robot::{Arm, Robot};
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

/// Steps of a running simulation between rewinds to its start.
const REWIND_EVERY: u64 = 100;

fn paper() -> RobotDescription {
    load(&shipped("paper.toml")).unwrap()
}

fn simulator(params: &Robot, drive: Drive) -> Simulator {
    Simulator::new(params, drive, ServoGains::default(), Tolerance::default()).unwrap()
}

/// `arms` planar arms of `links` Table-2-like links (the paper's link 2), shoulders spread
/// around the base.
fn robot(arms: usize, links: usize) -> Robot {
    let paper = paper().robot;
    let template = paper.arms[0].joints[1].clone();
    let length = paper.arms[0].tip;
    let arms = (0..arms)
        .map(|a| {
            let angle = std::f64::consts::TAU * a as f64 / arms as f64;
            let mut joints = vec![template.clone(); links];
            joints[0].origin.xyz = [0.5 * angle.cos(), 0.5 * angle.sin(), 0.0];
            for joint in &mut joints[1..] {
                joint.origin.xyz = length;
            }
            Arm {
                name: format!("arm{a}"),
                joints,
                tip: length,
            }
        })
        .collect();
    Robot { arms, ..paper }
}

const Q0: [f64; 4] = [0.3, 0.5, 0.7, 0.9];
const DQ0: [f64; 4] = [0.1, 0.05, 0.0, -0.05];

fn moving_state(sim: &mut Simulator) -> (State, Inputs) {
    let n = sim.n_joints();
    let q: Vec<f64> = (0..n).map(|k| 0.3 + 0.2 * k as f64).collect();
    let dq: Vec<f64> = (0..n).map(|k| 0.1 - 0.05 * k as f64).collect();
    let base = BasePose {
        rpy: [0.0, 0.0, 0.1],
        ..BasePose::default()
    };
    let state = sim.initial_state(&base, &q, &dq).unwrap();
    let mut inputs = Inputs::zeros(n);
    inputs.voltage.iter_mut().for_each(|v| *v = 0.2);
    inputs.q_ref.copy_from_slice(&q);
    (state, inputs)
}

/// The servo's reference inputs, in this order, each per joint (all that the demo's planner
/// feeds the robot).
const REFERENCES: [&str; 5] = ["q_ref", "dq_ref", "ddq_ref", "dddq_ref", "ddddq_ref"];

/// Servo references of joint `k` at `t` (the [`REFERENCES`]): a slow sinusoid about the
/// start angles.
fn reference(k: usize, t: f64) -> [f64; 5] {
    let (w, a) = (2.0, 0.1);
    let (s, c) = (w * t + k as f64).sin_cos();
    let aw = [a, a * w, a * w * w, a * w * w * w, a * w * w * w * w];
    [
        Q0[k] + aw[0] * s,
        aw[1] * c,
        -aw[2] * s,
        -aw[3] * c,
        aw[4] * s,
    ]
}

/// [`reference`] of every joint into `values`, laid out as the value references that
/// [`CFmu::references`] lists.
fn fill_references(t: f64, values: &mut [f64]) {
    let n = values.len() / REFERENCES.len();
    for k in 0..n {
        for (i, r) in reference(k % 4, t).into_iter().enumerate() {
            values[i * n + k] = r;
        }
    }
}

/// Voltages that change at every communication step (a controller in the loop).
fn voltage(k: usize, step: u64) -> f64 {
    0.2 + 0.01 * ((step % 7) as f64 - 3.0) + 0.01 * k as f64
}

/// The right-hand side at `state` on the detected path (AVX2+FMA where the CPU has them),
/// then on the baseline; leaves the simulator on the detected path.
fn bench_rhs_paths(
    c: &mut Criterion,
    name: &str,
    sim: &mut Simulator,
    state: &State,
    inputs: &Inputs,
) {
    let mut dx = vec![0.0; sim.state_len()];
    for path in [CpuPath::detected(), CpuPath::Baseline] {
        sim.set_cpu_path(path);
        c.bench_function(&format!("{name}/{path:?}"), |b| {
            b.iter(|| {
                sim.rhs(0.0, black_box(&state.x), inputs, &mut dx).unwrap();
                black_box(dx[20])
            })
        });
    }
    sim.set_cpu_path(CpuPath::detected());
}

fn shipped_robots(c: &mut Criterion) {
    let example = load(&shipped("example3d.toml")).unwrap().robot;
    for (drive_name, drive) in [("voltage", Drive::Voltage), ("servo", Drive::Servo)] {
        let mut sim = simulator(&example, drive);
        let (state, inputs) = moving_state(&mut sim);
        bench_rhs_paths(
            c,
            &format!("rhs/example3d/{drive_name}"),
            &mut sim,
            &state,
            &inputs,
        );
    }
    let params = paper().robot;
    for (name, drive) in [("voltage", Drive::Voltage), ("servo", Drive::Servo)] {
        let mut sim = simulator(&params, drive);
        let (mut state, inputs) = moving_state(&mut sim);
        // a warm state: the step-size guess adapted as in a running co-simulation
        for step in 0..100 {
            sim.advance(&mut state, step as f64 * 1e-3, 1e-3, &inputs)
                .unwrap();
        }
        bench_rhs_paths(c, &format!("rhs/default/{name}"), &mut sim, &state, &inputs);
        let start = state.clone();
        let mut run = |label: &str, new_inputs: bool, c: &mut Criterion| {
            let mut inputs = inputs.clone();
            let mut state = start.clone();
            sim.advance(&mut state, 0.0, 1e-3, &inputs).unwrap();
            eprintln!(
                "{name}/{label}: a 1 ms advance takes {:?}",
                sim.last_advance_stats()
            );
            c.bench_function(&format!("advance_1ms/default/{name}/{label}"), |b| {
                b.iter_custom(|iters| {
                    let mut total = Duration::ZERO;
                    let mut done = 0;
                    while done < iters {
                        state.clone_from(&start);
                        let chunk = REWIND_EVERY.min(iters - done);
                        let t0 = Instant::now();
                        for step in 0..chunk {
                            let t = step as f64 * 1e-3;
                            if new_inputs {
                                for k in 0..inputs.voltage.len() {
                                    inputs.voltage[k] = voltage(k, step);
                                    [
                                        inputs.q_ref[k],
                                        inputs.dq_ref[k],
                                        inputs.ddq_ref[k],
                                        inputs.dddq_ref[k],
                                        inputs.ddddq_ref[k],
                                    ] = reference(k, t);
                                }
                            }
                            sim.advance(&mut state, t, 1e-3, &inputs).unwrap();
                        }
                        total += t0.elapsed();
                        done += chunk;
                    }
                    total
                })
            });
        };
        if drive == Drive::Voltage {
            run("held", false, c);
        }
        run("new_inputs", true, c);
    }
}

fn scaling(c: &mut Criterion) {
    let mut group = c.benchmark_group("rhs/arms_x_links");
    for arms in 2..=4 {
        for links in 2..=7 {
            let mut sim = simulator(&robot(arms, links), Drive::Voltage);
            let (state, inputs) = moving_state(&mut sim);
            let mut dx = vec![0.0; sim.state_len()];
            group.bench_function(format!("{arms}x{links}"), |b| {
                b.iter(|| {
                    sim.rhs(0.0, black_box(&state.x), &inputs, &mut dx).unwrap();
                    black_box(dx[0])
                })
            });
        }
    }
    group.finish();
}

// ---- the FMU through its C ABI ----

unsafe extern "C" {
    /// fmi-sys's C logger (formats with vsnprintf, forwards to the `log` crate: a no-op
    /// here), declared with this crate's C types (the same C ABI).
    fn callback_logger_handler(
        env: *mut std::ffi::c_void,
        instance_name: fmi2String,
        status: Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// A robot FMU instance made and driven only through the exported C functions, its robot
/// description in a temporary resources folder.
struct CFmu {
    c: fmi2Component,
    vr: std::collections::HashMap<String, u32>,
    /// `<arm>.<var>[i]` name patterns of the joints, `{}` for the variable.
    joints: Vec<String>,
    _resources: tempdir::Dir,
    /// A warm state (100 steps after initialization, the step-size guess adapted) at time
    /// `t0`, to rewind to.
    start: fmi2FMUstate,
    t0: f64,
    _functions: Box<fmi2CallbackFunctions>,
}

impl CFmu {
    fn new(desc: &RobotDescription, servo: bool) -> CFmu {
        // Keeps fmi-sys (and its static C library) linked into the bench binary.
        let _linked = fmi::fmi2::binding::logger::callback_logger_handler as *const ();
        let resources = tempdir::Dir::new(&desc.model);
        std::fs::write(resources.0.join(RESOURCE_FILE), desc.to_resource()).unwrap();
        let location = CString::new(format!("file://{}", resources.0.display())).unwrap();
        let description = space_robot::factory(desc).description().clone();
        let joints: Vec<String> = desc
            .robot
            .joint_indices()
            .map(|(a, j)| format!("{}.{{}}[{}]", desc.robot.arms[a].name, j + 1))
            .collect();
        let vr = description
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.vr))
            .collect();
        let guid = CString::new(spacerobot_fmu::fmi::guid(&description)).unwrap();
        let functions = Box::new(callbacks());
        let c = unsafe {
            dll::fmi2Instantiate(
                c"bench".as_ptr(),
                1,
                guid.as_ptr(),
                location.as_ptr(),
                &*functions,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let mut fmu = CFmu {
            c,
            vr,
            joints,
            _resources: resources,
            start: null_mut(),
            t0: 0.0,
            _functions: functions,
        };
        unsafe {
            assert_eq!(dll::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
            if servo {
                let drive = [fmu.vr["drive"]];
                assert_eq!(dll::fmi2SetInteger(c, drive.as_ptr(), 1, &2), Status::OK);
            }
            for k in 0..fmu.joints.len() {
                fmu.set("q", k, Q0[k % 4]);
                fmu.set("dq", k, DQ0[k % 4]);
                fmu.set("V", k, 0.2);
                fmu.set("q_ref", k, Q0[k % 4]);
            }
            assert_eq!(dll::fmi2EnterInitializationMode(c), Status::OK);
            assert_eq!(dll::fmi2ExitInitializationMode(c), Status::OK);
            for step in 0..100 {
                assert_eq!(dll::fmi2DoStep(c, step as f64 * 1e-3, 1e-3, 1), Status::OK);
            }
            fmu.t0 = 0.1;
            assert_eq!(dll::fmi2GetFMUstate(c, &mut fmu.start), Status::OK);
        }
        fmu
    }

    fn name(&self, var: &str, k: usize) -> String {
        self.joints[k].replacen("{}", var, 1)
    }

    /// Sets `<arm>.<var>[i]` of joint `k` (arm order, then joint order).
    fn set(&self, var: &str, k: usize, value: f64) {
        let vr = [self.vr[&self.name(var, k)]];
        unsafe {
            assert_eq!(dll::fmi2SetReal(self.c, vr.as_ptr(), 1, &value), Status::OK);
        }
    }

    /// The value references of `<arm>.<var>[i]` of every joint.
    fn vrs(&self, var: &str) -> Vec<u32> {
        (0..self.joints.len())
            .map(|k| self.vr[&self.name(var, k)])
            .collect()
    }

    /// The value references of every [`REFERENCES`] input, each for every joint.
    fn references(&self) -> Vec<u32> {
        REFERENCES.iter().flat_map(|var| self.vrs(var)).collect()
    }

    fn rewind(&self) {
        unsafe { assert_eq!(dll::fmi2SetFMUstate(self.c, self.start), Status::OK) };
    }
}

impl Drop for CFmu {
    fn drop(&mut self) {
        unsafe {
            dll::fmi2FreeFMUstate(self.c, &mut self.start);
            dll::fmi2FreeInstance(self.c);
        }
    }
}

/// A temporary folder removed on drop.
mod tempdir {
    pub struct Dir(pub std::path::PathBuf);

    impl Dir {
        pub fn new(tag: &str) -> Dir {
            let dir = std::env::temp_dir().join(format!("bench-{tag}-{}", std::process::id()));
            std::fs::create_dir_all(&dir).unwrap();
            Dir(dir)
        }
    }

    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// `fmi2DoStep` of 1 ms; before each step (timed with it) `fmi2SetReal` of `vrs` with the
/// values `fill(step, t, values)` writes (nothing if `vrs` is empty).
fn bench_do_step(
    c: &mut Criterion,
    name: &str,
    fmu: &CFmu,
    vrs: &[u32],
    mut fill: impl FnMut(u64, f64, &mut [f64]),
) {
    let mut values = vec![0.0; vrs.len()];
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            let mut done = 0;
            while done < iters {
                fmu.rewind();
                let chunk = REWIND_EVERY.min(iters - done);
                let t0 = Instant::now();
                for step in 0..chunk {
                    let t = fmu.t0 + step as f64 * 1e-3;
                    unsafe {
                        if !vrs.is_empty() {
                            fill(step, t, &mut values);
                            let status =
                                dll::fmi2SetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_ptr());
                            assert_eq!(status, Status::OK);
                        }
                        assert_eq!(dll::fmi2DoStep(fmu.c, t, 1e-3, 1), Status::OK);
                    }
                }
                total += t0.elapsed();
                done += chunk;
            }
            total
        })
    });
}

fn fmu_do_step(c: &mut Criterion) {
    for (robot, desc) in [
        ("paper", paper()),
        ("example3d", load(&shipped("example3d.toml")).unwrap()),
    ] {
        let voltage_fmu = CFmu::new(&desc, false);
        bench_do_step(
            c,
            &format!("fmi2DoStep_1ms/{robot}/voltage/held"),
            &voltage_fmu,
            &[],
            |_, _, _| {},
        );
        bench_do_step(
            c,
            &format!("fmi2DoStep_1ms/{robot}/voltage/new_inputs"),
            &voltage_fmu,
            &voltage_fmu.vrs("V"),
            |step, _, values| {
                for (k, v) in values.iter_mut().enumerate() {
                    *v = voltage(k, step);
                }
            },
        );
        drop(voltage_fmu);

        let servo_fmu = CFmu::new(&desc, true);
        bench_do_step(
            c,
            &format!("fmi2DoStep_1ms/{robot}/servo/new_inputs"),
            &servo_fmu,
            &servo_fmu.references(),
            |_, t, values| fill_references(t, values),
        );
    }
}

/// A Co-Simulation instance of the model `description` made through the exported C
/// functions, its resources in `resources`, set up for a run from 0 and not yet initialized.
fn instantiate(
    description: &ModelDescription,
    resources: &tempdir::Dir,
    functions: &fmi2CallbackFunctions,
) -> fmi2Component {
    let guid = CString::new(spacerobot_fmu::fmi::guid(description)).unwrap();
    let location = CString::new(format!("file://{}", resources.0.display())).unwrap();
    unsafe {
        let c = dll::fmi2Instantiate(
            c"bench-run".as_ptr(),
            1,
            guid.as_ptr(),
            location.as_ptr(),
            functions,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(dll::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        c
    }
}

/// `fmi2SetReal` of `values` to `vrs`.
fn set_reals(c: fmi2Component, vrs: &[u32], values: &[f64]) {
    let status = unsafe { dll::fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
    assert_eq!(status, Status::OK);
}

/// The callbacks every instance gets: fmi-sys's variadic C logger, no allocator (unused).
fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// 10 s runs through the C ABI at a 1 ms communication step, one sample a whole run from
/// initialization (instantiation and initialization not timed), as a master does them:
/// - `run_10s/paper/planner_servo`: the paper's scenario as the demo couples it, the
///   PolynomialPlanner FMU's references of every joint (the [`REFERENCES`]) fed each step into
///   the SpaceRobot FMU in servo drive (`fmi2GetReal` of the planner, `fmi2SetReal` of the
///   robot, `fmi2DoStep` of both), both from the description's defaults;
/// - `run_10s/example3d/servo`: the 3D servicer in servo drive following [`reference`] (new
///   each step), from the reference's start.
fn run_10s(c: &mut Criterion) {
    const STEPS: usize = 10_000;
    let functions = callbacks();
    let mut group = c.benchmark_group("run_10s");
    // one iteration a sample: criterion's minimum of 10 samples, no warm-up beyond one run
    group
        .sampling_mode(SamplingMode::Flat)
        .sample_size(10)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(8));
    let vrs_of = |md: &ModelDescription, n: usize, arms: &[String]| -> Vec<u32> {
        let vr: std::collections::HashMap<&str, u32> = md
            .variables
            .iter()
            .map(|v| (v.name.as_str(), v.vr))
            .collect();
        REFERENCES
            .iter()
            .flat_map(|var| (0..n).map(move |k| (var, k)))
            .map(|(var, k)| vr[arms[k].replacen("{}", var, 1).as_str()])
            .collect()
    };
    let joint_names = |desc: &RobotDescription| -> Vec<String> {
        desc.robot
            .joint_indices()
            .map(|(a, j)| format!("{}.{{}}[{}]", desc.robot.arms[a].name, j + 1))
            .collect()
    };

    let desc = paper();
    let resources = tempdir::Dir::new("run-paper");
    std::fs::write(resources.0.join(RESOURCE_FILE), desc.to_resource()).unwrap();
    let robot_md = space_robot::factory(&desc).description().clone();
    let planner_md = polynomial_planner::factory(&desc)
        .unwrap()
        .description()
        .clone();
    let names = joint_names(&desc);
    let n = names.len();
    let (outputs, inputs) = (vrs_of(&planner_md, n, &names), vrs_of(&robot_md, n, &names));
    let drive = robot_md
        .variables
        .iter()
        .find(|v| v.name == "drive")
        .unwrap()
        .vr;
    let mut values = vec![0.0; outputs.len()];
    group.bench_function("paper/planner_servo", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let planner = instantiate(&planner_md, &resources, &functions);
                let robot = instantiate(&robot_md, &resources, &functions);
                let exchange = |values: &mut [f64]| unsafe {
                    let status =
                        dll::fmi2GetReal(planner, outputs.as_ptr(), n * 5, values.as_mut_ptr());
                    assert_eq!(status, Status::OK);
                    set_reals(robot, &inputs, values);
                };
                unsafe {
                    assert_eq!(dll::fmi2SetInteger(robot, &drive, 1, &2), Status::OK);
                    for c in [planner, robot] {
                        assert_eq!(dll::fmi2EnterInitializationMode(c), Status::OK);
                    }
                    exchange(&mut values);
                    for c in [planner, robot] {
                        assert_eq!(dll::fmi2ExitInitializationMode(c), Status::OK);
                    }
                    let t0 = Instant::now();
                    for step in 0..STEPS {
                        let t = step as f64 * 1e-3;
                        exchange(&mut values);
                        for c in [planner, robot] {
                            assert_eq!(dll::fmi2DoStep(c, t, 1e-3, 1), Status::OK);
                        }
                    }
                    total += t0.elapsed();
                    dll::fmi2FreeInstance(planner);
                    dll::fmi2FreeInstance(robot);
                }
            }
            total
        })
    });

    let desc = load(&shipped("example3d.toml")).unwrap();
    let resources = tempdir::Dir::new("run-example3d");
    std::fs::write(resources.0.join(RESOURCE_FILE), desc.to_resource()).unwrap();
    let robot_md = space_robot::factory(&desc).description().clone();
    let names = joint_names(&desc);
    let n = names.len();
    let inputs = vrs_of(&robot_md, n, &names);
    let vr = |name: String| {
        robot_md
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .vr
    };
    let start: Vec<u32> = ["q", "dq"]
        .iter()
        .flat_map(|var| names.iter().map(move |p| p.replacen("{}", var, 1)))
        .map(vr)
        .collect();
    let drive = vr("drive".into());
    let mut values = vec![0.0; inputs.len()];
    group.bench_function("example3d/servo", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let robot = instantiate(&robot_md, &resources, &functions);
                fill_references(0.0, &mut values);
                unsafe {
                    assert_eq!(dll::fmi2SetInteger(robot, &drive, 1, &2), Status::OK);
                    set_reals(robot, &start, &values[..2 * n]);
                    set_reals(robot, &inputs, &values);
                    assert_eq!(dll::fmi2EnterInitializationMode(robot), Status::OK);
                    assert_eq!(dll::fmi2ExitInitializationMode(robot), Status::OK);
                    let t0 = Instant::now();
                    for step in 0..STEPS {
                        let t = step as f64 * 1e-3;
                        fill_references(t, &mut values);
                        set_reals(robot, &inputs, &values);
                        assert_eq!(dll::fmi2DoStep(robot, t, 1e-3, 1), Status::OK);
                    }
                    total += t0.elapsed();
                    dll::fmi2FreeInstance(robot);
                }
            }
            total
        })
    });
    group.finish();
}

/// The paper robot as an FMI 2.0 Model Exchange instance in Continuous-Time Mode at the
/// moving start of the `fmi2DoStep_1ms` benches (the CS instance lends its resources folder).
fn me_instance(servo: bool) -> (CFmu, fmi2Component, Vec<f64>) {
    let desc = paper();
    let cs = CFmu::new(&desc, servo);
    let functions = callbacks();
    let description = space_robot::factory(&desc).description().clone();
    let guid = CString::new(spacerobot_fmu::fmi::guid(&description)).unwrap();
    let location = CString::new(format!("file://{}", cs._resources.0.display())).unwrap();
    let nx = description
        .variables
        .iter()
        .filter(|v| v.derivative_of.is_some())
        .count();
    let mut x = vec![0.0; nx];
    unsafe {
        let c = dll::fmi2Instantiate(
            c"bench-me".as_ptr(),
            0,
            guid.as_ptr(),
            location.as_ptr(),
            &functions,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(dll::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        if servo {
            let drive = [cs.vr["drive"]];
            assert_eq!(dll::fmi2SetInteger(c, drive.as_ptr(), 1, &2), Status::OK);
        }
        for k in 0..cs.joints.len() {
            for (var, value) in [("q", Q0[k % 4]), ("dq", DQ0[k % 4])] {
                let vr = [cs.vr[&cs.name(var, k)]];
                assert_eq!(dll::fmi2SetReal(c, vr.as_ptr(), 1, &value), Status::OK);
            }
            for (var, value) in [("V", 0.2), ("q_ref", Q0[k % 4])] {
                let vr = [cs.vr[&cs.name(var, k)]];
                assert_eq!(dll::fmi2SetReal(c, vr.as_ptr(), 1, &value), Status::OK);
            }
        }
        assert_eq!(dll::fmi2EnterInitializationMode(c), Status::OK);
        assert_eq!(dll::fmi2ExitInitializationMode(c), Status::OK);
        assert_eq!(dll::fmi2EnterContinuousTimeMode(c), Status::OK);
        assert_eq!(
            dll::fmi2GetContinuousStates(c, x.as_mut_ptr(), nx),
            Status::OK
        );
        (cs, c, x)
    }
}

/// `fmi2SetContinuousStates` of a state that differs from the last one (as a solver's
/// stages do), then `fmi2GetDerivatives`: one right-hand side through the C ABI.
fn fmu_model_exchange(c: &mut Criterion) {
    for servo in [false, true] {
        let (_cs, me, x0) = me_instance(servo);
        let nx = x0.len();
        let mut x = x0.clone();
        let mut dx = vec![0.0; nx];
        let name = if servo { "servo" } else { "voltage" };
        c.bench_function(&format!("fmi2GetDerivatives/paper/{name}"), |b| {
            let mut k = 0u64;
            b.iter(|| {
                k += 1;
                // a joint rate perturbed by a few ulp: a new state every call
                x[13 + 4] = x0[13 + 4] + (k % 7) as f64 * 1e-15;
                unsafe {
                    assert_eq!(dll::fmi2SetContinuousStates(me, x.as_ptr(), nx), Status::OK);
                    assert_eq!(dll::fmi2GetDerivatives(me, dx.as_mut_ptr(), nx), Status::OK);
                }
                black_box(dx[0])
            })
        });
        unsafe { dll::fmi2FreeInstance(me) };
    }
}

/// A full Jacobian of the paper robot through the C ABI, as a linearization or an implicit
/// solver asks for it: at a new state, one `fmi2GetDirectionalDerivative` per state and input,
/// every derivative and output as unknowns (or the derivatives alone).
fn fmu_jacobian(c: &mut Criterion) {
    use spacerobot_fmu::fmi::Causality;
    let description = space_robot::factory(&paper()).description().clone();
    let vrs = |keep: &dyn Fn(usize) -> bool| -> Vec<u32> {
        (0..description.variables.len())
            .filter(|&i| keep(i))
            .map(|i| description.variables[i].vr)
            .collect()
    };
    let states: Vec<usize> = description
        .continuous_states()
        .iter()
        .map(|s| s.0)
        .collect();
    let all = vrs(&|i| {
        let v = &description.variables[i];
        v.causality == Causality::Output || v.derivative_of.is_some()
    });
    let derivatives = vrs(&|i| description.variables[i].derivative_of.is_some());
    let knowns =
        vrs(&|i| description.variables[i].causality == Causality::Input || states.contains(&i));
    for (servo, unknowns, rows) in [
        (false, &all, "all"),
        (true, &all, "all"),
        (false, &derivatives, "derivatives"),
    ] {
        let (_cs, me, x0) = me_instance(servo);
        let nx = x0.len();
        let mut x = x0.clone();
        let mut column = vec![0.0; unknowns.len()];
        let name = if servo { "servo" } else { "voltage" };
        c.bench_function(
            &format!("fmi2GetDirectionalDerivative/paper/{name}/jacobian_{rows}"),
            |b| {
                let mut k = 0u64;
                b.iter(|| {
                    k += 1;
                    x[13 + 4] = x0[13 + 4] + (k % 7) as f64 * 1e-15;
                    unsafe {
                        assert_eq!(dll::fmi2SetContinuousStates(me, x.as_ptr(), nx), Status::OK);
                        for known in &knowns {
                            let status = dll::fmi2GetDirectionalDerivative(
                                me,
                                unknowns.as_ptr(),
                                unknowns.len(),
                                known,
                                1,
                                &1.0,
                                column.as_mut_ptr(),
                            );
                            assert_eq!(status, Status::OK);
                        }
                    }
                    black_box(column[0])
                })
            },
        );
        unsafe { dll::fmi2FreeInstance(me) };
    }
}

/// One 1 ms `fmi3DoStep` of the paper robot through the C ABI (voltage drive held, servo with
/// new references every step), from the same warm start as `fmi2DoStep_1ms/paper/...`.
fn fmu_fmi3_do_step(c: &mut Criterion) {
    use spacerobot_fmu::fmi::fmi3::types::fmi3Status;
    let desc = paper();
    let description = space_robot::factory(&desc).description().clone();
    let token = CString::new(spacerobot_fmu::fmi::guid(&description)).unwrap();
    let vr3: std::collections::HashMap<String, u32> = description
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| {
            (
                v.name.clone(),
                spacerobot_fmu::fmi::fmi3::value_reference(i),
            )
        })
        .collect();
    for servo in [false, true] {
        let cs = CFmu::new(&desc, servo);
        let path = CString::new(cs._resources.0.display().to_string()).unwrap();
        let inst = unsafe {
            dll::fmi3InstantiateCoSimulation(
                c"bench3".as_ptr(),
                token.as_ptr(),
                path.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                null_mut(),
                None,
                None,
            )
        };
        assert!(!inst.is_null());
        let set = |name: &str, value: f64| unsafe {
            let vr = [vr3[name]];
            assert_eq!(
                dll::fmi3SetFloat64(inst, vr.as_ptr(), 1, &value, 1),
                fmi3Status::OK
            );
        };
        if servo {
            let vr = [vr3["drive"]];
            unsafe { dll::fmi3SetInt32(inst, vr.as_ptr(), 1, &2, 1) };
        }
        for k in 0..cs.joints.len() {
            set(&cs.name("q", k), Q0[k % 4]);
            set(&cs.name("dq", k), DQ0[k % 4]);
            set(&cs.name("V", k), 0.2);
            set(&cs.name("q_ref", k), Q0[k % 4]);
        }
        let mut start: *mut std::ffi::c_void = null_mut();
        unsafe {
            assert_eq!(
                dll::fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
                fmi3Status::OK
            );
            assert_eq!(dll::fmi3ExitInitializationMode(inst), fmi3Status::OK);
        }
        let step = |t: f64| unsafe {
            let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
            assert_eq!(
                dll::fmi3DoStep(
                    inst, t, 1e-3, true, &mut e, &mut term, &mut early, &mut last
                ),
                fmi3Status::OK
            );
        };
        for k in 0..100 {
            step(k as f64 * 1e-3);
        }
        unsafe { assert_eq!(dll::fmi3GetFMUState(inst, &mut start), fmi3Status::OK) };
        let n = cs.joints.len();
        let refs: Vec<u32> = REFERENCES
            .iter()
            .flat_map(|var| (0..n).map(move |k| (var, k)))
            .map(|(var, k)| vr3[&cs.name(var, k)])
            .collect();
        let mut values = vec![0.0; refs.len()];
        let name = if servo {
            "fmi3DoStep_1ms/paper/servo/new_inputs"
        } else {
            "fmi3DoStep_1ms/paper/voltage/held"
        };
        c.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                let mut done = 0;
                while done < iters {
                    unsafe { assert_eq!(dll::fmi3SetFMUState(inst, start), fmi3Status::OK) };
                    let chunk = REWIND_EVERY.min(iters - done);
                    let t0 = Instant::now();
                    for s in 0..chunk {
                        let t = 0.1 + s as f64 * 1e-3;
                        if servo {
                            fill_references(t, &mut values);
                            unsafe {
                                dll::fmi3SetFloat64(
                                    inst,
                                    refs.as_ptr(),
                                    refs.len(),
                                    values.as_ptr(),
                                    refs.len(),
                                )
                            };
                        }
                        step(t);
                    }
                    total += t0.elapsed();
                    done += chunk;
                }
                total
            })
        });
        unsafe {
            dll::fmi3FreeFMUState(inst, &mut start);
            dll::fmi3FreeInstance(inst);
        }
    }
}

/// The planner: planning at initialization (the root finding of model 2 included) and one
/// sample of the references (what its fmi2DoStep and outputs cost).
fn planner(c: &mut Criterion) {
    use spacerobot_fmu::models::polynomial_planner::default_spec;
    use spacerobot_fmu::planner::{PlanningModel, plan};
    let desc = paper();
    let spec = default_spec(&desc).unwrap();
    for (name, model) in [
        ("paper", PlanningModel::Paper),
        ("exact", PlanningModel::Exact),
    ] {
        let spec = spacerobot_fmu::planner::PlanSpec {
            model,
            ..spec.clone()
        };
        c.bench_function(&format!("planner/plan/{name}"), |b| {
            b.iter(|| black_box(plan(&desc.robot, &spec).unwrap()))
        });
        let plan = plan(&desc.robot, &spec).unwrap();
        let mut sample = plan.new_sample();
        let mut t = 0.0;
        c.bench_function(&format!("planner/sample/{name}"), |b| {
            b.iter(|| {
                t = (t + 1e-3) % 10.0;
                plan.sample_into(black_box(t), &mut sample);
                black_box(sample.base_theta_plan)
            })
        });
    }
}

/// The general planner: planning at initialization (the paper robot's default motion in
/// planning model 3, the Servicer's demo scenario) and one closed-form sample (a doStep's work).
fn general_planner(c: &mut Criterion) {
    use spacerobot_fmu::models::general_planner;
    use spacerobot_fmu::planner::general::plan_general;
    let servicer = load(&shipped("example3d.toml")).unwrap();
    let cases = [
        (
            "paper",
            paper(),
            polynomial_planner::default_general_spec(&paper()).unwrap(),
        ),
        (
            "servicer",
            servicer.clone(),
            general_planner::default_spec(&servicer).unwrap(),
        ),
    ];
    let mut group = c.benchmark_group("general_planner");
    group.sample_size(10).sampling_mode(SamplingMode::Flat);
    for (name, desc, spec) in cases {
        group.bench_function(format!("plan/{name}"), |b| {
            b.iter(|| black_box(plan_general(&desc.robot, &spec).unwrap()))
        });
        let plan = plan_general(&desc.robot, &spec).unwrap();
        println!("{name}: {}", plan.summary());
        let mut sample = plan.new_sample();
        let mut t = 0.0;
        group.bench_function(format!("sample/{name}"), |b| {
            b.iter(|| {
                t = (t + 1e-3) % spec.duration;
                plan.sample_into(black_box(t), &mut sample);
                black_box(sample.quaternion[0])
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    targets = shipped_robots, fmu_do_step, run_10s, scaling, planner, general_planner, fmu_model_exchange, fmu_jacobian, fmu_fmi3_do_step
}
criterion_main!(benches);
