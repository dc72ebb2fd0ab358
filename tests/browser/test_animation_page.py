"""The animation page of `whipple simulate --animation` in headless Chromium with the network
off (a proxy that refuses every connection): the page of the section 8 run and of a run that
falls loads without a console error; after seek(t) at 10 sample times, the pose read back from
the drawn objects (window.whippleViewer.pose()) is the CSV's sample at t, and between two
samples the rear contact lies between theirs; a screenshot holds the colours of the wheels and
frames; play advances the shown time. The browser set-up is browser_page.py's (docs/animation.md,
"Tests")."""
import csv
import json
import math
import subprocess
import time

import pytest
from PIL import Image

from browser_page import WHIPPLE, browser, load, start_browser  # noqa: F401 (browser: a fixture)

# The runs: the paper's section 8 run (the defaults) and its push at 1 m/s, whose front wheel
# lifts off within 3 s.
RUNS = {"section8": [], "fall": ["--speed", "1", "--duration", "3"]}

# The page writes positions to 1e-10 m (rounding 5e-11 m) and quaternions to 1e-12
# (whipple/animation/animation_data.hpp), and the viewer only multiplies them by the exact
# 0/+-1 rotation into three.js's axes and back: 1e-9 m and 1e-9 rad hold the drawn pose to
# the run with room for both roundings.
POSITION_TOLERANCE = 1e-9
ANGLE_TOLERANCE = 1e-9


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [header.split(" [")[0] for header in rows[0]]
    return [dict(zip(names, map(float, row))) for row in rows[1:]]


def angle_difference(a, b):
    """a - b wrapped to [-pi, pi): angles equal modulo 2 pi differ by about 0."""
    return (a - b + math.pi) % (2 * math.pi) - math.pi


def bicycle_parameters():
    """The benchmark bicycle's parameters (Table 1) as `whipple params --json` gives them."""
    run = subprocess.run([WHIPPLE, "params", "--json"], check=True, capture_output=True, text=True)
    return {name: entry["value"] for name, entry in json.loads(run.stdout)["parameters"].items()}


def front_contact(p, s):
    """The front wheel's lowest rim point at the CSV sample s, from the coordinates alone: the
    chain of section 3(b) (whipple/nonlinear/kinematics.hpp) and the contact of
    whipple/nonlinear/contact.hpp written out again here, independently of the library."""
    def mul(A, B):
        return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

    def apply(A, v):
        return [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]

    def add(a, b, scale=1.0):
        return [a[i] + scale * b[i] for i in range(3)]

    c, s_ = math.cos, math.sin
    psi, phi, th, delta = s["psi"], s["phi"], s["theta_B"], s["delta"]
    Rz = [[c(psi), -s_(psi), 0], [s_(psi), c(psi), 0], [0, 0, 1]]
    Rx = [[1, 0, 0], [0, c(phi), -s_(phi)], [0, s_(phi), c(phi)]]
    Ry = [[c(th), 0, s_(th)], [0, 1, 0], [-s_(th), 0, c(th)]]
    R_NL = mul(Rz, Rx)
    R_NB = mul(R_NL, Ry)
    lam = p["lam"]
    e = [math.sin(lam), 0.0, math.cos(lam)]
    cd, sd = c(delta), s_(delta)
    cross = [[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]]
    R_BH = [[cd * (i == j) + sd * cross[i][j] + (1 - cd) * e[i] * e[j] for j in range(3)] for i in range(3)]
    R_NH = mul(R_NB, R_BH)
    z_L = [R_NL[i][2] for i in range(3)]
    p_Ro = add([s["x_P"], s["y_P"], 0.0], z_L, -p["rR"])
    p_S = add(p_Ro, apply(R_NB, [p["w"] + p["c"], 0.0, p["rR"]]))
    p_Fo = add(p_S, apply(R_NH, [-p["c"], 0.0, -p["rF"]]))
    n = [R_NH[i][1] for i in range(3)]
    d = [-n[2] * n[i] + (1.0 if i == 2 else 0.0) for i in range(3)]
    norm = math.sqrt(sum(x * x for x in d))
    return add(p_Fo, d, p["rF"] / norm), p_Ro


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pages")
    made = {}
    for name, arguments in RUNS.items():
        page, table = folder / f"{name}.html", folder / f"{name}.csv"
        subprocess.run([WHIPPLE, "simulate", *arguments, "--csv", str(table), "--animation", str(page)],
                       check=True, capture_output=True)
        made[name] = (page, read_csv(table))
    return made


@pytest.mark.parametrize("run", RUNS)
def test_page_loads_without_console_error(browser, pages, run):
    page, samples = pages[run]
    assert load(browser, page) == []
    assert browser.execute_script("return window.whippleViewer.duration;") == samples[-1]["t"]


@pytest.mark.parametrize("run", RUNS)
def test_drawn_pose_is_the_csv_sample_after_seek(browser, pages, run):
    page, samples = pages[run]
    assert load(browser, page) == []
    parameters = bicycle_parameters()
    for k in range(10):
        s = samples[k * (len(samples) - 1) // 9]  # sample times from the first to the last (the event)
        pose = browser.execute_script("window.whippleViewer.seek(arguments[0]); return window.whippleViewer.pose();",
                                      s["t"])
        where = f"{run}, t = {s['t']}"
        assert pose["t"] == s["t"], where
        rear = pose["rear_contact"]
        assert abs(rear[0] - s["x_P"]) < POSITION_TOLERANCE, where
        assert abs(rear[1] - s["y_P"]) < POSITION_TOLERANCE, where
        assert abs(rear[2]) < POSITION_TOLERANCE, where
        for name in ("phi", "delta", "theta_B"):
            assert abs(pose[name] - s[name]) < ANGLE_TOLERANCE, f"{where}: {name}"
        for name in ("theta_R", "theta_F"):
            assert abs(angle_difference(pose[name], s[name])) < ANGLE_TOLERANCE, f"{where}: {name}"
        front, rear_centre = front_contact(parameters, s)
        for i in range(3):
            assert abs(pose["front_contact"][i] - front[i]) < POSITION_TOLERANCE, f"{where}: front contact"
            assert abs(pose["rear_wheel_centre"][i] - rear_centre[i]) < POSITION_TOLERANCE, f"{where}: rear hub"


@pytest.mark.parametrize("run", RUNS)
def test_seek_between_samples_shows_a_state_between_them(browser, pages, run):
    page, samples = pages[run]
    assert load(browser, page) == []
    for k in (0, len(samples) // 2, len(samples) - 2):
        a, b = samples[k], samples[k + 1]
        pose = browser.execute_script("window.whippleViewer.seek(arguments[0]); return window.whippleViewer.pose();",
                                      0.5 * (a["t"] + b["t"]))
        where = f"{run}, between t = {a['t']} and {b['t']}"
        assert pose["t"] == 0.5 * (a["t"] + b["t"]), where
        # Positions are interpolated linearly: each lies between the two samples' (to the
        # rounding of the page's data).
        for value, name in ((pose["rear_contact"][0], "x_P"), (pose["rear_contact"][1], "y_P")):
            low, high = sorted((a[name], b[name]))
            assert low - POSITION_TOLERANCE <= value <= high + POSITION_TOLERANCE, f"{where}: {name} = {value}"


def test_screenshot_shows_the_wheels_and_frames(browser, pages, tmp_path):
    page, _ = pages["section8"]
    assert load(browser, page) == []
    browser.execute_script("document.querySelector('[data-view=side]').click(); window.whippleViewer.seek(1.0);")
    shot = tmp_path / "shot.png"
    browser.save_screenshot(str(shot))
    pixels = list(Image.open(shot).convert("RGB").getdata())

    def count(test):
        return sum(1 for r, g, b in pixels if test(r, g, b))

    # The colours of viewer.html: rear frame red, front frame blue, rear wheel's sector orange,
    # front wheel's green, under the page's lights (hue, not exact values).
    counts = {
        "rear frame (red)": count(lambda r, g, b: r > 110 and g < 0.42 * r and b < 0.42 * r),
        "front frame (blue)": count(lambda r, g, b: b > 120 and r < 0.5 * b and g < 0.75 * b),
        "rear wheel (orange)": count(lambda r, g, b: r > 150 and 0.45 * r < g < 0.7 * r and b < 0.3 * r),
        "front wheel (green)": count(lambda r, g, b: g > 120 and r < 0.5 * g and b < 0.75 * g),
    }
    for name, n in counts.items():
        assert n > 50, f"{name}: {n} pixels of its colour in the screenshot"


def test_play_advances_and_pause_stops_the_shown_time(browser, pages):
    page, _ = pages["section8"]
    assert load(browser, page) == []
    browser.execute_script("window.whippleViewer.play();")
    time.sleep(0.8)
    t_playing = browser.execute_script("return window.whippleViewer.pose().t;")
    assert t_playing > 0.0
    browser.execute_script("window.whippleViewer.pause();")
    t_paused = browser.execute_script("return window.whippleViewer.pose().t;")
    time.sleep(0.3)
    assert browser.execute_script("return window.whippleViewer.pose().t;") == t_paused


if __name__ == "__main__":
    # The README's picture, taken by this file's browser (docs/README.md, "Regenerating them"):
    # /usr/bin/python3 tests/browser/test_animation_page.py PAGE.html SHOT.png
    import sys
    driver = start_browser()
    try:
        assert load(driver, sys.argv[1]) == []
        driver.execute_script("document.querySelector('[data-view=behind]').click(); window.whippleViewer.seek(2.5);")
        driver.save_screenshot(sys.argv[2])
    finally:
        driver.quit()
