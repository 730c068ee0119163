"""The README's worked examples run as printed (from the repository root, on dist/)."""

import re
import subprocess
import sys
import textwrap

from conftest import ROOT


def python_block_after(heading):
    text = (ROOT / "README.md").read_text()
    section = text[text.index(heading):]
    return textwrap.dedent(re.search(r"```python\n(.*?)\n\s*```", section, re.S).group(1))


def test_plan_its_motion_runs_as_printed():
    """The planner -> robot co-simulation of "Plan its motion": the plan is exact and the robot's
    final attitude equals the planned one to the tracking error."""
    code = python_block_after("## Plan its motion")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.strip().splitlines()
    residual = float(re.search(r"residual \[([^\]]+)\]", lines[0]).group(1))
    assert residual <= 1e-10, lines[0]
    robot, plan = ([float(v) for v in group.split(",")] for group in re.findall(r"\[([^\]]*)\]", lines[1]))
    assert max(abs(a - b) for a, b in zip(robot, plan)) < 1e-9, lines[1]


def test_export_your_own_robot_runs_as_printed():
    """The voltage-drive example of "Export your own robot" runs on the exported Servicer."""
    code = python_block_after("## Export your own robot")
    run = subprocess.run([sys.executable, "-c", code + "\nprint(result['base.theta'][-1])"], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert abs(float(run.stdout.strip().splitlines()[-1])) > 0.0


def test_drive_it_runs_as_printed():
    """The servo-drive example of "Drive it": the joint ends on its target to the tracking error."""
    code = python_block_after("## Drive it")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    error = float(run.stdout.strip().splitlines()[-1].split()[-1])
    assert abs(error) < 1e-6, run.stdout
