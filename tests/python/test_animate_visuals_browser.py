"""A page drawn from a URDF's visuals (box, cylinder, sphere, STL mesh) in Debian's headless
Chromium with the network off: no console error, something drawn. Its own module: Playwright's
sync API runs one browser session per thread, and test_animate_browser.py keeps one open for
its whole module."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image

from spacerobot_fmu.animate import write_animation
from spacerobot_fmu.animate.browser import offline_page

import animation_runs
import conftest


def test_a_page_with_the_urdfs_visuals_draws_them_without_error(tmp_path):
    urdf = animation_runs.urdf_with_visuals(tmp_path / "robot")
    results = animation_runs.run(animation_runs.SERVICER, tmp_path / "run.csv")
    page = write_animation(results, tmp_path / "run.html", robot=conftest.DIST / "Servicer.fmu", urdf=urdf)
    with offline_page(page) as opened:
        arms = opened.page.evaluate("spacerobotAnimation.linkPoses(0).arms.length")
        opened.page.evaluate("spacerobotAnimation.setFrame(spacerobotAnimation.frameCount >> 1)")
        image = np.asarray(Image.open(io.BytesIO(opened.page.screenshot())).convert("RGB"))
        assert opened.errors == [] and opened.network_requests == []
    assert arms == 3
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 100
