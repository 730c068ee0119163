"""Every per-joint variable of an exported random URDF robot (and of its planner) says which URDF
joint it is: its description ends with "URDF joint <name>" for the joint `[i]` of its arm."""

import re

from fmpy import read_model_description

from conftest import export_robot
from robots import load_robot, write_random_robot

PER_JOINT = re.compile(r"^(\w+)\.[\w.]*?\[(\d+)\]")


def test_random_robot_variables_name_their_urdf_joints(exporter, tmp_path):
    toml_path = write_random_robot(tmp_path, 2401, 3, (3, 2, 4))
    robot = load_robot(toml_path)
    checked = 0
    for suffix in ("", "Planner"):
        fmu = export_robot(exporter, toml_path, tmp_path / "out", robot.model + suffix)
        for v in read_model_description(str(fmu)).modelVariables:
            m = PER_JOINT.match(v.name)
            if not m or m.group(1) not in robot.arms:
                continue
            joint = robot.arms[m.group(1)][int(m.group(2)) - 1]
            assert v.description.endswith(f"URDF joint {joint}"), (v.name, v.description)
            checked += 1
    assert checked > 100, checked
