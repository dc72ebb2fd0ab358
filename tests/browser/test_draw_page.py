"""The page of `whipple draw --output FILE.html` (the bicycle at rest) in headless Chromium
with the network off, as tests/browser/test_animation_page.py drives it: it loads without a
console error; the mass centres read back from the drawn spheres (window.whippleViewer.pose()
.mass_centres) are the parameters' (x_B, 0, z_B), (x_H, 0, z_H) and the wheels' hubs; the
inertia ellipsoids are shown, and the checkbox hides them; a screenshot shows the bodies'
colours. Chromium, chromedriver and selenium are required (docs/animation.md, "Tests")."""
import subprocess

import pytest
from PIL import Image

from browser_page import WHIPPLE, browser, load  # noqa: F401 (browser: a fixture)
from test_animation_page import bicycle_parameters

# The page at rest writes positions to 1e-17 m (whipple/animation/animation_data.hpp,
# kRestPositionDecimals) and every rotation of the rest pose is the identity, so that each
# drawn mass centre is a sum of two parameters of order 1 m, to rounding (about 1e-16 m).
MASS_CENTRE_TOLERANCE = 1e-12


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    path = tmp_path_factory.mktemp("draw") / "benchmark.html"
    subprocess.run([WHIPPLE, "draw", "--output", str(path)], check=True, capture_output=True)
    return path


def test_draw_page_loads_without_console_error(browser, page):
    assert load(browser, page) == []
    assert browser.execute_script("return window.whippleViewer.duration;") == 0


def test_drawn_mass_centres_are_the_parameters(browser, page):
    assert load(browser, page) == []
    p = bicycle_parameters()
    drawn = browser.execute_script("return window.whippleViewer.pose().mass_centres;")
    want = {"B": [p["xB"], 0, p["zB"]], "H": [p["xH"], 0, p["zH"]], "R": [0, 0, -p["rR"]], "F": [p["w"], 0, -p["rF"]]}
    for name, point in want.items():
        for i in range(3):
            assert abs(drawn[name][i] - point[i]) < MASS_CENTRE_TOLERANCE, f"{name}: {drawn[name]} vs {point}"


def test_ellipsoids_are_shown_and_the_checkbox_hides_them(browser, page, tmp_path):
    assert load(browser, page) == []
    assert browser.execute_script("return document.getElementById('ellipsoids').checked;")
    shots = []
    for k in range(2):
        shot = tmp_path / f"shot{k}.png"
        browser.save_screenshot(str(shot))
        shots.append(list(Image.open(shot).convert("RGB").getdata()))
        browser.execute_script("document.getElementById('ellipsoids').click();")
    # The translucent ellipsoids tint the background: hiding them changes many pixels.
    changed = sum(1 for a, b in zip(*shots) if a != b)
    assert changed > 5000, f"{changed} pixels changed when the ellipsoids were hidden"
    red = sum(1 for r, g, b in shots[1] if r > 110 and g < 0.42 * r and b < 0.42 * r)
    assert red > 200, "the rear frame (red) is drawn"
