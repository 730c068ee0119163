//! The step loop must not touch the heap: the core (`advance`, `rhs`, `outputs`) once the
//! simulator is built, and the FMU through its C functions (`fmi2SetReal` of new inputs,
//! `fmi2DoStep`, `fmi2GetReal` of every output) for the paper robot and a generated 3D one.

mod common;

use common::{Fmu, Kind, shipped_robot};
use spacerobot_fmu::fmi::Status;
use spacerobot_fmu::models as dll;

use spacerobot_fmu::dynamics::{BasePose, Drive, Inputs, ServoGains, Simulator, Tolerance};
use spacerobot_fmu::robot::description::{load, shipped};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the allocations of threads that opted in, per thread (the test harness's own
/// threads and the other tests allocate concurrently and must not count).
struct Counting;

thread_local! {
    static COUNT_THIS_THREAD: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    if COUNT_THIS_THREAD.with(Cell::get) {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn advance_rhs_and_outputs_do_not_allocate() {
    let mut params = load(&shipped("paper.toml")).unwrap().robot;
    params.arms[1].joints[1].lock = true;
    for drive in [Drive::Voltage, Drive::Servo] {
        let mut sim =
            Simulator::new(&params, drive, ServoGains::default(), Tolerance::default()).unwrap();
        let q = [0.0, 0.5, 3.0, -0.5];
        let mut state = sim
            .initial_state(&BasePose::default(), &q, &[0.1, 0.0, 0.2, 0.0])
            .unwrap();
        let mut inputs = Inputs::zeros(4);
        inputs.voltage.copy_from_slice(&[0.2, -0.1, 0.3, 0.1]);
        inputs.q_ref.copy_from_slice(&q);
        inputs.dq_ref[0] = 0.1;
        let mut dx = vec![0.0; sim.state_len()];
        // warm-up
        sim.advance(&mut state, 0.0, 1e-3, &inputs).unwrap();
        COUNT_THIS_THREAD.with(|c| c.set(true));
        let before = ALLOCATIONS.with(Cell::get);
        let mut t = 1e-3;
        inputs.age = 1e-3;
        for step in 0..200 {
            let h = if step % 2 == 0 { 1e-3 } else { 0.1 };
            // held inputs (the references' age advancing) step across communication points;
            // a change now and then ends the integrator's step at one
            if step % 7 == 0 {
                inputs.voltage[0] += 0.01;
                inputs.q_ref[0] += 1e-3;
                inputs.age = 0.0;
            }
            sim.advance(&mut state, t, h, &inputs).unwrap();
            inputs.age += h;
            t += h;
            sim.rhs(0.0, &state.x, &inputs, &mut dx).unwrap();
            let out = sim.outputs(&state, &inputs).unwrap();
            assert!(out.energy.is_finite());
        }
        let after = ALLOCATIONS.with(Cell::get);
        COUNT_THIS_THREAD.with(|c| c.set(false));
        assert_eq!(
            after - before,
            0,
            "{drive:?}: {} allocations",
            after - before
        );
    }
}

/// New inputs every step, a step, every Real read back: through the exported C functions.
fn fmu_step_loop_allocations(file: &str, servo: bool) -> usize {
    let desc = shipped_robot(file);
    let fmu = Fmu::new(&desc, Kind::Robot, &format!("alloc-{}-{servo}", desc.model));
    if servo {
        assert_eq!(fmu.set_integer("drive", 2), Status::OK);
    }
    assert_eq!(fmu.init(), Status::OK);
    let joints: Vec<String> = desc
        .robot
        .joint_indices()
        .map(|(a, j)| format!("{}.{{}}[{}]", desc.robot.arms[a].name, j + 1))
        .collect();
    let inputs: Vec<u32> = ["V", "q_ref", "dq_ref", "ddq_ref"]
        .iter()
        .flat_map(|var| joints.iter().map(|p| fmu.vr(&p.replacen("{}", var, 1))))
        .collect();
    let mut reals: Vec<u32> = fmu.vr.values().copied().collect();
    reals.sort_unstable();
    let real_outputs: Vec<u32> = reals
        .into_iter()
        .filter(|&vr| unsafe {
            let mut v = 0.0;
            dll::fmi2GetReal(fmu.c, &vr, 1, &mut v) == Status::OK
        })
        .collect();
    let mut values = vec![0.0; inputs.len()];
    let mut read = vec![0.0; real_outputs.len()];
    let mut step_once = |step: usize| unsafe {
        let t = step as f64 * 1e-3;
        for (i, v) in values.iter_mut().enumerate() {
            *v = 0.1 * ((i + step) % 5) as f64 * if servo { 0.01 } else { 1.0 };
        }
        assert_eq!(
            dll::fmi2SetReal(fmu.c, inputs.as_ptr(), inputs.len(), values.as_ptr()),
            Status::OK
        );
        assert_eq!(dll::fmi2DoStep(fmu.c, t, 1e-3, 1), Status::OK);
        assert_eq!(
            dll::fmi2GetReal(
                fmu.c,
                real_outputs.as_ptr(),
                real_outputs.len(),
                read.as_mut_ptr()
            ),
            Status::OK
        );
    };
    for step in 0..5 {
        step_once(step); // warm-up
    }
    COUNT_THIS_THREAD.with(|c| c.set(true));
    let before = ALLOCATIONS.with(Cell::get);
    for step in 5..105 {
        step_once(step);
    }
    let after = ALLOCATIONS.with(Cell::get);
    COUNT_THIS_THREAD.with(|c| c.set(false));
    after - before
}

#[test]
fn the_fmu_step_loop_does_not_allocate() {
    for file in ["paper.toml", "example3d.toml"] {
        for servo in [false, true] {
            let n = fmu_step_loop_allocations(file, servo);
            assert_eq!(n, 0, "{file}, servo {servo}: {n} allocations in 100 steps");
        }
    }
}

/// Counts the allocations of `run` on this thread.
fn allocations(run: impl FnOnce()) -> usize {
    COUNT_THIS_THREAD.with(|c| c.set(true));
    let before = ALLOCATIONS.with(Cell::get);
    run();
    let after = ALLOCATIONS.with(Cell::get);
    COUNT_THIS_THREAD.with(|c| c.set(false));
    after - before
}

/// An FMI 2.0 Model Exchange importer's solver loop: new inputs, then per right-hand side
/// fmi2SetTime, fmi2SetContinuousStates, fmi2GetDerivatives, per step
/// fmi2CompletedIntegratorStep, every Real read back and a directional derivative.
fn fmi2_me_loop_allocations(file: &str, servo: bool) -> usize {
    let desc = shipped_robot(file);
    let tag = format!("alloc-me-{}-{servo}", desc.model);
    let fmu = Fmu::of_type(&desc, Kind::Robot, &tag, 0);
    if servo {
        assert_eq!(fmu.set_integer("drive", 2), Status::OK);
    }
    unsafe {
        assert_eq!(
            dll::fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0),
            Status::OK
        );
        assert_eq!(dll::fmi2EnterInitializationMode(fmu.c), Status::OK);
        assert_eq!(dll::fmi2ExitInitializationMode(fmu.c), Status::OK);
        let mut info = spacerobot_fmu::fmi::fmi2::types::fmi2EventInfo::default();
        assert_eq!(dll::fmi2NewDiscreteStates(fmu.c, &mut info), Status::OK);
        assert_eq!(dll::fmi2EnterContinuousTimeMode(fmu.c), Status::OK);
    }
    let inputs: Vec<u32> = fmu
        .vr
        .iter()
        .filter(|(name, _)| name.contains(".V[") || name.contains("_ref["))
        .map(|(_, &vr)| vr)
        .collect();
    let mut reals: Vec<u32> = fmu.vr.values().copied().collect();
    reals.sort_unstable();
    let nx = reals
        .iter()
        .filter(|vr| {
            let name = fmu.vr.iter().find(|(_, v)| v == vr).unwrap().0;
            name.starts_with("der(")
        })
        .count();
    let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
    let mut values = vec![0.0; inputs.len()];
    let mut read = vec![0.0; reals.len()];
    // the Jacobian an implicit solver asks for: derivatives and outputs in a state and an input
    let unknowns: Vec<u32> = fmu
        .vr
        .iter()
        .filter(|(name, _)| {
            name.starts_with("der(") || name.contains(".voltage[") || name.contains(".tip.")
        })
        .map(|(_, &vr)| vr)
        .collect();
    let knowns = [fmu.vr["base.attitude.w"], inputs[0]];
    let mut sensitivity = vec![0.0; unknowns.len()];
    let mut step_once = |step: usize| unsafe {
        let t = step as f64 * 1e-3;
        for (i, v) in values.iter_mut().enumerate() {
            *v = 0.01 * ((i + step) % 5) as f64;
        }
        assert_eq!(
            dll::fmi2SetReal(fmu.c, inputs.as_ptr(), inputs.len(), values.as_ptr()),
            Status::OK
        );
        assert_eq!(
            dll::fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), nx),
            Status::OK
        );
        for stage in 0..4 {
            assert_eq!(
                dll::fmi2SetTime(fmu.c, t + stage as f64 * 2.5e-4),
                Status::OK
            );
            assert_eq!(
                dll::fmi2SetContinuousStates(fmu.c, x.as_ptr(), nx),
                Status::OK
            );
            assert_eq!(
                dll::fmi2GetDerivatives(fmu.c, dx.as_mut_ptr(), nx),
                Status::OK
            );
            for (xi, di) in x.iter_mut().zip(&dx) {
                *xi += 2.5e-4 * di;
            }
        }
        let (mut enter, mut terminate) = (0, 0);
        assert_eq!(dll::fmi2SetTime(fmu.c, t + 1e-3), Status::OK);
        assert_eq!(
            dll::fmi2SetContinuousStates(fmu.c, x.as_ptr(), nx),
            Status::OK
        );
        assert_eq!(
            dll::fmi2CompletedIntegratorStep(fmu.c, 1, &mut enter, &mut terminate),
            Status::OK
        );
        assert_eq!(
            dll::fmi2GetReal(fmu.c, reals.as_ptr(), reals.len(), read.as_mut_ptr()),
            Status::OK
        );
        let seed = [1.0, 0.5];
        let status = dll::fmi2GetDirectionalDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            sensitivity.as_mut_ptr(),
        );
        assert_eq!(status, Status::OK);
    };
    for step in 0..5 {
        step_once(step); // warm-up
    }
    allocations(|| {
        for step in 5..105 {
            step_once(step);
        }
    })
}

#[test]
fn the_fmi2_model_exchange_loop_does_not_allocate() {
    for file in ["paper.toml", "example3d.toml"] {
        for servo in [false, true] {
            let n = fmi2_me_loop_allocations(file, servo);
            assert_eq!(
                n, 0,
                "{file}, servo {servo}: {n} allocations in 100 ME steps"
            );
        }
    }
}

/// An FMI 3.0 robot instance of the shipped paper robot, through the layer's instantiate.
fn fmi3_instance(
    interface: spacerobot_fmu::fmi::Interface,
    tag: &str,
) -> (
    spacerobot_fmu::fmi::fmi3::types::fmi3Instance,
    common::TempDir,
    std::collections::HashMap<String, u32>,
) {
    use spacerobot_fmu::fmi::ModelFactory;
    let desc = shipped_robot("paper.toml");
    let resources = common::TempDir::new(tag);
    std::fs::write(
        resources
            .0
            .join(spacerobot_fmu::robot::description::RESOURCE_FILE),
        desc.to_resource(),
    )
    .unwrap();
    let description = spacerobot_fmu::models::space_robot::factory(&desc)
        .description()
        .clone();
    let func = match interface {
        spacerobot_fmu::fmi::Interface::ModelExchange => "fmi3InstantiateModelExchange",
        spacerobot_fmu::fmi::Interface::CoSimulation => "fmi3InstantiateCoSimulation",
    };
    let inst = spacerobot_fmu::fmi::fmi3::abi::new_instance(
        func,
        dll::ALL,
        interface,
        Some(tag),
        Some(&spacerobot_fmu::fmi::guid(&description)),
        Some(&resources.0.display().to_string()),
        false,
        false,
        None,
        Box::new(|_, _, _| {}),
    )
    .expect("instantiates");
    let vrs = description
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
    (Box::into_raw(inst) as _, resources, vrs)
}

#[test]
fn fmi3_do_step_and_the_model_exchange_loop_do_not_allocate() {
    use spacerobot_fmu::fmi::Interface;
    use spacerobot_fmu::fmi::fmi3::types::fmi3Status as S;
    let outputs = |vrs: &std::collections::HashMap<String, u32>| {
        let mut v: Vec<u32> = vrs
            .iter()
            .filter(|(n, _)| n.contains(".q[") || n.contains("system.") || n.starts_with("der("))
            .map(|(_, &vr)| vr)
            .collect();
        v.sort_unstable();
        v
    };
    let (c, _dir, vrs) = fmi3_instance(Interface::CoSimulation, "alloc-fmi3-cs");
    let inputs: Vec<u32> = ["mission.V[1]", "balance.V[2]"]
        .iter()
        .map(|n| vrs[*n])
        .collect();
    let reads = outputs(&vrs);
    let mut read = vec![0.0; reads.len()];
    unsafe {
        assert_eq!(
            dll::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            S::OK
        );
        assert_eq!(dll::fmi3ExitInitializationMode(c), S::OK);
    }
    let step = |k: usize, read: &mut Vec<f64>| unsafe {
        let values = [0.1 * (k % 3) as f64, -0.2];
        assert_eq!(
            dll::fmi3SetFloat64(c, inputs.as_ptr(), 2, values.as_ptr(), 2),
            S::OK
        );
        let (mut e, mut t, mut r, mut last) = (false, false, false, 0.0);
        let now = k as f64 * 1e-3;
        assert_eq!(
            dll::fmi3DoStep(c, now, 1e-3, true, &mut e, &mut t, &mut r, &mut last),
            S::OK
        );
        assert_eq!(
            dll::fmi3GetFloat64(
                c,
                reads.as_ptr(),
                reads.len(),
                read.as_mut_ptr(),
                reads.len()
            ),
            S::OK
        );
    };
    for k in 0..5 {
        step(k, &mut read);
    }
    let n = allocations(|| (5..105).for_each(|k| step(k, &mut read)));
    assert_eq!(n, 0, "fmi3DoStep loop: {n} allocations");
    unsafe { dll::fmi3FreeInstance(c) };

    let (c, _dir, vrs) = fmi3_instance(Interface::ModelExchange, "alloc-fmi3-me");
    let nx = vrs.keys().filter(|n| n.starts_with("der(")).count();
    let reads = outputs(&vrs);
    let mut read = vec![0.0; reads.len()];
    let (mut x, mut dx) = (vec![0.0; nx], vec![0.0; nx]);
    unsafe {
        assert_eq!(
            dll::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            S::OK
        );
        assert_eq!(dll::fmi3ExitInitializationMode(c), S::OK);
        assert_eq!(dll::fmi3EnterContinuousTimeMode(c), S::OK);
        assert_eq!(dll::fmi3GetContinuousStates(c, x.as_mut_ptr(), nx), S::OK);
    }
    let mut me_step = |k: usize| unsafe {
        let t = k as f64 * 1e-3;
        assert_eq!(dll::fmi3SetTime(c, t), S::OK);
        assert_eq!(dll::fmi3SetContinuousStates(c, x.as_ptr(), nx), S::OK);
        assert_eq!(
            dll::fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx),
            S::OK
        );
        for (xi, di) in x.iter_mut().zip(&dx) {
            *xi += 1e-3 * di;
        }
        let (mut enter, mut terminate) = (false, false);
        assert_eq!(
            dll::fmi3CompletedIntegratorStep(c, true, &mut enter, &mut terminate),
            S::OK
        );
        assert_eq!(
            dll::fmi3GetFloat64(
                c,
                reads.as_ptr(),
                reads.len(),
                read.as_mut_ptr(),
                reads.len()
            ),
            S::OK
        );
    };
    for k in 0..5 {
        me_step(k);
    }
    let n = allocations(|| (5..105).for_each(&mut me_step));
    assert_eq!(n, 0, "fmi3 Model Exchange loop: {n} allocations");
    unsafe { dll::fmi3FreeInstance(c) };
}

/// fmi2GetDirectionalDerivative (Model Exchange, the Oscillator's Jacobian of its derivatives
/// and outputs with respect to its states and input) once warm.
#[test]
fn fmi2_get_directional_derivative_does_not_allocate() {
    use spacerobot_fmu::fmi::fmi2::abi::instantiate_with_sink;
    use spacerobot_fmu::fmi::fmi2::types::{fmi2EventInfo, fmi2ModelExchange};
    use spacerobot_fmu::models::oscillator;
    let description = oscillator::description();
    let instance = instantiate_with_sink(
        dll::ALL,
        Some("alloc-partials"),
        fmi2ModelExchange,
        Some(&spacerobot_fmu::fmi::guid(&description)),
        None,
        false,
        false,
        Box::new(|_, _, _| {}),
    )
    .expect("instantiates");
    let c = Box::into_raw(instance) as spacerobot_fmu::fmi::fmi2::types::fmi2Component;
    let unknowns = [
        oscillator::VR_DER_X,
        oscillator::VR_DER_V,
        oscillator::VR_X,
        oscillator::VR_V,
    ];
    let knowns = [oscillator::VR_X, oscillator::VR_V, oscillator::VR_F];
    let mut sensitivity = [0.0; 4];
    let mut partials = |seed: &[f64; 3]| unsafe {
        let status = dll::fmi2GetDirectionalDerivative(
            c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            sensitivity.as_mut_ptr(),
        );
        assert_eq!(status, Status::OK);
    };
    unsafe {
        assert_eq!(dll::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::OK);
        assert_eq!(dll::fmi2EnterInitializationMode(c), Status::OK);
        assert_eq!(dll::fmi2ExitInitializationMode(c), Status::OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(dll::fmi2NewDiscreteStates(c, &mut info), Status::OK);
        assert_eq!(dll::fmi2EnterContinuousTimeMode(c), Status::OK);
    }
    partials(&[1.0, 0.0, 0.0]); // warm-up: the layer's scratch grows once
    let n = allocations(|| {
        for k in 0..100 {
            partials(&[1.0, f64::from(k), -0.5]);
        }
    });
    unsafe { dll::fmi2FreeInstance(c) };
    assert_eq!(n, 0, "{n} allocations in 100 calls");
}
