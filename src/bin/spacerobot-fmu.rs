//! `spacerobot-fmu`: exports robot descriptions (URDF + TOML) as FMUs.
//!
//! ```text
//! spacerobot-fmu export ROBOT.toml --out DIR [--lib PATH]
//! spacerobot-fmu oscillator --out DIR [--lib PATH]
//! spacerobot-fmu model-descriptions --out DIR ROBOT.toml...
//! ```
//! Every FMU is written twice: `DIR/<model>.fmu` (FMI 2.0) and `DIR/fmi3/<model>.fmu`
//! (FMI 3.0), each for Co-Simulation and Model Exchange.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use spacerobot_fmu::export::{FMI3_FOLDER, export, export_oscillator, model_descriptions};
use spacerobot_fmu::fmi::fmi2::Fmi2;
use spacerobot_fmu::fmi::fmi3::Fmi3;
use spacerobot_fmu::fmi::package::cdylib_file_name;
use spacerobot_fmu::fmi::version::Version;
use spacerobot_fmu::models::description::load;
use spacerobot_fmu::models::oscillator;

#[derive(Parser)]
#[command(
    version,
    about = "Exports free-flying space robots described by URDF + TOML as FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Writes DIR/<model>.fmu (FMI 2.0) and DIR/fmi3/<model>.fmu (FMI 3.0) for the robot and,
    /// if the robot suits the paper's planner, for the planner.
    Export {
        /// The robot description (its `urdf` key names the URDF file, relative to it).
        robot: PathBuf,
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// The spacerobot_fmu shared library to pack (default: the one next to this program,
        /// else <prefix>/lib/spacerobot_fmu/ when it is installed in <prefix>/bin/).
        #[arg(long, value_name = "PATH")]
        lib: Option<PathBuf>,
    },
    /// Writes DIR/Oscillator.fmu and DIR/fmi3/Oscillator.fmu, the FMI layer's test model.
    Oscillator {
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        #[arg(long, value_name = "PATH")]
        lib: Option<PathBuf>,
    },
    /// Writes DIR/<model>.xml and DIR/fmi3/<model>.xml, the modelDescription.xml of each
    /// robot's FMUs and of the Oscillator in both versions (the committed golden files).
    ModelDescriptions {
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        robots: Vec<PathBuf>,
    },
}

/// The folder under `<prefix>/lib/` that holds the shared library when this program is
/// installed in `<prefix>/bin/` (the wheel, `make wheel`, installs both so).
const INSTALLED_LIBRARY_FOLDER: &str = "spacerobot_fmu";

/// The shared library this program packs by default: next to it (cargo puts both in
/// `target/<profile>/`), else in `<prefix>/lib/spacerobot_fmu/` of the prefix it is installed in.
fn default_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
    let dir = exe.parent().ok_or("cannot locate this program's folder")?;
    find_library(dir)
}

/// The first of the library's places relative to the program's folder `exe_dir` that holds it.
fn find_library(exe_dir: &Path) -> Result<PathBuf, String> {
    let name = cdylib_file_name();
    let places = [
        exe_dir.join(&name),
        exe_dir
            .join("..")
            .join("lib")
            .join(INSTALLED_LIBRARY_FOLDER)
            .join(&name),
    ];
    places.iter().find(|p| p.is_file()).cloned().ok_or_else(|| {
        format!(
            "no library at {} nor at {} (build it with `cargo build --release`, or pass --lib PATH)",
            places[0].display(),
            places[1].display()
        )
    })
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Export { robot, out, lib } => {
            let lib = lib.map_or_else(default_library, Ok)?;
            let exported = export(&robot, &out, &lib)?;
            for path in exported.written.iter().chain(&exported.written_fmi3) {
                println!("wrote {}", path.display());
            }
            println!("joints (<arm>.q[i] and every other <arm>.<name>[i] -> URDF joint):");
            for (index, joint) in &exported.joints {
                println!("  {index:<16} {joint}");
            }
            println!(
                "not modelled: joint <limit>s in the dynamics (no joint stops; the planner's paths \
                 keep them), <visual> and <collision> geometry, gravity, contact"
            );
            Ok(())
        }
        Command::Oscillator { out, lib } => {
            let lib = lib.map_or_else(default_library, Ok)?;
            let (fmi2, fmi3) = export_oscillator(&out, &lib)?;
            println!("wrote {}\nwrote {}", fmi2.display(), fmi3.display());
            Ok(())
        }
        Command::ModelDescriptions { out, robots } => {
            write_model_descriptions::<Fmi2>(&out, &robots)?;
            write_model_descriptions::<Fmi3>(&out.join(FMI3_FOLDER), &robots)
        }
    }
}

/// `DIR/<modelIdentifier>.xml` of every robot's FMUs and of the Oscillator in version `V`.
fn write_model_descriptions<V: Version>(dir: &Path, robots: &[PathBuf]) -> Result<(), String> {
    let mut files = Vec::new();
    for robot in robots {
        files.extend(model_descriptions::<V>(&load(robot)?)?);
    }
    let osc = oscillator::description();
    let xml = V::try_model_description_xml(&osc).map_err(|p| format!("Oscillator: {p}"))?;
    files.push((osc.model_identifier.clone(), xml));
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for (id, xml) in files {
        let path = dir.join(format!("{id}.xml"));
        std::fs::write(&path, xml).map_err(|e| format!("writing {}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("spacerobot-fmu: {message}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder holding `files` (paths relative to it, empty files).
    fn folder_with(test: &str, files: &[PathBuf]) -> PathBuf {
        let root =
            std::env::temp_dir().join(format!("spacerobot-fmu-{test}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        for file in files {
            let path = root.join(file);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, b"").unwrap();
        }
        std::fs::create_dir_all(root.join("bin")).unwrap();
        root
    }

    #[test]
    fn the_library_is_found_beside_the_program_first_then_in_the_installed_prefix() {
        let beside = PathBuf::from("bin").join(cdylib_file_name());
        let installed = PathBuf::from("lib/spacerobot_fmu").join(cdylib_file_name());

        let root = folder_with("installed", std::slice::from_ref(&installed));
        assert_eq!(
            find_library(&root.join("bin")).unwrap(),
            root.join("bin").join("..").join(&installed)
        );
        std::fs::remove_dir_all(&root).unwrap();

        let root = folder_with("both", &[beside.clone(), installed]);
        assert_eq!(find_library(&root.join("bin")).unwrap(), root.join(&beside));
        std::fs::remove_dir_all(&root).unwrap();

        let root = folder_with("none", &[]);
        let err = find_library(&root.join("bin")).unwrap_err();
        assert!(
            err.contains("lib/spacerobot_fmu") && err.contains("--lib PATH"),
            "{err}"
        );
        std::fs::remove_dir_all(&root).unwrap();
    }
}
