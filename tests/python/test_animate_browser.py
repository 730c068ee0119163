"""The animation page in a real browser: Debian's headless Chromium opens it from file:// with
the network off; it reports no console error and asks for nothing from the network; the tips
and the system CM the page computes equal the FMU's outputs to 1e-9 m; the pictures at t = 0
and t = end differ and are not blank; play and the slider move the frame."""

from __future__ import annotations

import io


import numpy as np
import pytest
from PIL import Image

from spacerobot_fmu.animate import write_animation
from spacerobot_fmu.animate.browser import offline_page

import animation_runs
import conftest

TOLERANCE = 1e-9  # m
CASES = {"servicer": animation_runs.SERVICER, "paper": animation_runs.PAPER}


@pytest.fixture(scope="module", params=sorted(CASES))
def shown(request, tmp_path_factory):
    """(run spec, results, the open page) per robot."""
    spec = CASES[request.param]
    directory = tmp_path_factory.mktemp(f"animation-{request.param}")
    results = animation_runs.run(spec, directory / "run.csv")
    page = write_animation(directory / "run.csv", directory / "run.html", robot=conftest.DIST / spec.robot)
    with offline_page(page) as opened:
        yield spec, results, opened


def sample_frames(page) -> list[int]:
    n = page.evaluate("spacerobotAnimation.frameCount")
    return [0, n // 3, (2 * n) // 3, n - 1]


def picture(page, frame: int) -> np.ndarray:
    page.evaluate(f"spacerobotAnimation.setFrame({frame})")
    return np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB")).astype(int)


def test_the_page_opens_offline_with_no_error(shown):
    _, _, opened = shown
    assert opened.errors == []
    assert opened.network_requests == []
    assert opened.page.evaluate("spacerobotAnimation.frameCount") > 100


def test_the_network_is_off(shown):
    _, _, opened = shown
    outcome = opened.page.evaluate(
        "fetch('http://127.0.0.1:9/probe').then(() => 'reached', () => 'refused')")
    assert outcome == "refused"
    assert opened.network_requests == ["http://127.0.0.1:9/probe"]
    opened.network_requests.clear()
    opened.errors.clear()  # the refused fetch logs an error of its own


def test_the_pages_tips_and_cm_are_the_fmus_outputs(shown):
    spec, results, opened = shown
    coords = "xy" if spec.planar else "xyz"
    times = opened.page.evaluate("spacerobotAnimation.times")
    for frame in sample_frames(opened.page):
        row = int(np.flatnonzero(results["time"] == times[frame])[0])
        tips = opened.page.evaluate(f"spacerobotAnimation.tips({frame})")
        for arm in spec.arms:
            expected = [results[f"robot.{arm}.tip.{c}"][row] for c in coords]
            assert np.allclose(tips[arm][: len(coords)], expected, atol=TOLERANCE, rtol=0), (arm, times[frame])
            if spec.planar:
                assert abs(tips[arm][2]) <= TOLERANCE
        cm = opened.page.evaluate(f"spacerobotAnimation.systemCm({frame})")
        expected = [results[f"robot.system.cm.{c}"][row] for c in coords]
        assert np.allclose(cm[: len(coords)], expected, atol=TOLERANCE, rtol=0), times[frame]


def test_the_tips_move_in_the_run(shown):
    spec, _, opened = shown
    last = opened.page.evaluate("spacerobotAnimation.frameCount") - 1
    start = opened.page.evaluate("spacerobotAnimation.tips(0)")
    end = opened.page.evaluate(f"spacerobotAnimation.tips({last})")
    moved = max(np.linalg.norm(np.subtract(end[arm], start[arm])) for arm in spec.arms)
    assert moved > 0.05


def test_the_pictures_at_start_and_end_differ_and_are_not_blank(shown):
    _, _, opened = shown
    last = opened.page.evaluate("spacerobotAnimation.frameCount") - 1
    start, end = picture(opened.page, 0), picture(opened.page, last)
    for image in (start, end):
        colours = np.unique(image.reshape(-1, 3), axis=0)
        assert len(colours) > 100, "a blank or flat picture"
        background = image[5, image.shape[1] // 2]
        assert np.mean(np.any(image != background, axis=2)) > 0.05, "hardly anything drawn"
    changed = np.mean(np.any(np.abs(start - end) > 30, axis=2))
    assert changed > 0.002, f"only {changed:.4%} of the pixels changed between t = 0 and t = end"
    assert opened.errors == []


def test_play_and_the_slider_move_the_frame(shown):
    _, _, opened = shown
    page = opened.page
    page.evaluate("spacerobotAnimation.setFrame(0)")
    page.select_option("#speed", "0.5")  # slow enough that the run does not end before the pause
    page.click("#play")
    page.wait_for_function("spacerobotAnimation.frame() > 0", timeout=10_000)
    page.click("#play")  # pause
    paused_at = page.evaluate("spacerobotAnimation.frame()")
    page.wait_for_timeout(300)
    assert page.evaluate("spacerobotAnimation.frame()") == paused_at
    page.fill("#slider", "7")
    page.dispatch_event("#slider", "input")
    assert page.evaluate("spacerobotAnimation.frame()") == 7
    assert "t = " in page.inner_text("#time")
    assert opened.errors == []

