//! `advance`, `rhs` and `outputs` must not touch the heap once the simulator is built.

use spacerobot_fmu::dynamics::{BasePose, Drive, Inputs, ServoGains, Simulator, Tolerance};
use spacerobot_fmu::robot::description::{load, shipped};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts the allocations of threads that opted in (the test harness's own threads allocate
/// concurrently and must not count).
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNT_THIS_THREAD: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNT_THIS_THREAD.with(Cell::get) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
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
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let mut t = 1e-3;
        for step in 0..200 {
            let h = if step % 2 == 0 { 1e-3 } else { 0.1 };
            sim.advance(&mut state, t, h, &inputs).unwrap();
            t += h;
            sim.rhs(0.0, &state.x, &inputs, &mut dx).unwrap();
            let out = sim.outputs(&state, &inputs).unwrap();
            assert!(out.energy.is_finite());
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        COUNT_THIS_THREAD.with(|c| c.set(false));
        assert_eq!(
            after - before,
            0,
            "{drive:?}: {} allocations",
            after - before
        );
    }
}
