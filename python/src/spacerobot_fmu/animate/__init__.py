"""See the robot move: one self-contained HTML page that plays a run in 3D, offline.

    from spacerobot_fmu.animate import write_animation
    write_animation("dist/plots/paper_case.csv", "dist/animations/paper_case.html", robot="dist/SpaceRobot.fmu")
    write_animation(sim, "run.html")   # a CoSimulation that ran: its robot FMU, its results
    CoSimulation(fmus, record=animation_record("dist/Servicer.fmu") + more, ...)  # what to record

    python -m spacerobot_fmu.animate RECORDING.csv --robot dist/Servicer.fmu --out run.html

The room holds: description.py (the robot from an FMU, or a TOML via the exporter, plus the
URDF's visuals), recording.py (the run's frames), page.py (the HTML around the viewer bundle
built from web/). May import: numpy, the standard library, ..paths.
"""

from __future__ import annotations

from pathlib import Path

from .description import normalized_robot_of_fmu, normalized_robot_of_toml, page_robot, urdf_of_toml
from .errors import AnimationInputError
from .page import page_html, write_page
from .recording import needed_columns, page_frames, recording_columns, robot_prefix

__all__ = ["AnimationInputError", "animation_record", "write_animation"]


def _robot_fmu_of(sim, instance: str | None) -> Path:
    """The FMU of the robot instance of a CoSimulation."""
    prefix = robot_prefix(recording_columns(sim), instance)
    return Path(sim.components[prefix.rstrip(".")].fmu)


def _normalized_robot(robot: str | Path) -> tuple[dict, Path | None]:
    """The FMU's normalized robot of an FMU or a robot TOML, and the TOML's URDF."""
    robot = Path(robot)
    if not robot.is_file():
        raise AnimationInputError(f"{robot} not found")
    if robot.suffix == ".toml":
        return normalized_robot_of_toml(robot), urdf_of_toml(robot)
    return normalized_robot_of_fmu(robot), None


def animation_record(robot: str | Path, instance: str = "robot") -> list[str]:
    """What a CoSimulation must record (its `record=` names) for write_animation to animate the
    robot (its FMU or TOML) of instance `instance`: the base pose and every joint angle."""
    described = page_robot(_normalized_robot(robot)[0], None)
    return needed_columns(described, f"{instance}.", described["planar"])


def write_animation(recording, out: str | Path, *, robot: str | Path | None = None, urdf: str | Path | None = None,
                    instance: str | None = None, title: str | None = None) -> Path:
    """Writes the animation page of a run to `out` and returns its path.

    recording: a CSV written by CoSimulation.write_csv, a structured array of
    CoSimulation.results(), or the CoSimulation itself. robot: the robot's FMU (its
    resources/robot.toml) or robot TOML (exported on the fly); for a CoSimulation it defaults to
    the FMU of the robot instance. urdf: draw its <visual> elements (checked against the robot's
    kinematics); a robot TOML brings its own. instance: the robot's instance name in the
    recording, needed only when it holds several robots. Raises AnimationInputError, writing
    nothing, when the recording lacks a column the page needs or the URDF does not match."""
    columns = recording_columns(recording)
    if robot is None:
        if not hasattr(recording, "components"):
            raise AnimationInputError("name the robot (its FMU or TOML) for a recording that is not a CoSimulation")
        robot = _robot_fmu_of(recording, instance)
    normalized, own_urdf = _normalized_robot(robot)
    urdf = urdf if urdf is not None else own_urdf
    described = page_robot(normalized, Path(urdf) if urdf is not None else None)
    frames = page_frames(columns, described, instance)
    text = page_html(title or f"{described['model']}: {Path(str(out)).stem}", {"robot": described, "frames": frames})
    return write_page(Path(out), text)
