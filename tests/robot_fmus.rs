//! Robot FMUs of different descriptions through the C functions of one binary: side by side
//! in one process, and the refusals of impossible parameters with the fix in the message.

mod common;

use common::{Fmu, Kind, shipped_robot};
use spacerobot_fmu::fmi::Status;

/// Voltages on every joint of the paper robot (4 joints) and the servicer (10), 2 s at 10 ms.
fn run(fmu: &Fmu, joints: &[&str]) -> Vec<f64> {
    for (k, name) in joints.iter().enumerate() {
        assert_eq!(
            fmu.set(&name.replacen("{}", "V", 1), 0.2 + 0.05 * k as f64),
            Status::OK
        );
    }
    for step in 0..200 {
        assert_eq!(fmu.step(step as f64 * 0.01, 0.01), Status::OK);
    }
    joints
        .iter()
        .map(|n| fmu.get(&n.replacen("{}", "q", 1)))
        .collect()
}

fn joint_patterns(desc: &spacerobot_fmu::models::description::RobotDescription) -> Vec<String> {
    desc.robot
        .joint_indices()
        .map(|(a, j)| format!("{}.{{}}[{}]", desc.robot.arms[a].name, j + 1))
        .collect()
}

#[test]
fn two_robots_run_side_by_side_in_one_process() {
    let paper = shipped_robot("paper.toml");
    let servicer = shipped_robot("example3d.toml");
    let (pj, sj) = (joint_patterns(&paper), joint_patterns(&servicer));
    let pj: Vec<&str> = pj.iter().map(String::as_str).collect();
    let sj: Vec<&str> = sj.iter().map(String::as_str).collect();
    // alone
    let alone_paper = {
        let f = Fmu::new(&paper, Kind::Robot, "alone-paper");
        assert_eq!(f.init(), Status::OK);
        run(&f, &pj)
    };
    let alone_servicer = {
        let f = Fmu::new(&servicer, Kind::Robot, "alone-servicer");
        assert_eq!(f.init(), Status::OK);
        run(&f, &sj)
    };
    // together, interleaved on two threads
    let a = Fmu::new(&paper, Kind::Robot, "both-paper");
    let b = Fmu::new(&servicer, Kind::Robot, "both-servicer");
    assert_eq!(a.init(), Status::OK);
    assert_eq!(b.init(), Status::OK);
    let (ra, rb) = std::thread::scope(|s| {
        struct Send<'a>(&'a Fmu);
        // SAFETY: each instance is used by one thread at a time (FMI 2.0).
        unsafe impl std::marker::Send for Send<'_> {}
        let (sa, sb) = (Send(&a), Send(&b));
        let ha = s.spawn(move || {
            let sa = sa;
            run(sa.0, &pj)
        });
        let hb = s.spawn(move || {
            let sb = sb;
            run(sb.0, &sj)
        });
        (ha.join().unwrap(), hb.join().unwrap())
    });
    assert_eq!(ra, alone_paper);
    assert_eq!(rb, alone_servicer);
    assert!(rb.iter().any(|q| q.abs() > 0.01), "the servicer moved");
}

#[test]
fn a_robot_fmu_refuses_a_description_it_was_not_built_with() {
    let paper = shipped_robot("paper.toml");
    // xy is not a variable of the planar FMU: only the resource (and so the GUID) differs
    let mut other = paper.clone();
    other.robot.base.inertia.xy = 0.01;
    // the paper robot's GUID with the other robot's resource
    let resources = common::TempDir::new("mismatch");
    std::fs::write(
        resources
            .0
            .join(spacerobot_fmu::robot::description::RESOURCE_FILE),
        other.to_resource(),
    )
    .unwrap();
    let description = spacerobot_fmu::models::space_robot::factory(&paper);
    use spacerobot_fmu::fmi::ModelFactory;
    let messages = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
    let sink = messages.clone();
    let made = spacerobot_fmu::fmi::fmi2::abi::instantiate_with_sink(
        spacerobot_fmu::models::ALL,
        Some("mismatch"),
        spacerobot_fmu::fmi::fmi2::types::fmi2CoSimulation,
        Some(&spacerobot_fmu::fmi::guid(description.description())),
        Some(&format!("file://{}", resources.0.display())),
        false,
        false,
        Box::new(move |_, _, m| sink.lock().unwrap().push(m.to_string())),
    );
    assert!(made.is_none());
    let log = messages.lock().unwrap().join("\n");
    assert!(log.contains("GUID mismatch"), "{log}");
    // and without resources at all
    let made = spacerobot_fmu::fmi::fmi2::abi::instantiate_with_sink(
        spacerobot_fmu::models::ALL,
        Some("none"),
        spacerobot_fmu::fmi::fmi2::types::fmi2CoSimulation,
        Some(&spacerobot_fmu::fmi::guid(description.description())),
        None,
        false,
        false,
        Box::new(|_, _, _| {}),
    );
    assert!(made.is_none());
}

#[test]
fn base_inertia_raised_alone_is_refused_with_the_fix() {
    let paper = shipped_robot("paper.toml");
    let f = Fmu::new(&paper, Kind::Robot, "triangle");
    assert_eq!(f.set("base.I.zz", 300.0), Status::OK);
    assert_eq!(f.init(), Status::Error);
    let log = f.log();
    for needle in [
        "base.I",
        "triangle inequality",
        "base.I.xx",
        "base.I.yy",
        "raise base.I.xx and base.I.yy with base.I.zz",
    ] {
        assert!(log.contains(needle), "{needle:?} missing in {log}");
    }
    // raised together it is a rigid body
    let g = Fmu::new(&paper, Kind::Robot, "triangle-ok");
    for axis in ["xx", "yy", "zz"] {
        assert_eq!(g.set(&format!("base.I.{axis}"), 300.0), Status::OK);
    }
    assert_eq!(g.init(), Status::OK);
}

/// A 3D link tensor whose `zz` is raised alone is refused with the fix naming `zz` (not the last
/// product), and a negative link mass without the exporter's URDF hint.
#[test]
fn a_3d_link_tensor_and_mass_are_refused_with_their_own_names() {
    let servicer = shipped_robot("example3d.toml");
    let f = Fmu::new(&servicer, Kind::Robot, "triangle-3d");
    assert_eq!(f.set("grapple.I[2].zz", 50.0), Status::OK);
    assert_eq!(f.init(), Status::Error);
    let log = f.log();
    let fix =
        "raise grapple.I[2].xx and grapple.I[2].yy with grapple.I[2].zz, or lower grapple.I[2].zz";
    assert!(log.contains(fix), "{fix:?} missing in {log}");
    let g = Fmu::new(&servicer, Kind::Robot, "negative-mass");
    assert_eq!(g.set("grapple.m[1]", -1.0), Status::OK);
    assert_eq!(g.init(), Status::Error);
    let log = g.log();
    assert!(
        log.contains("grapple.m[1] = -1: must be finite and > 0"),
        "{log}"
    );
    assert!(
        !log.contains("fixed joint"),
        "a URDF hint in an FMU message: {log}"
    );
}

#[test]
fn the_servicer_fmu_conserves_momentum_through_the_c_functions() {
    let servicer = shipped_robot("example3d.toml");
    let f = Fmu::new(&servicer, Kind::Robot, "servicer-momentum");
    assert_eq!(f.set("solver.rtol", 1e-12), Status::OK);
    assert_eq!(f.init(), Status::OK);
    let joints = joint_patterns(&servicer);
    let joints: Vec<&str> = joints.iter().map(String::as_str).collect();
    run(&f, &joints);
    for name in [
        "system.p.x",
        "system.p.y",
        "system.p.z",
        "system.L.x",
        "system.L.y",
        "system.L.z",
    ] {
        assert!(f.get(name).abs() < 1e-11, "{name} = {:e}", f.get(name));
    }
    assert!(f.get("system.energy") > 1e-3);
}

/// A held voltage drive steps across communication points: an FMU state saved inside the
/// integrator's step, serialized and restored into a fresh instance, continues bit for bit,
/// through held voltages and a change.
#[test]
fn a_state_saved_inside_an_integrator_step_continues_bit_identically() {
    use spacerobot_fmu::fmi::fmi2::types::fmi2FMUstate;
    use spacerobot_fmu::models as dll;
    let desc = shipped_robot("paper.toml");
    let a = Fmu::new(&desc, Kind::Robot, "held-a");
    assert_eq!(a.init(), Status::OK);
    let outputs = [
        "mission.q[1]",
        "balance.q[2]",
        "base.theta",
        "mission.current[1]",
    ];
    let run = |fmu: &Fmu, from: usize, to: usize| -> Vec<u64> {
        let mut bits = Vec::new();
        for step in from..to {
            // held but for one change, so the step is ended at a communication point too
            let v = if step < 60 { 2.0 } else { -1.0 };
            assert_eq!(fmu.set("mission.V[1]", v), Status::OK);
            assert_eq!(fmu.step(step as f64 * 1e-3, 1e-3), Status::OK);
            bits.extend(outputs.iter().map(|name| fmu.get(name).to_bits()));
        }
        bits
    };
    run(&a, 0, 33);
    let bytes = unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(dll::fmi2GetFMUstate(a.c, &mut state), Status::OK);
        let mut size = 0;
        assert_eq!(
            dll::fmi2SerializedFMUstateSize(a.c, state, &mut size),
            Status::OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            dll::fmi2SerializeFMUstate(a.c, state, bytes.as_mut_ptr().cast(), size),
            Status::OK
        );
        assert_eq!(dll::fmi2FreeFMUstate(a.c, &mut state), Status::OK);
        bytes
    };
    let continued = run(&a, 33, 100);

    let b = Fmu::new(&desc, Kind::Robot, "held-b");
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            dll::fmi2DeSerializeFMUstate(b.c, bytes.as_ptr().cast(), bytes.len(), &mut state),
            Status::OK
        );
        assert_eq!(dll::fmi2SetFMUstate(b.c, state), Status::OK);
        assert_eq!(dll::fmi2FreeFMUstate(b.c, &mut state), Status::OK);
    }
    assert_eq!(run(&b, 33, 100), continued);
}

/// Whatever `export` accepts, the FMU takes: random mutations of the paper robot's TOML (each
/// number replaced by an extreme, a negative, a zero or a tiny value) either are refused at
/// export or give an FMU that instantiates, initializes and steps 0.1 s on its defaults.
#[test]
fn whatever_export_accepts_the_fmu_initializes_and_steps() {
    use common::{TempDir, cdylib};
    use spacerobot_fmu::export::export;
    use spacerobot_fmu::models::description::load;
    use spacerobot_fmu::robot::description::shipped;
    let toml = std::fs::read_to_string(shipped("paper.toml")).unwrap();
    let urdf = std::fs::read_to_string(shipped("paper.urdf")).unwrap();
    let numbers: Vec<(usize, usize)> = {
        let bytes = toml.as_bytes();
        let mut out = Vec::new();
        let mut i = 0;
        while i < bytes.len() {
            let line_start = bytes[..i]
                .iter()
                .rposition(|&c| c == b'\n')
                .map_or(0, |p| p + 1);
            let in_comment = bytes[line_start..i].contains(&b'#');
            if !in_comment
                && bytes[i].is_ascii_digit()
                && (i == 0 || b" =[,-".contains(&bytes[i - 1]))
            {
                let end = (i..bytes.len())
                    .find(|&k| !(bytes[k].is_ascii_digit() || b".e-".contains(&bytes[k])))
                    .unwrap_or(bytes.len());
                out.push((i, end));
                i = end;
            } else {
                i += 1;
            }
        }
        out
    };
    assert!(numbers.len() > 15, "{numbers:?}");
    let extremes = ["1e308", "-1.0", "0.0", "1e-300", "1e30"];
    let (mut accepted, mut refused) = (0, 0);
    for (n, &(a, b)) in numbers.iter().enumerate() {
        let value = extremes[n % extremes.len()];
        let mutated = format!("{}{value}{}", &toml[..a], &toml[b..]);
        let dir = TempDir::new(&format!("mutant-{n}"));
        std::fs::write(dir.0.join("paper.toml"), &mutated).unwrap();
        std::fs::write(dir.0.join("paper.urdf"), &urdf).unwrap();
        let path = dir.0.join("paper.toml");
        if export(&path, &dir.0.join("out"), &cdylib()).is_err() {
            refused += 1;
            continue;
        }
        accepted += 1;
        let desc = load(&path).unwrap();
        let f = Fmu::new(&desc, Kind::Robot, &format!("mutant-fmu-{n}"));
        let line = &mutated[mutated[..a].rfind('\n').map_or(0, |p| p + 1)..];
        let line = line.lines().next().unwrap();
        assert_eq!(f.init(), Status::OK, "{line:?}: {}", f.log());
        assert_eq!(f.step(0.0, 0.1), Status::OK, "{line:?}: {}", f.log());
    }
    assert!(
        accepted > 0 && refused > 0,
        "{accepted} accepted, {refused} refused"
    );
}
