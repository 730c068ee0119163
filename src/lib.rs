//! spacerobot-fmu: free-flying space robots described by URDF (the paper's dual-arm robot of
//! Rathee & Pathak 2015 by default) and the paper's polynomial path planner, as FMUs for
//! FMI 2.0 and FMI 3.0, Co-Simulation and Model Exchange.
//!
//! Layers, dependencies pointing one way:
//! - [`fmi`]: the generic FMI layer, [`fmi::fmi2`] and [`fmi::fmi3`] per version (knows
//!   nothing of robots);
//! - [`robot`], [`dynamics`], [`planner`]: the robot description, the physics and the planning
//!   cores (know nothing of FMI);
//! - [`models`]: each FMU's variables declared once and mapped onto a core;
//! - [`export`]: robot descriptions to FMU files.

pub mod dynamics;
pub mod export;
pub mod fmi;
pub mod models;
pub mod planner;
pub mod robot;
