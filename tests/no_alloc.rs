//! The step loop must not touch the heap: the core (`advance`, `rhs`, `outputs`) once the
//! simulator is built, and the FMU through its C functions (`fmi2SetReal` of new inputs,
//! `fmi2DoStep`, `fmi2GetReal` of every output) for the paper robot and a generated 3D one.

mod common;

use common::{Fmu, Kind, shipped_robot};
use spacerobot_fmu::fmi2::abi::Status;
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
        for step in 0..200 {
            let h = if step % 2 == 0 { 1e-3 } else { 0.1 };
            sim.advance(&mut state, t, h, &inputs).unwrap();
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
