"""python -m spacerobot_fmu.animate: a run's recording (CSV) -> its animation page (HTML)."""

from __future__ import annotations

import argparse
import sys

from . import AnimationInputError, write_animation


def cli(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m spacerobot_fmu.animate",
        description="Write one self-contained HTML page that plays a run's recording in 3D, offline.")
    parser.add_argument("recording", help="CSV written by CoSimulation.write_csv")
    parser.add_argument("--robot", required=True, help="the robot's FMU (or its robot TOML)")
    parser.add_argument("--urdf", help="draw this URDF's <visual> elements (a robot TOML brings its own)")
    parser.add_argument("--instance", help="the robot's instance in the recording (when it has several robots)")
    parser.add_argument("--title", help="the page's title")
    parser.add_argument("--out", required=True, help="the HTML file to write")
    args = parser.parse_args(argv)
    try:
        path = write_animation(args.recording, args.out, robot=args.robot, urdf=args.urdf, instance=args.instance,
                               title=args.title)
    except AnimationInputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(cli())
