"""The animation page: one HTML file that holds the viewer bundle (web/, three.js and the
kinematics, built by `make viewer`) and the run's data, so it plays from file:// with no
network.

May import: the standard library, ..paths, .errors.
"""

from __future__ import annotations

import html
import json
import re
from pathlib import Path

from ..paths import repository_root
from .errors import AnimationInputError

PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<link rel="icon" href="data:,">
<style>
html, body {{ margin: 0; height: 100%; overflow: hidden; background: #14182b; font: 14px sans-serif; color: #e8eaf2; }}
#overlay {{ position: fixed; top: 10px; left: 12px; pointer-events: none; text-shadow: 0 0 3px #000; }}
#title {{ font-size: 16px; font-weight: bold; margin-bottom: 4px; }}
#controls {{ position: fixed; left: 0; right: 0; bottom: 0; display: flex; gap: 10px; align-items: center;
  padding: 8px 12px; background: rgba(20, 24, 43, 0.85); }}
#slider {{ flex: 1; }}
button, select {{ font: inherit; }}
</style>
</head>
<body>
<div id="overlay"><div id="title"></div><div id="legend"></div></div>
<div id="controls">
<button id="play" type="button">play</button>
<input id="slider" type="range" min="0" max="0" step="1" value="0" aria-label="time">
<span id="time"></span>
<label>speed <select id="speed">
<option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option>
<option value="2">2x</option><option value="4">4x</option><option value="8">8x</option></select></label>
</div>
<script type="application/json" id="spacerobot-animation">{data}</script>
<script>{viewer}</script>
</body>
</html>
"""


def viewer_bundle() -> Path:
    """web/dist/viewer.js of the checkout (of the working directory outside one)."""
    root = repository_root()
    return (root if root is not None else Path.cwd()) / "web" / "dist" / "viewer.js"


def _inline(text: str) -> str:
    # inside <script>, only "</script" ends the element; "<\/" means "</" in JS strings and JSON
    return re.sub(r"</(script)", r"<\\/\1", text, flags=re.IGNORECASE)


def page_html(title: str, data: dict) -> str:
    bundle = viewer_bundle()
    if not bundle.is_file():
        raise AnimationInputError(f"the viewer bundle {bundle} is not built: run make viewer")
    payload = json.dumps({"title": title, **data}, separators=(",", ":"), allow_nan=False)
    return PAGE.format(title=html.escape(title), data=_inline(payload), viewer=_inline(bundle.read_text()))


def write_page(path: Path, text: str) -> Path:
    """Writes the page whole or not at all (a temporary file renamed into place)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text)
    partial.replace(path)
    return path
