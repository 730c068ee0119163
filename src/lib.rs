//! spacerobot-fmu: free-flying space robots described by URDF (the paper's dual-arm robot of
//! Rathee & Pathak 2015 by default) and the paper's polynomial path planner, as FMI 2.0
//! Co-Simulation FMUs.
//!
//! Layers, dependencies pointing one way:
//! - [`fmi2`]: the generic FMI 2.0 CS layer (knows nothing of robots);
//! - [`robot`], [`dynamics`], [`planner`]: the robot description, the physics and the planning
//!   cores (know nothing of FMI);
//! - [`models`]: each FMU's variables declared once and mapped onto a core;
//! - [`export`]: robot descriptions to FMU files.

pub mod dynamics;
pub mod export;
pub mod fmi2;
pub mod models;
pub mod planner;
pub mod robot;
