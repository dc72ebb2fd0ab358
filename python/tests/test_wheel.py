"""The wheel (pyproject.toml, setup.py) from the CMake build this suite tests (its folder in
WHIPPLE_BUILD_DIR: nothing is compiled again), installed with pip, offline, into a virtual
environment that sees Debian's numpy: the installed package, its program and its data give
what the build's module and program give."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import executable
from test_simulate import without_cpu_seconds

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    """The Python of a fresh virtual environment with the wheel installed."""
    build = os.environ.get("WHIPPLE_BUILD_DIR")
    if not build:
        pytest.fail("WHIPPLE_BUILD_DIR is not set: set it to the CMake build folder", pytrace=False)
    work = tmp_path_factory.mktemp("wheel")
    environment = dict(os.environ, WHIPPLE_BUILD_DIR=str(pathlib.Path(build).resolve()))
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-cache-dir", "--no-build-isolation", "--no-deps",
                    "--no-index", "-q", "-w", str(work / "dist"), str(ROOT)], check=True, env=environment, cwd=ROOT)
    (wheel,) = (work / "dist").glob("whipple-*.whl")
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(work / "venv")], check=True)
    python = work / "venv" / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "--no-index", "--no-deps", "-q", str(wheel)], check=True)
    return python, work


def run_installed(venv, *args, **kwargs):
    """The virtual environment's Python with `args`, from its folder, with neither the build's
    module (PYTHONPATH) nor its data (WHIPPLE_SHARE_DIR) in the environment."""
    python, work = venv
    environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "WHIPPLE_SHARE_DIR")}
    return subprocess.run([str(python), *args], capture_output=True, env=environment, cwd=work, check=False, **kwargs)


def test_the_wheel_is_named_for_the_project_version(venv):
    import whipple
    done = run_installed(venv, "-c", "import whipple; print(whipple.__version__, whipple.__file__)", text=True)
    assert done.returncode == 0, done.stderr
    version, path = done.stdout.split()
    assert version == whipple.__version__
    assert path.startswith(str(venv[1] / "venv")), path


def test_python_m_whipple_is_the_program(venv):
    direct = subprocess.run([executable(), "params", "--json"], capture_output=True, check=True)
    done = run_installed(venv, "-m", "whipple", "params", "--json")
    assert done.returncode == 0, done.stderr
    assert done.stdout == direct.stdout


def test_the_installed_module_reads_the_wheels_data(venv):
    """A measured bicycle of the wheel's data by name (the file of the wheel's data, as the
    installed module checks), and its critical speeds, as the build's program gives them from
    the repository's data: the same code, 17-digit JSON, exact."""
    code = ("import json, whipple, importlib.resources as r\n"
            "b = whipple.Bicycle('Fisher')\n"
            "assert b == whipple.Bicycle(r.files('whipple') / 'share/whipple/data/bicycles/FisherBenchmark.txt')\n"
            "s = whipple.critical_speeds(b)\n"
            "print(json.dumps({'name': b.name, 'values': b.to_dict(), 'v_w': s['v_w'], 'v_c': s['v_c']}))\n")
    done = run_installed(venv, "-c", code, text=True)
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    fisher = ROOT / "data" / "bicycles" / "FisherBenchmark.txt"
    params = json.loads(subprocess.run([executable(), "params", "--bicycle", str(fisher), "--json"],
                                       capture_output=True, text=True, check=True).stdout)
    speeds = json.loads(subprocess.run([executable(), "speeds", "--bicycle", str(fisher), "--json"],
                                       capture_output=True, text=True, check=True).stdout)
    assert got["name"] == params["name"]
    for key, value in params["parameters"].items():
        assert got["values"][key] == (value["value"] if isinstance(value, dict) else value), key
    assert got["v_w"] == speeds["v_w"] and got["v_c"] == speeds["v_c"]


def test_the_installed_program_loads_a_data_bicycle_by_name(venv):
    """`python3 -m whipple speeds --bicycle Fisher` from the wheel's data: what the build's program
    prints for the repository's file, byte for byte."""
    done = run_installed(venv, "-m", "whipple", "speeds", "--bicycle", "Fisher", "--json")
    assert done.returncode == 0, done.stderr
    fisher = ROOT / "data" / "bicycles" / "FisherBenchmark.txt"
    direct = subprocess.run([executable(), "speeds", "--bicycle", str(fisher), "--json"], capture_output=True,
                            check=True)
    assert done.stdout == direct.stdout


def test_the_installed_module_finds_the_viewer(venv):
    done = run_installed(venv, "-c", "import whipple; print(len(whipple.simulate(duration=0.5)._repr_html_()))",
                         text=True)
    assert done.returncode == 0, done.stderr
    assert int(done.stdout) > 100000  # the page inlines three.js (docs/python.md, "The animation page")


def test_the_installed_module_runs_section_8_as_the_program(venv):
    """The paper's section 8 run (simulate's defaults) from the installed module: its summary
    is the build's `whipple simulate --json` to every digit (17-digit JSON both ways)."""
    done = run_installed(venv, "-c", "import json, whipple; print(json.dumps(whipple.simulate().summary))",
                         text=True)
    assert done.returncode == 0, done.stderr
    command = subprocess.run([executable(), "simulate", "--json"], capture_output=True, text=True, check=True)
    assert without_cpu_seconds(json.loads(done.stdout)) == without_cpu_seconds(json.loads(command.stdout))
