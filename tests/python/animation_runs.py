"""The runs the animation tests animate: the Servicer (3D) following ServicerPlanner's plan in
servo drive, and the paper robot (planar) following PolynomialPlanner's, each recorded with
every output the page and its checks need (base pose, joint angles, tips, system CM, plan)."""

from __future__ import annotations

from dataclasses import dataclass
import xml.etree.ElementTree as ET
from pathlib import Path

from spacerobot_fmu import CoSimulation

import conftest

QUATERNION = "wxyz"
SERVO_DRIVE = 2
SERVICER_URDF = conftest.ROOT / "robots" / "example3d.urdf"


@dataclass(frozen=True)
class RunSpec:
    planner: str
    robot: str
    arms: dict[str, int]  # arm -> number of joints
    planar: bool
    stop_time: float
    step: float

    def record(self) -> list[str]:
        coords = "xy" if self.planar else "xyz"
        robot = ["base.x", "base.y"] + (["base.theta"] if self.planar else
                                        ["base.z"] + [f"base.quaternion.{c}" for c in QUATERNION])
        robot += [f"{arm}.q[{i}]" for arm, n in self.arms.items() for i in range(1, n + 1)]
        robot += [f"{arm}.tip.{c}" for arm in self.arms for c in coords] + [f"system.cm.{c}" for c in coords]
        planner = ["base.theta_plan"] if self.planar else [f"base.quaternion_plan.{c}" for c in QUATERNION]
        return [f"robot.{n}" for n in robot] + [f"planner.{n}" for n in planner]


SERVICER = RunSpec("ServicerPlanner.fmu", "Servicer.fmu", {"grapple": 4, "tool": 3, "boom": 3}, False, 22.0, 0.01)
PAPER = RunSpec("PolynomialPlanner.fmu", "SpaceRobot.fmu", {"mission": 2, "balance": 2}, True, 10.0, 0.01)


def run(spec: RunSpec, csv: Path):
    """Co-simulates the run, writes its CSV and returns its results (a structured array)."""
    paths = {"planner": conftest.DIST / spec.planner, "robot": conftest.DIST / spec.robot}
    with CoSimulation(paths, parameters={"robot": {"drive": SERVO_DRIVE}}, record=spec.record(),
                      stop_time=spec.stop_time) as sim:
        sim.run(spec.stop_time, spec.step)
        sim.write_csv(csv)
        return sim.results()


def urdf_with_visuals(directory: Path) -> Path:
    """The Servicer's URDF with a visual of each kind on a base, a link and a fixed child."""
    (directory / "meshes").mkdir(parents=True)
    (directory / "meshes" / "plate.stl").write_text(
        "solid plate\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
        "endloop\nendfacet\nendsolid plate\n")
    visuals = {
        "bus": '<visual><origin xyz="0.1 0.2 0.3"/><geometry><box size="1 1.2 0.9"/></geometry></visual>',
        "grapple_l2": '<visual><origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>'
                      '<geometry><cylinder radius="0.05" length="0.6"/></geometry></visual>',
        "grapple_camera": '<visual><geometry><sphere radius="0.04"/></geometry></visual>',
        "tool_l1": '<visual><geometry><mesh filename="package://servicer/meshes/plate.stl" scale="2 2 2"/>'
                   '</geometry></visual>',
    }

    def add(root):
        for link in root.findall("link"):
            if link.get("name") in visuals:
                link.append(ET.fromstring(visuals[link.get("name")]))

    tree = ET.parse(SERVICER_URDF)
    add(tree.getroot())
    path = directory / "servicer.urdf"
    tree.write(path)
    return path
