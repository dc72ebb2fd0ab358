"""Fixtures shared by the tests of the Python module `whipple`.

The module and the `whipple` command run the same C++ code, and the command's --json output
prints every float with 17 significant digits, which parses back to the very same double.
So a comparison of a Python value with the command's JSON is exact: same code, 17-digit round
trip. Every comparison below is exact unless a tolerance with its reason is written next to
it.

The command is the executable named by the environment variable WHIPPLE_EXECUTABLE (a path
relative to the folder pytest was started in, or absolute).
"""

import json
import math
import numbers
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

# The repository's data folder: data/ beside python/.
DATA_DIR = pathlib.Path(__file__).resolve().parent.parent.parent / "data"
BICYCLES_DIR = DATA_DIR / "bicycles"

# Resolved once, at import, so that tests that change the working folder still find it.
_EXECUTABLE = os.environ.get("WHIPPLE_EXECUTABLE")
if _EXECUTABLE:
    _EXECUTABLE = str(pathlib.Path(_EXECUTABLE).resolve())


def executable():
    """The path of the `whipple` command; fails the test if WHIPPLE_EXECUTABLE is not set."""
    if not _EXECUTABLE:
        pytest.fail(
            "WHIPPLE_EXECUTABLE is not set: set it to the whipple command built with the module, "
            "e.g. WHIPPLE_EXECUTABLE=build/app/whipple",
            pytrace=False,
        )
    if not os.access(_EXECUTABLE, os.X_OK):
        pytest.fail(f"WHIPPLE_EXECUTABLE={_EXECUTABLE} is not an executable file", pytrace=False)
    return _EXECUTABLE


def run_cli(*args, cwd=None):
    """Runs the command with `args` (each converted with str) and returns the CompletedProcess."""
    return subprocess.run(
        [executable(), *map(str, args)], capture_output=True, text=True, cwd=cwd, check=False
    )


def run_cli_json(*args, cwd=None):
    """The parsed JSON the command prints on stdout for `args`; asserts exit status 0."""
    done = run_cli(*args, cwd=cwd)
    assert done.returncode == 0, (
        f"whipple {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}"
    )
    return json.loads(done.stdout)


def run_cli_error(*args, cwd=None):
    """(exit status, stderr) of the command for refused input; asserts it did not exit 0."""
    done = run_cli(*args, cwd=cwd)
    assert done.returncode != 0, f"whipple {' '.join(map(str, args))} accepted the input"
    return done.returncode, done.stderr


def cli_message(stderr):
    """The command's error message without its leading 'whipple: ' and trailing newline: the
    text of the module's exception for the same input."""
    assert stderr.startswith("whipple: "), stderr
    assert stderr.endswith("\n"), stderr
    message = stderr[len("whipple: "):-1]
    assert "\n" not in message, stderr
    return message


def assert_same(value, expected, where="value"):
    """Asserts that the Python `value` equals the command's parsed JSON `expected` exactly.

    dicts: the same keys, each value the same; lists: the same length, each item the same (a
    numpy array of the module against a JSON list, elementwise, through every dimension);
    numbers: equal as doubles (an int of the JSON and a float of the module are the same
    number when equal); None (null: JSON has no NaN or infinity) matches None or a non-finite
    float; str and bool: equal.
    """
    if isinstance(expected, dict):
        assert isinstance(value, dict), f"{where}: {type(value).__name__}, expected a dict"
        assert list(sorted(value)) == list(sorted(expected)), (
            f"{where}: keys {sorted(value)} != {sorted(expected)}"
        )
        for key in expected:
            assert_same(value[key], expected[key], f"{where}[{key!r}]")
    elif isinstance(expected, list):
        if isinstance(value, np.ndarray):
            assert value.ndim >= 1, f"{where}: a 0-d array, expected {len(expected)} items"
        else:
            assert isinstance(value, (list, tuple)), (
                f"{where}: {type(value).__name__}, expected a list"
            )
        assert len(value) == len(expected), f"{where}: {len(value)} items, expected {len(expected)}"
        for i, item in enumerate(expected):
            assert_same(value[i], item, f"{where}[{i}]")
    elif expected is None:
        if value is not None:
            assert isinstance(value, numbers.Real) and not isinstance(value, bool), (
                f"{where}: {value!r}, expected None or a non-finite number"
            )
            assert not math.isfinite(float(value)), f"{where}: {value!r}, expected a non-finite number"
    elif isinstance(expected, bool):
        assert isinstance(value, (bool, np.bool_)), f"{where}: {value!r}, expected a bool"
        assert bool(value) == expected, f"{where}: {value!r} != {expected!r}"
    elif isinstance(expected, (int, float)):
        assert isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)), (
            f"{where}: {value!r}, expected a number"
        )
        assert float(value) == float(expected), f"{where}: {float(value)!r} != {float(expected)!r}"
        if isinstance(expected, int) and isinstance(value, numbers.Integral):
            assert int(value) == expected, f"{where}: {value!r} != {expected!r}"
    elif isinstance(expected, str):
        assert isinstance(value, str), f"{where}: {value!r}, expected a str"
        assert value == expected, f"{where}: {value!r} != {expected!r}"
    else:
        raise AssertionError(f"{where}: unexpected JSON value {expected!r}")


def run_python(code, timeout=60):
    """Runs `code` in a child of this interpreter (the same sys.path, so the same module) and
    returns the CompletedProcess: for calls that might end the process rather than raise."""
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout, env=environment, check=False)


def assert_ctrl_c_interrupts(setup, call):
    """Runs `setup` and then the statement `call` (one that takes minutes) in a child of this
    interpreter, sends it SIGINT a second into the call, and asserts that the call raised
    KeyboardInterrupt within the 10 s allowed."""
    code = (
        f"import sys, whipple\n{setup}\n"
        "print('ready', flush=True)\n"
        "try:\n"
        f"    {call}\n"
        "    print('completed', flush=True)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', flush=True)\n"
        "    sys.exit(0)\n"
    )
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=environment)
    try:
        assert child.stdout.readline().strip() == "ready"
        time.sleep(1.0)
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=10)
    finally:
        if child.poll() is None:
            child.kill()
            child.communicate()
    assert out.strip() == "interrupted", (out, err)
    assert child.returncode == 0, err


def read_trajectory_csv(path):
    """(names, units, columns) of a `whipple simulate --csv` file: names and units from the
    headers 'name [unit]', columns a dict of float lists (17 significant digits: float() gives
    back the same doubles; 'nan', 'inf' as written)."""
    lines = pathlib.Path(path).read_text().splitlines()
    headers = lines[0].split(",")
    names, units = [], []
    for header in headers:
        name, bracket, unit = header.partition(" [")
        assert bracket and unit.endswith("]"), header
        names.append(name)
        units.append(unit[:-1])
    rows = [line.split(",") for line in lines[1:]]
    for row in rows:
        assert len(row) == len(headers)
    columns = {name: [float(row[i]) for row in rows] for i, name in enumerate(names)}
    return names, units, columns


@pytest.fixture
def cli():
    """cli(*args): the parsed JSON of `whipple *args` on stdout, exit status 0 asserted."""
    return run_cli_json


@pytest.fixture
def cli_error():
    """cli_error(*args): (exit status, stderr) of `whipple *args` for refused input."""
    return run_cli_error


@pytest.fixture
def same():
    """same(value, expected[, where]): assert_same above."""
    return assert_same


@pytest.fixture
def data_dir():
    return DATA_DIR


@pytest.fixture
def bicycles_dir():
    return BICYCLES_DIR
