//! The robot FMU's exact ModelStructure dependencies: which knowns (inputs, continuous states)
//! each output and state derivative depends on, read off the exact derivatives themselves.
//! Dual numbers carry exact zeros, so a known that does not enter an unknown's computation
//! never gives a non-zero derivative; one that does gives one at any generic point. The
//! points are generic in everything an importer may change: both drives, every Real
//! parameter moved off its default (a zero one made positive, as far as the robot stays
//! valid), states and inputs off the start. An unknown depends on a known where its
//! derivative in that direction is non-zero at one of them. Imports the FMI layer and the
//! model (`super`).

use super::{DRIVE_SERVO, DRIVE_VOLTAGE, SpaceRobot};
use crate::fmi::{
    Causality, DeclaredFactory, Log, Model, ModelDescription, ModelFactory, Severity, VarType,
};

/// Points per drive.
const POINTS: usize = 2;

/// A generic number in (-1, 1): the golden-ratio sequence.
fn generic(i: usize) -> f64 {
    (i as f64 * 0.618_033_988_749_894_9 + 0.3).fract() * 2.0 - 1.0
}

/// The name up to its last component (`boom.I[2]` of `boom.I[2].xx`).
fn group(name: &str) -> &str {
    name.rsplit_once('.').map_or(name, |(head, _)| head)
}

struct Quiet;
impl Log for Quiet {
    fn log(&mut self, _: Severity, _: &str, _: &str) {}
}

/// Sets the description's dependencies of every output and state derivative to the exact
/// ones.
pub(super) fn declare(factory: &mut DeclaredFactory<SpaceRobot>) {
    let description = factory.description();
    let real = |i: &usize| description.variables[*i].ty == VarType::Real;
    let states: Vec<usize> = description
        .continuous_states()
        .iter()
        .map(|s| s.0)
        .collect();
    let inputs = (0..description.variables.len())
        .filter(|&i| description.variables[i].causality == Causality::Input)
        .filter(real);
    let knowns: Vec<usize> = inputs.chain(states.iter().copied()).collect();
    let unknowns: Vec<usize> = (0..description.variables.len())
        .filter(|&i| {
            let v = &description.variables[i];
            v.causality == Causality::Output || v.derivative_of.is_some()
        })
        .filter(real)
        .collect();
    let vr = |i: &usize| description.variables[*i].vr;
    let unknown_vrs: Vec<u32> = unknowns.iter().map(vr).collect();
    let mut depends = vec![vec![false; knowns.len()]; unknowns.len()];
    let mut column = vec![0.0; unknowns.len()];
    let mut seen = [0; 2];
    for (d, drive) in [DRIVE_VOLTAGE, DRIVE_SERVO].into_iter().enumerate() {
        for point in 0..POINTS {
            let mut model = factory.create();
            let offset = 1000 * (point + POINTS * drive as usize);
            let Some(()) = generic_point(&mut *model, description, drive, offset) else {
                continue;
            };
            let mut at_point = vec![vec![false; knowns.len()]; unknowns.len()];
            let measured = knowns.iter().enumerate().all(|(j, known)| {
                let derivative =
                    model.directional_derivative(&unknown_vrs, &[vr(known)], &[1.0], &mut column);
                for (row, &d) in at_point.iter_mut().zip(&column) {
                    row[j] = d != 0.0;
                }
                derivative.is_ok()
            });
            // a point the dynamics refuse (a robot at the edge of what export accepts) says
            // nothing
            if measured {
                for (row, point_row) in depends.iter_mut().zip(&at_point) {
                    row.iter_mut().zip(point_row).for_each(|(d, p)| *d |= *p);
                }
                seen[d] += 1;
            }
        }
    }
    if seen.contains(&0) {
        // the declared dependencies stand (every state, and every input where declared)
        return;
    }
    let names: Vec<String> = knowns
        .iter()
        .map(|&i| description.variables[i].name.clone())
        .collect();
    let variables = &mut factory.description_mut().variables;
    for (&u, row) in unknowns.iter().zip(&depends) {
        let listed = names.iter().zip(row).filter(|(_, d)| **d);
        variables[u].dependencies = Some(listed.map(|(n, _)| n.clone()).collect());
    }
}

/// Initializes `model` in Model Exchange at a generic point: its parameters moved off their
/// defaults, its states and inputs a little off the start (little, so that the servo's
/// references and state agree well enough for its voltage limit not to hold: a voltage at
/// the limit depends on nothing). `None` if the model refuses every variant.
fn generic_point(
    model: &mut dyn Model,
    description: &ModelDescription,
    drive: i32,
    offset: usize,
) -> Option<()> {
    let by_name = |name: &str| description.variables.iter().find(|v| v.name == name);
    model.set_interface(crate::fmi::Interface::ModelExchange);
    let drive_vr = by_name("drive").expect("the drive parameter").vr;
    model.set_integer(drive_vr, drive).ok()?;
    let parameters: Vec<(u32, f64, &str)> = description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.ty == VarType::Real)
        .map(|v| {
            (
                v.vr,
                model.get_real(v.vr).expect("a parameter"),
                group(&v.name),
            )
        })
        .collect();
    // Every parameter moved, then only the non-zero ones, then none: the first the robot
    // accepts. The components of one tensor or vector share their factor, so that an inertia
    // stays a rigid body's.
    let variants = [true, false];
    let accepted = variants.iter().any(|&zeros_too| {
        for (i, &(vr, v, name)) in parameters.iter().enumerate() {
            let members = parameters.iter().filter(|p| p.2 == name);
            let scale = members.fold(0.0_f64, |m, p| m.max(p.1.abs()));
            let first = parameters.iter().position(|p| p.2 == name).unwrap_or(i);
            let moved = if v != 0.0 {
                v * (1.0 + 0.05 * generic(offset + first))
            } else if zeros_too {
                // small beside the other components (a product of inertia beside the moments)
                0.005 * (1.5 + generic(offset + i)) * if scale > 0.0 { scale } else { 1.0 }
            } else {
                0.0
            };
            model.set_real(vr, moved).expect("a Real parameter");
        }
        model.setup_experiment(None, 0.0);
        model.exit_initialization(&mut Quiet).is_ok()
    });
    if !accepted {
        for &(vr, v, _) in &parameters {
            model.set_real(vr, v).expect("a Real parameter");
        }
        model.exit_initialization(&mut Quiet).ok()?;
    }
    let n_states = description.continuous_states().len();
    let mut x = vec![0.0; n_states];
    model.get_continuous_states(&mut x).ok()?;
    for (i, value) in x.iter_mut().enumerate() {
        *value += 1e-6 * generic(offset + 500 + i);
    }
    let quat = by_name("base.attitude.w").expect("the attitude state");
    let first = description
        .continuous_states()
        .iter()
        .position(|s| description.variables[s.0].vr == quat.vr)?;
    let q = &mut x[first..first + 4];
    for (i, v) in q.iter_mut().enumerate() {
        *v += 0.1 * generic(offset + 900 + i);
    }
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    q.iter_mut().for_each(|v| *v /= norm);
    model.set_continuous_states(&x).ok()?;
    for (i, v) in description.variables.iter().enumerate() {
        if v.causality == Causality::Input && v.ty == VarType::Real {
            let start = model.get_real(v.vr).ok()?;
            model
                .set_real(v.vr, start + 1e-6 * generic(offset + 800 + i))
                .ok()?;
        }
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::description::load;
    use crate::robot::description::shipped;

    /// At the servo drive's points no voltage is at its limit (where it would depend on
    /// nothing and the references' dependencies would go unseen).
    #[test]
    fn the_servo_points_keep_the_voltages_off_their_limit() {
        for file in ["paper.toml", "example3d.toml"] {
            let factory = crate::models::space_robot::factory(&load(&shipped(file)).unwrap());
            let description = factory.description();
            for point in 0..POINTS {
                let mut model = factory.create();
                let offset = 1000 * (point + POINTS * DRIVE_SERVO as usize);
                generic_point(&mut *model, description, DRIVE_SERVO, offset).unwrap();
                let v_max = description
                    .variables
                    .iter()
                    .find(|v| v.name == "V_max")
                    .unwrap();
                let v_max = model.get_real(v_max.vr).unwrap();
                for v in &description.variables {
                    if v.name.contains(".voltage[") {
                        let voltage = model.get_real(v.vr).unwrap();
                        assert!(
                            voltage.abs() < 0.5 * v_max,
                            "{file}: {} = {voltage}",
                            v.name
                        );
                    }
                }
            }
        }
    }
}
