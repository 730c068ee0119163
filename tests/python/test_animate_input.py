"""What the animation page is made of, without a browser: bad recordings and URDFs that do
not match the FMU are refused with a message naming what is missing or differs, and nothing
is written; a URDF's visuals land in the FMU's body frames; a robot TOML gives the same page
robot as its FMU; the frames the page keeps."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from spacerobot_fmu.animate import AnimationInputError, write_animation
from spacerobot_fmu.animate.__main__ import cli
from spacerobot_fmu.animate.description import normalized_robot_of_fmu, page_robot, urdf_link_frames
from spacerobot_fmu.animate.recording import FRAMES_PER_SECOND, frame_indices

import animation_runs
import conftest

SERVICER_FMU = conftest.DIST / "Servicer.fmu"
SERVICER_URDF = animation_runs.SERVICER_URDF
SERVICER_ARMS = {"grapple": 4, "tool": 3, "boom": 3}


def recording(drop=(), rows=101, arms=SERVICER_ARMS, extra=()) -> np.ndarray:
    """A Servicer recording of `rows` points over 1 s with the base at rest, without the
    columns in `drop`."""
    names = ["time", "robot.base.x", "robot.base.y", "robot.base.z"]
    names += [f"robot.base.quaternion.{c}" for c in "wxyz"]
    names += [f"robot.{arm}.q[{i}]" for arm, n in arms.items() for i in range(1, n + 1)]
    names = [n for n in names if n not in drop] + list(extra)
    data = np.zeros(rows, dtype=[(n, float) for n in names])
    data["time"] = np.linspace(0.0, 1.0, rows)
    if "robot.base.quaternion.w" in names:
        data["robot.base.quaternion.w"] = 1.0
    return data


def refused(tmp_path, message: str, recording_=None, **kwargs):
    out = tmp_path / "page.html"
    with pytest.raises(AnimationInputError, match=message):
        write_animation(recording() if recording_ is None else recording_, out,
                        **({"robot": SERVICER_FMU} | kwargs))
    assert list(tmp_path.iterdir()) == [], "something was written"


def test_a_good_recording_makes_a_page(tmp_path):
    page = write_animation(recording(), tmp_path / "page.html", robot=SERVICER_FMU)
    text = page.read_text()
    assert "three" in text.lower() and 'id="spacerobot-animation"' in text
    assert not re.search(r"""(src|href)=["']https?:""", text), "the page loads something from the network"
    assert [p.name for p in tmp_path.iterdir()] == ["page.html"]


@pytest.mark.parametrize("missing", ["robot.base.z", "robot.base.x", "robot.base.quaternion.y"])
def test_a_recording_without_the_base_pose_is_refused(tmp_path, missing):
    refused(tmp_path, re.escape(missing), recording(drop=[missing]))


def test_a_recording_without_a_joint_is_refused_naming_it(tmp_path):
    refused(tmp_path, r"lacks robot\.tool\.q\[2\], robot\.boom\.q\[3\] ",
            recording(drop=["robot.tool.q[2]", "robot.boom.q[3]"]))


def test_a_recording_without_an_attitude_is_refused(tmp_path):
    drop = [f"robot.base.quaternion.{c}" for c in "wxyz"]
    refused(tmp_path, "lacks the base attitude", recording(drop=drop))


def test_a_recording_with_nan_is_refused_naming_the_column(tmp_path):
    data = recording()
    data["robot.boom.q[1]"][40] = np.nan
    refused(tmp_path, r"non-finite values in robot\.boom\.q\[1\]$", data)


def test_a_recording_of_two_robots_needs_the_instance(tmp_path):
    refused(tmp_path, r"several robots \['robot', 'spare'\]", recording(extra=["spare.base.theta"]))
    page = write_animation(recording(extra=["spare.base.theta"]), tmp_path / "page.html", robot=SERVICER_FMU,
                           instance="robot")
    assert page.is_file()


def test_a_3d_robot_is_not_animated_from_a_yaw_angle(tmp_path):
    drop = [f"robot.base.quaternion.{c}" for c in "wxyz"]
    refused(tmp_path, r"robot\.base\.quaternion\.w", recording(drop=drop, extra=["robot.base.theta"]))


def test_a_fmu_without_a_robot_is_refused(tmp_path):
    refused(tmp_path, "no resources/robot.toml", robot=conftest.DIST / "Oscillator.fmu")


def test_another_robots_urdf_is_refused_naming_the_joints(tmp_path):
    refused(tmp_path, "joint grapple_shoulder_yaw is not in the URDF.*URDF joint mission_shoulder is not in",
            urdf=conftest.ROOT / "robots" / "paper.urdf")


def _edited_urdf(tmp_path, edit) -> str:
    tree = ET.parse(SERVICER_URDF)
    edit(tree.getroot())
    path = tmp_path.parent / f"{tmp_path.name}-edited.urdf"
    tree.write(path)
    return path


def _joint(root, name):
    return next(j for j in root.findall("joint") if j.get("name") == name)


def test_a_urdf_with_another_joint_origin_is_refused(tmp_path):
    urdf = _edited_urdf(tmp_path, lambda r: _joint(r, "tool_pitch").find("origin").set("xyz", "0.12 0 0.001"))
    refused(tmp_path, "joint tool_pitch's origin differs", urdf=urdf)


def test_a_urdf_with_another_base_attachment_is_refused(tmp_path):
    urdf = _edited_urdf(tmp_path, lambda r: _joint(r, "boom_base").find("origin").set("xyz", "0 0.5 0.31"))
    refused(tmp_path, "joint boom_base's origin differs", urdf=urdf)


def test_a_urdf_with_another_axis_is_refused(tmp_path):
    urdf = _edited_urdf(tmp_path, lambda r: _joint(r, "tool_yaw").find("axis").set("xyz", "0 0.8 0.6"))
    refused(tmp_path, "joint tool_yaw's axis differs", urdf=urdf)


def test_the_cli_refuses_with_the_message_and_writes_nothing(tmp_path, capsys):
    csv = tmp_path / "run.csv"
    data = recording(drop=["robot.grapple.q[4]"])
    np.savetxt(csv, data.view(float).reshape(len(data), -1), delimiter=",", header=",".join(data.dtype.names),
               comments="")
    out = tmp_path / "out" / "page.html"
    assert cli([str(csv), "--robot", str(SERVICER_FMU), "--out", str(out)]) == 1
    assert "lacks robot.grapple.q[4]" in capsys.readouterr().err
    assert not out.parent.exists()


def test_the_urdfs_visuals_sit_in_the_fmus_body_frames(tmp_path):
    urdf = animation_runs.urdf_with_visuals(tmp_path)
    normalized = normalized_robot_of_fmu(SERVICER_FMU)
    robot = page_robot(normalized, urdf)
    # the FMU's base frame is at the base CM: the URDF bus frame sits at -CM in it
    grapple0 = normalized["arms"][0]["joints"][0]["origin"]["xyz"]
    cm = np.array([0.6, 0.1, 0.2]) - grapple0
    (box,) = robot["base"]["visuals"]
    assert box["type"] == "box" and box["size"] == [1.0, 1.2, 0.9]
    assert np.allclose(box["xyz"], np.array([0.1, 0.2, 0.3]) - cm, atol=1e-12)
    grapple = robot["arms"][0]["joints"]
    (cylinder,) = grapple[1]["visuals"]
    assert cylinder["type"] == "cylinder" and np.allclose(cylinder["rpy"], [0, np.pi / 2, 0])
    # the camera is fixed to grapple_l3 at xyz 0.3 0 0.06, rpy 0 -0.3 0
    (sphere,) = grapple[2]["visuals"]
    assert sphere["type"] == "sphere" and np.allclose(sphere["xyz"], [0.3, 0, 0.06]) and np.allclose(sphere["rpy"], [0, -0.3, 0])
    (mesh,) = robot["arms"][1]["joints"][0]["visuals"]
    assert mesh["type"] == "mesh" and mesh["format"] == "stl" and mesh["scale"] == [2.0, 2.0, 2.0]
    # links without visuals keep their capsule
    assert [v["type"] for v in grapple[3]["visuals"]] == ["capsule"]
    assert grapple[3]["visuals"][0]["to"] == normalized["arms"][0]["tip"]


def test_a_urdf_whose_mesh_is_missing_is_refused(tmp_path):
    urdf = animation_runs.urdf_with_visuals(tmp_path / "robot")
    (tmp_path / "robot" / "meshes" / "plate.stl").unlink()
    out = tmp_path / "page.html"
    with pytest.raises(AnimationInputError, match="mesh package://servicer/meshes/plate.stl not found"):
        write_animation(recording(), out, robot=SERVICER_FMU, urdf=urdf)
    assert not out.exists()


def test_the_urdf_links_map_onto_the_fmus_bodies():
    frames = urdf_link_frames(normalized_robot_of_fmu(SERVICER_FMU), SERVICER_URDF)
    assert frames["grapple_l1"][0] == (0, 0) and frames["grapple_hand"][0] == (0, 3)
    assert frames["star_tracker"][0] is None and frames["grapple_tool_point"][0] == (0, 3)
    # the tool point is the FMU's grapple tip
    assert np.allclose(frames["grapple_tool_point"][1][:3, 3], [0.18, 0, 0])


def test_a_robot_toml_gives_the_robot_of_its_fmu(tmp_path):
    from_toml = write_animation(recording(), tmp_path / "toml.html", robot=conftest.ROOT / "robots" / "example3d.toml")
    from_fmu = write_animation(recording(), tmp_path / "fmu.html", robot=SERVICER_FMU, urdf=SERVICER_URDF,
                               title="toml")

    def page_robot_of(page):
        text = page.read_text()
        start = text.index('id="spacerobot-animation">') + len('id="spacerobot-animation">')
        return json.loads(text[start:text.index("</script>", start)])["robot"]

    assert page_robot_of(from_toml) == page_robot_of(from_fmu)


def test_the_page_keeps_50_frames_a_second_and_the_last():
    time = np.arange(0, 2001) * 1e-3
    rows = frame_indices(time)
    assert len(rows) == 2 * FRAMES_PER_SECOND + 1
    assert rows[0] == 0 and rows[-1] == 2000 and np.allclose(np.diff(time[rows]), 1 / FRAMES_PER_SECOND)
    assert list(frame_indices(np.array([0.0, 0.5, 0.51]))) == [0, 1, 2]


def test_the_readmes_animation_example_runs_as_printed():
    text = (conftest.ROOT / "README.md").read_text()
    section = text[text.index("## Animation"):]
    code = textwrap.dedent(re.search(r"```python\n(.*?)\n\s*```", section, re.S).group(1))
    run = subprocess.run([sys.executable, "-c", code], cwd=conftest.ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    page = conftest.ROOT / run.stdout.strip().splitlines()[-1]
    assert page.is_file() and page.stat().st_size > 100_000
