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
        /// The spacerobot_fmu shared library to pack (default: the one next to this program).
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

/// The shared library next to this executable (cargo puts both in `target/<profile>/`).
fn default_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
    let lib = exe
        .parent()
        .map(|dir| dir.join(cdylib_file_name()))
        .ok_or("cannot locate this program's folder")?;
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!(
            "no library at {} (build it with `cargo build --release`, or pass --lib PATH)",
            lib.display()
        ))
    }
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
