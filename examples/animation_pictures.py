"""The Servicer and the paper robot, each following its planner's plan, as animation pages
(dist/animations/servicer.html, dist/animations/paper_robot.html) and, with --pictures DIR, the
README's pictures of them mid-motion rendered by headless Chromium (DIR/animation_*.png).

    python examples/animation_pictures.py [--pictures examples]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from spacerobot_fmu import CoSimulation
from spacerobot_fmu.animate import animation_record, write_animation
from spacerobot_fmu.animate.browser import screenshot
from spacerobot_fmu.paths import default_fmu_dir, default_out_dir

SERVO_DRIVE = 2
STEP = 0.01  # s: the page shows 50 frames a second
# name -> (planner FMU, robot FMU, the planner's planned attitude, run time, picture time, title)
RUNS = {
    "servicer": ("ServicerPlanner.fmu", "Servicer.fmu", [f"base.quaternion_plan.{c}" for c in "wxyz"], 22.0, 9.0,
                 "Servicer: grapple, tool and boom arms follow ServicerPlanner's plan to a 3D base attitude"),
    "paper_robot": ("PolynomialPlanner.fmu", "SpaceRobot.fmu", ["base.theta_plan"], 10.0, 5.0,
                    "The paper's robot (Rathee & Pathak 2015) follows PolynomialPlanner's plan: base 0 -> 5 deg"),
}


def animate(name: str, fmu_dir: Path, out_dir: Path) -> tuple[Path, float]:
    planner, robot, plan, stop, picture_time, title = RUNS[name]
    paths = {"planner": fmu_dir / planner, "robot": fmu_dir / robot}
    record = animation_record(paths["robot"]) + [f"planner.{n}" for n in plan]
    with CoSimulation(paths, parameters={"robot": {"drive": SERVO_DRIVE}}, record=record, stop_time=stop) as sim:
        sim.run(stop, STEP)
        page = write_animation(sim, out_dir / f"{name}.html", title=title)
    return page, picture_time


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pictures", help="also write DIR/animation_<name>.png")
    args = parser.parse_args(argv)
    out_dir = default_out_dir() / "animations"
    for name in RUNS:
        page, picture_time = animate(name, default_fmu_dir(), out_dir)
        print(f"wrote {page}")
        if args.pictures:
            print(f"wrote {screenshot(page, Path(args.pictures) / f'animation_{name}.png', picture_time)}")


if __name__ == "__main__":
    main()
