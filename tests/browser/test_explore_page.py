"""The explorer page of `whipple explore` in headless Chromium with the network off, its model
run by the WebAssembly module, against the native program: the page loads without a console
error; run() for the section 8 run and 20 seeded random starts gives `whipple simulate
--integrator erk`'s status, final state and event time; criticalSpeeds() and eigenvalues(v)
give `whipple speeds` and `whipple eigen`, for the built-in bicycles and for a parameter changed
in the page (the same change in a file for the program); a set the rules refuse is refused
with the program's message. The browser set-up is browser_page.py's (docs/explore.md,
"Tests")."""
import json
import pathlib
import random
import re
import subprocess

import pytest

from browser_page import WHIPPLE, browser, load, start_browser  # noqa: F401 (browser: a fixture)

BICYCLES = ["benchmark", "simplified"]

# The same code as the program's with another libm (emscripten's musl against glibc): a
# last-bit difference of sin, cos or sqrt is carried along the run, and where it flips one of
# DOP853's accept/reject decisions the two runs part by up to the local error the tolerances
# allow (rtol 1e-10, atol 1e-12). 1e-9 is ten times that, for the states and the event times.
RUN_TOLERANCE = 1e-9
# The linear model is a few hundred operations on the parameters and a 4 x 4 eigenproblem,
# with no integration to carry a difference along: the rounding of the two libms' sin and cos
# of lambda, some ulp, amplified by the eigenproblem's conditioning, stays far below 1e-12.
LINEAR_TOLERANCE = 1e-12

START_OPTIONS = {"speed": "--speed", "lean": "--lean", "steer": "--steer", "lean_rate": "--lean-rate",
                 "steer_rate": "--steer-rate", "duration": "--duration", "lean_torque": "--lean-torque",
                 "steer_torque": "--steer-torque"}


def random_starts(count, seed=39):
    """Seeded starts from slow (falls) to fast, with steers and rates up to lift-off."""
    rng = random.Random(seed)
    return [{"speed": rng.uniform(0.5, 9.0), "lean": rng.uniform(-0.4, 0.4), "steer": rng.uniform(-0.4, 0.4),
             "lean_rate": rng.uniform(-2.0, 2.0), "steer_rate": rng.uniform(-4.0, 4.0), "duration": 3.0,
             "lean_torque": 0.0, "steer_torque": rng.choice([0.0, rng.uniform(-2.0, 2.0)])} for _ in range(count)]


def native(*arguments):
    run = subprocess.run([WHIPPLE, *arguments], capture_output=True, text=True)
    return run


def native_run(start, bicycle="benchmark"):
    arguments = ["simulate", "--integrator", "erk", "--json", "--bicycle", bicycle]
    for key, option in START_OPTIONS.items():
        if key in start:
            arguments += [option, repr(float(start[key]))]
    run = native(*arguments)
    if run.returncode == 2:  # refused: the page answers {status: "refused"} with the same message
        return {"status": "refused", "message": run.stderr.strip().removeprefix("whipple: ")}
    assert run.returncode in (0, 3), run.stderr
    return json.loads(run.stdout)


NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def expect_same_message(actual, expected, tolerance, where):
    """The same words; the numbers in them (an event's time, a force) within tolerance."""
    assert NUMBER.split(actual) == NUMBER.split(expected), f"{where}: {actual!r} against {expected!r}"
    for a, b in zip(NUMBER.findall(actual), NUMBER.findall(expected), strict=True):
        assert close(float(a), float(b), tolerance), f"{where}: {actual!r} against {expected!r}"


def close(a, b, tolerance):
    return abs(a - b) <= tolerance * max(1.0, abs(b))


def expect_close(actual, expected, tolerance, where, scale=1.0):
    """Numbers within tolerance * max(scale, |expected|), the rest equal."""
    if isinstance(expected, (int, float)) and not isinstance(expected, bool):
        assert abs(actual - expected) <= tolerance * max(scale, abs(expected)), \
            f"{where}: {actual} against the native {expected}"
    elif isinstance(expected, dict):
        assert sorted(actual) == sorted(expected), where  # selenium hands objects back in its own key order
        for key in expected:
            expect_close(actual[key], expected[key], tolerance, f"{where}.{key}", scale)
    else:
        assert actual == expected, where


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    folder = tmp_path_factory.mktemp("explore")
    made = {}
    for bicycle in BICYCLES:
        page = folder / f"{bicycle}.html"
        run = native("explore", "--bicycle", bicycle, "--output", str(page))
        assert run.returncode == 0, run.stderr
        made[bicycle] = page
    return made


def page_run(browser, start):
    return browser.execute_script("window.whippleExplorer.setStart(arguments[0]); return window.whippleExplorer.run();",
                                  start)


@pytest.mark.parametrize("bicycle", BICYCLES)
def test_page_loads_without_console_error(browser, pages, bicycle):
    assert load(browser, pages[bicycle], "whippleExplorer") == []


def expect_native_run(browser, start):
    page, program = page_run(browser, start), native_run(start)
    where = json.dumps(start)
    if program["status"] == "refused":
        assert page["status"] == "refused", where
        expect_same_message(page["message"], program["message"], RUN_TOLERANCE, where)
        return page["status"]
    if program["integrator"] == "ida":  # the program repeated by IDA a run DOP853 could not finish
        assert page["status"] == "failed", where
        assert program["note"] == f"the explicit integrator failed ({page['message']}); the run was repeated by IDA"
        return page["status"]
    assert page["status"] == program["status"], where
    assert page["steps"] > 0
    assert close(page["t_end"], program["t_end"], RUN_TOLERANCE), f"{where}: event time"
    expect_same_message(page["message"], program["message"], RUN_TOLERANCE, where)
    final, program_final = dict(page["final"]), dict(program["final"])
    # A contact force is known to RUN_TOLERANCE of the forces it balances, the weight (the
    # normal forces at the start): at a lift-off the normal force is the root found, zero to
    # the event time's tolerance times its rate, and no smaller relative to itself.
    weight = sum(program["initial"]["contact_forces"][wheel]["normal"] for wheel in ("rear", "front"))
    expect_close(final.pop("contact_forces"), program_final.pop("contact_forces"), RUN_TOLERANCE,
                 f"{where}: final contact forces", weight)
    expect_close(final, program_final, RUN_TOLERANCE, f"{where}: final")
    expect_close(page["energy"], program["energy"], RUN_TOLERANCE, f"{where}: energy")
    return page["status"]


def test_section8_run_is_the_programs(browser, pages):
    assert load(browser, pages["benchmark"], "whippleExplorer") == []
    assert expect_native_run(browser, {"speed": 4.6, "lean_rate": 0.5, "duration": 5.0}) == "completed"


def test_random_starts_are_the_programs(browser, pages):
    assert load(browser, pages["benchmark"], "whippleExplorer") == []
    statuses = [expect_native_run(browser, start) for start in random_starts(20)]
    # The starts reach both outcomes (the seed was chosen for it).
    assert "completed" in statuses and "fell" in statuses, statuses


def native_linear(bicycle, speed):
    speeds = native("speeds", "--bicycle", bicycle, "--json")
    eigen = native("eigen", "--bicycle", bicycle, "--speed", repr(speed), "--json")
    assert speeds.returncode == 0 and eigen.returncode == 0, speeds.stderr + eigen.stderr
    return json.loads(speeds.stdout), json.loads(eigen.stdout)["eigenvalues"][0]


def expect_linear(browser, bicycle):
    for speed in (0.5, 3.0, 4.6, 8.0):
        program_speeds, program_eigen = native_linear(bicycle, speed)
        page_speeds = browser.execute_script("return window.whippleExplorer.criticalSpeeds();")
        for key in ("v_d", "v_w", "v_c"):
            if program_speeds[key] is None:
                assert page_speeds[key] is None, key
            else:
                assert close(page_speeds[key], program_speeds[key], LINEAR_TOLERANCE), key
        page_eigen = browser.execute_script("return window.whippleExplorer.eigenvalues(arguments[0]);", speed)
        for page_value, program_value in zip(page_eigen, program_eigen, strict=True):
            assert page_value["mode"] == program_value["mode"]
            scale = max(1.0, abs(complex(program_value["re"], program_value["im"])))
            assert abs(page_value["re"] - program_value["re"]) <= LINEAR_TOLERANCE * scale
            assert abs(page_value["im"] - program_value["im"]) <= LINEAR_TOLERANCE * scale


@pytest.mark.parametrize("bicycle", BICYCLES)
def test_linear_model_is_the_programs(browser, pages, bicycle):
    assert load(browser, pages[bicycle], "whippleExplorer") == []
    expect_linear(browser, bicycle)


def test_a_parameter_changed_in_the_page_is_the_same_change_in_a_file(browser, pages, tmp_path):
    assert load(browser, pages["benchmark"], "whippleExplorer") == []
    assert browser.execute_script("return window.whippleExplorer.setParameters({c: 0.1});") is None
    document = json.loads(native("params", "--json").stdout)
    document["parameters"]["c"]["value"] = 0.1
    changed = tmp_path / "changed.json"
    changed.write_text(json.dumps(document))
    expect_linear(browser, str(changed))


def test_an_impossible_parameter_set_is_refused_with_the_programs_message(browser, pages, tmp_path):
    assert load(browser, pages["benchmark"], "whippleExplorer") == []
    message = browser.execute_script("return window.whippleExplorer.setParameters({mB: -85});")
    assert browser.execute_script("return window.whippleExplorer.run();") == {"status": "refused", "message": message}
    document = json.loads(native("params", "--json").stdout)
    document["parameters"]["mB"]["value"] = -85
    refused = tmp_path / "benchmark.json"  # the page names its bicycle by name, the program by file
    refused.write_text(json.dumps(document))
    program = native("speeds", "--bicycle", str(refused))
    assert program.returncode == 2
    assert program.stderr.strip() == "whipple: " + message.replace("benchmark", str(refused), 1)


if __name__ == "__main__":
    # The README's picture, taken by this file's browser (docs/README.md, "Regenerating them"):
    # /usr/bin/python3 tests/browser/test_explore_page.py PAGE.html SHOT.png
    import sys
    import time
    driver = start_browser()
    try:
        driver.set_window_size(1200, 720)
        assert load(driver, sys.argv[1], "whippleExplorer") == []
        time.sleep(4)  # the scene's frame loads its own page after the first run
        driver.save_screenshot(sys.argv[2])
    finally:
        driver.quit()
