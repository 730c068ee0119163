//! FMU state: rewind, serialize, restore in a fresh instance and in another process, refusals of bad bytes.

use super::*;

pub(super) fn run_x(fmu: &Fmu, from: usize, n: usize) -> Vec<u64> {
    (from..from + n)
        .map(|k| {
            let t = k as f64 * 0.01;
            // A varying input, so the continuation depends on the restored time and state.
            assert_eq!(
                fmu.set_r(&[oscillator::VR_F], &[(3.0 * t).sin()]),
                Status::OK
            );
            assert_eq!(fmu.step(fmu.inst().time, 0.01), Status::OK);
            fmu.get_r(oscillator::VR_X).to_bits()
        })
        .collect()
}

#[test]
fn get_and_set_fmu_state_rewind_bit_identically() {
    let fmu = Fmu::osc();
    fmu.init();
    run_x(&fmu, 0, 10);
    let time_saved = fmu.inst().time;
    let saved = fmu.get_state();
    let first = run_x(&fmu, 10, 20);
    assert_ne!(fmu.inst().time, time_saved);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, saved) }, Status::OK);
    assert_eq!(fmu.inst().time.to_bits(), time_saved.to_bits());
    let again = run_x(&fmu, 10, 20);
    assert_eq!(first, again);

    // GetFMUstate with an existing state overwrites it in place.
    let mut reused = saved;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut reused) }, Status::OK);
    assert_eq!(reused, saved);
    fmu.free_state(saved);
    let mut null_state: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2FreeFMUstate(fmu.c, &mut null_state) },
        Status::OK
    );
}

#[test]
fn serialized_state_restores_in_a_fresh_instance_and_continues_bit_identically() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 15);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let continued = run_x(&a, 15, 25);

    let b = Fmu::osc();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, Status::OK);
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, Status::OK);
    assert_eq!(b.state(), Mode::StepComplete);
    assert_eq!(run_x(&b, 15, 25), continued);
    b.free_state(restored);

    // The size must match.
    let s = b.get_state();
    let mut buf = vec![0u8; bytes.len() + 1];
    let status =
        unsafe { fmi2SerializeFMUstate(b.c, s, buf.as_mut_ptr() as *mut c_char, buf.len()) };
    assert_eq!(status, Status::Error);
    assert!(
        b.last_message()
            .contains("differs from fmi2SerializedFMUstateSize")
    );
}

#[test]
fn bad_state_bytes_are_refused_and_change_nothing() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 5);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);

    let foreign = {
        let t = Fmu::test();
        t.init();
        let s = t.get_state();
        let bytes = t.serialize(s);
        t.free_state(s);
        bytes
    };
    let mut cases: Vec<(String, Vec<u8>)> = vec![
        ("empty".into(), vec![]),
        ("foreign GUID".into(), foreign),
        ("trailing byte".into(), [bytes.clone(), vec![0]].concat()),
    ];
    for n in [1, 8, 20, bytes.len() / 2, bytes.len() - 1] {
        cases.push((format!("truncated to {n}"), bytes[..n].to_vec()));
    }
    for i in [0, 9, 20, bytes.len() / 2, bytes.len() - 5, bytes.len() - 1] {
        let mut b = bytes.clone();
        b[i] ^= 0x10;
        cases.push((format!("bit flip at {i}"), b));
    }

    for (what, bad) in &cases {
        let fmu = Fmu::osc();
        fmu.init();
        run_x(&fmu, 0, 3);
        let good = fmu.get_state();
        let x_before = fmu.get_r(oscillator::VR_X);
        let time_before = fmu.inst().time;

        // DeSerialize refuses and makes no state.
        let (status, made) = fmu.deserialize(bad);
        assert_eq!(status, Status::Error, "{what}");
        assert!(made.is_null(), "{what}");
        // SetFMUstate with the same bytes (smuggled into a state object) refuses too.
        let smuggled = Box::into_raw(Box::new(FmuState { bytes: bad.clone() })) as fmi2FMUstate;
        assert_eq!(
            unsafe { fmi2SetFMUstate(fmu.c, smuggled) },
            Status::Error,
            "{what}"
        );
        unsafe { drop(Box::from_raw(smuggled as *mut FmuState)) };

        // Nothing changed but the standard's error state, from which a good state recovers.
        assert_eq!(fmu.state(), Mode::Error);
        assert_eq!(
            fmu.get_r(oscillator::VR_X).to_bits(),
            x_before.to_bits(),
            "{what}"
        );
        assert_eq!(fmu.inst().time, time_before, "{what}");
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, good) }, Status::OK);
        assert_eq!(fmu.state(), Mode::StepComplete);
        assert_eq!(run_x(&fmu, 3, 1).len(), 1);
        fmu.free_state(good);
    }
}

const CHILD_ENV: &str = "SPACEROBOT_FMU_STATE_FILE";

#[test]
fn serialized_state_continues_bit_identically_in_another_process() {
    let a = Fmu::osc();
    a.init();
    run_x(&a, 0, 15);
    let s = a.get_state();
    let bytes = a.serialize(s);
    a.free_state(s);
    let expected = run_x(&a, 15, 25);

    let path = std::env::temp_dir().join(format!("fmu-state-{}.bin", std::process::id()));
    std::fs::write(&path, &bytes).unwrap();
    let output = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi::fmi2::tests::fmu_state::fmu_state_child_process",
            "--ignored",
            "--test-threads=1",
        ])
        .env(CHILD_ENV, &path)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stdout)
    );
    let written = std::fs::read(path.with_extension("out")).unwrap();
    let _ = std::fs::remove_file(&path);
    let _ = std::fs::remove_file(path.with_extension("out"));
    let continued: Vec<u64> = written
        .chunks_exact(8)
        .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(continued, expected);
}

/// The second process of the test above (does nothing unless it started it).
#[test]
#[ignore]
fn fmu_state_child_process() {
    let Ok(path) = std::env::var(CHILD_ENV) else {
        return;
    };
    let path = std::path::PathBuf::from(path);
    let bytes = std::fs::read(&path).unwrap();
    let b = Fmu::osc();
    let (status, restored) = b.deserialize(&bytes);
    assert_eq!(status, Status::OK);
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, Status::OK);
    b.free_state(restored);
    let out: Vec<u8> = run_x(&b, 15, 25)
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    std::fs::write(path.with_extension("out"), out).unwrap();
}
