//! The exporter behind `spacerobot-fmu export`: a robot description becomes its FMUs (the
//! robot and its planner: the paper's for a robot that suits it, the general one otherwise),
//! each carrying the normalized description in `resources/robot.toml` and a copy of this
//! library, in both FMI versions: `DIR/<model>.fmu` (FMI 2.0) and `DIR/fmi3/<model>.fmu` (FMI 3.0), each for
//! Co-Simulation and Model Exchange. Imports the models (what each FMU is) and the FMI layer's
//! packaging; the top of the dependency graph beside the binary.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use crate::fmi::fmi2::Fmi2;
use crate::fmi::fmi3::Fmi3;
use crate::fmi::package::{FmuDocs, write_partial_fmu};
use crate::fmi::version::Version;
use crate::fmi::{ModelDescription, ModelFactory};
use crate::models::description::{RobotDescription, load};
use crate::models::{oscillator, planner_description, space_robot};
use crate::robot::description::RESOURCE_FILE;

const ROBOT_HTML: &str = include_str!("../fmu/robot.html");
const PLANNER_HTML: &str = include_str!("../fmu/planner.html");
const GENERAL_PLANNER_HTML: &str = include_str!("../fmu/general_planner.html");
const OSCILLATOR_HTML: &str = include_str!("../fmu/oscillator.html");
const ABOUT_HTML: &str = include_str!("../fmu/about.html");

/// The folder of the FMI 3.0 FMUs inside an export's output folder.
pub const FMI3_FOLDER: &str = "fmi3";

/// What an export wrote.
#[derive(Debug)]
pub struct Exported {
    /// The FMI 2.0 FMUs, `DIR/<model>.fmu`.
    pub written: Vec<PathBuf>,
    /// The FMI 3.0 FMUs, `DIR/fmi3/<model>.fmu`.
    pub written_fmi3: Vec<PathBuf>,
    /// `(<arm>[i], URDF joint)` for every joint, in the FMUs' order: which variable index is
    /// which joint.
    pub joints: Vec<(String, String)>,
}

/// One FMU to write: its description, introduction and resources.
struct Package {
    description: ModelDescription,
    intro: String,
    resources: Vec<(String, Vec<u8>)>,
}

/// The FMUs of a robot description: the robot's and its planner's.
fn packages(desc: &RobotDescription) -> Result<Vec<Package>, String> {
    let resource = vec![(RESOURCE_FILE.to_string(), desc.to_resource().into_bytes())];
    let summary = robot_summary(desc);
    let planner_html = if desc.robot.planner_unsuitability().is_none() {
        PLANNER_HTML
    } else {
        GENERAL_PLANNER_HTML
    };
    Ok(vec![
        Package {
            description: space_robot::factory(desc).description().clone(),
            intro: format!("{ROBOT_HTML}\n{summary}"),
            resources: resource.clone(),
        },
        Package {
            description: planner_description(desc)?,
            intro: format!("{planner_html}\n{summary}"),
            resources: resource,
        },
    ])
}

/// The model descriptions of a robot's FMUs (the robot's, then the planner's if any).
pub fn fmu_descriptions(desc: &RobotDescription) -> Vec<ModelDescription> {
    let mut out = vec![space_robot::factory(desc).description().clone()];
    out.extend(planner_description(desc));
    out
}

/// The modelDescription.xml of a robot's FMUs in FMI version `V`, `(modelIdentifier, XML)`.
pub fn model_descriptions<V: Version>(
    desc: &RobotDescription,
) -> Result<Vec<(String, String)>, String> {
    fmu_descriptions(desc)
        .iter()
        .map(|d| {
            let id = d.model_identifier.clone();
            V::try_model_description_xml(d)
                .map(|xml| (id.clone(), xml))
                .map_err(|problems| format!("{id}: the FMU's variables are invalid:\n{problems}"))
        })
        .collect()
}

/// Exports the robot of `toml` into `out_dir` with the library `cdylib`; nothing is written
/// unless every FMU is.
pub fn export(toml: &Path, out_dir: &Path, cdylib: &Path) -> Result<Exported, String> {
    let desc = load(toml)?;
    space_robot::check_defaults(&desc).map_err(|e| {
        format!(
            "{}: the robot FMU would refuse its own defaults: {e}; check the [motor] and \
             [joint.*] constants and the URDF inertials (finite and physical: e.g. N² J must \
             stay finite)",
            toml.display()
        )
    })?;
    let packages = packages(&desc)?;
    for p in &packages {
        let writers = [
            Fmi2::try_model_description_xml,
            Fmi3::try_model_description_xml,
        ];
        for try_model_description_xml in writers {
            try_model_description_xml(&p.description).map_err(|problems| {
                    format!(
                        "{}: the FMU {} would have invalid variables (check the arm and joint names): {}",
                        toml.display(),
                        p.description.model_identifier,
                        problems.replace('\n', "; ")
                    )
                })?;
        }
    }
    let (written, written_fmi3) = write_all(&packages, out_dir, cdylib)?;
    Ok(Exported {
        written,
        written_fmi3,
        joints: desc
            .robot
            .joint_indices()
            .map(|(a, j)| {
                let arm = &desc.robot.arms[a];
                (
                    format!("{}[{}]", arm.name, j + 1),
                    arm.joints[j].name.clone(),
                )
            })
            .collect(),
    })
}

/// The layer's test model: `Oscillator.fmu` and `fmi3/Oscillator.fmu`.
pub fn export_oscillator(out_dir: &Path, cdylib: &Path) -> Result<(PathBuf, PathBuf), String> {
    let package = Package {
        description: oscillator::description(),
        intro: OSCILLATOR_HTML.to_string(),
        resources: Vec::new(),
    };
    let (mut fmi2, mut fmi3) = write_all(&[package], out_dir, cdylib)?;
    Ok((fmi2.remove(0), fmi3.remove(0)))
}

/// Writes every package in both versions as `<id>.fmu.partial`, then renames them all; on any
/// failure the partial files are removed and no final file is touched. The FMI 2.0 paths,
/// then the FMI 3.0 paths.
fn write_all(
    packages: &[Package],
    out_dir: &Path,
    cdylib: &Path,
) -> Result<(Vec<PathBuf>, Vec<PathBuf>), String> {
    let (mut fmi2, mut fmi3) = (Vec::new(), Vec::new());
    let written = write_partials::<Fmi2>(packages, out_dir, cdylib, &mut fmi2).and_then(|()| {
        write_partials::<Fmi3>(packages, &out_dir.join(FMI3_FOLDER), cdylib, &mut fmi3)
    });
    let partials = || fmi2.iter().chain(&fmi3);
    let renamed = written.and_then(|()| {
        partials().try_for_each(|(partial, path)| {
            fs::rename(partial, path).map_err(|e| format!("writing {}: {e}", path.display()))
        })
    });
    if let Err(e) = renamed {
        for (partial, _) in partials() {
            let _ = fs::remove_file(partial);
        }
        return Err(e);
    }
    let finals = |written: Vec<(PathBuf, PathBuf)>| written.into_iter().map(|(_, path)| path);
    Ok((finals(fmi2).collect(), finals(fmi3).collect()))
}

/// Writes every package in version `V` into `dir` as `<id>.fmu.partial`, adding
/// `(partial, final path)` to `written` for each.
fn write_partials<V: Version>(
    packages: &[Package],
    dir: &Path,
    cdylib: &Path,
    written: &mut Vec<(PathBuf, PathBuf)>,
) -> Result<(), String> {
    for p in packages {
        let path = dir.join(format!("{}.fmu", p.description.model_identifier));
        let docs = FmuDocs {
            intro_html: &p.intro,
            about_html: ABOUT_HTML,
            resources: &p.resources,
        };
        let partial = write_partial_fmu::<V>(&p.description, cdylib, &docs, &path)
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
        written.push((partial, path));
    }
    Ok(())
}

/// A table of the robot's arms and joints for the documentation page.
fn robot_summary(desc: &RobotDescription) -> String {
    let r = &desc.robot;
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<h2>This robot</h2>\n<p>Base: {} kg; {} arm(s), {} joints; {}.</p>\n<table>\n\
         <thead><tr><th>Arm</th><th>[i]</th><th>URDF joint</th><th>Axis (joint frame)</th>\
         <th>Link mass (kg)</th><th>Start angle (rad)</th><th>Locked</th></tr></thead>\n<tbody>",
        r.base.mass,
        r.arms.len(),
        r.n_joints(),
        if r.is_planar() { "planar" } else { "3D" }
    );
    for arm in &r.arms {
        for (j, joint) in arm.joints.iter().enumerate() {
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                arm.name,
                j + 1,
                quick_xml::escape::escape(joint.name.as_str()),
                joint.axis,
                joint.link.mass,
                joint.q0,
                joint.lock
            );
        }
    }
    h.push_str("</tbody>\n</table>");
    h
}
