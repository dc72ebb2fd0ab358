"""The wheel's build (pyproject.toml, docs/python.md "With pip"): the package `whipple` and the
`whipple` program of the project's CMake build, the program inside the package (whipple/bin)
where `python3 -m whipple` finds it, and the build's share/whipple (the measured bicycles,
the paper's reference values, the plot scripts, the animation viewer) as whipple/share/whipple,
beside the program as an installed program's share folder is, and found by the module through
importlib.resources (whipple/__init__.py).

The CMake build is the folder WHIPPLE_BUILD_DIR names (already built: nothing is compiled
again), else build-wheel/ beside this file, configured and built here. setuptools' own
folders go into that build folder, none into the source tree."""

import os
import pathlib
import re
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = pathlib.Path(__file__).resolve().parent
GIVEN = os.environ.get("WHIPPLE_BUILD_DIR")
BUILD = pathlib.Path(GIVEN).resolve() if GIVEN else ROOT / "build-wheel"


def project(field):
    """A field of the project() of CMakeLists.txt (VERSION, DESCRIPTION): the wheel's is the project's."""
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r'project\(whipple\b[^)]*\b' + field + r' ("[^"]*"|\S+)', text)
    return match.group(1).strip('"')


class BinaryDistribution(Distribution):
    """A wheel for this platform and Python: it holds a compiled extension and program, copied
    in by build_py (which runs only for a distribution with pure modules)."""

    def has_ext_modules(self):
        return True

    def has_pure_modules(self):
        return True


class CMakeBuildPy(build_py):
    """The package folder of the CMake build, with the program, into the wheel's tree."""

    def run(self):
        if not GIVEN:
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release"], check=True)
            subprocess.run(["cmake", "--build", str(BUILD), "--parallel", str(os.cpu_count() or 1),
                            "--target", "whipple_python", "whipple"], check=True)
        package = BUILD / "python" / "whipple"
        program = BUILD / "app" / "whipple"
        for needed in (package / "__init__.py", program, BUILD / "share" / "whipple" / "viewer.html"):
            if not needed.exists():
                raise SystemExit(f"setup.py: {needed} is missing: build the CMake project in {BUILD} first")
        target = pathlib.Path(self.build_lib) / "whipple"
        shutil.rmtree(target, ignore_errors=True)
        shutil.copytree(package, target, ignore=shutil.ignore_patterns("__pycache__", "_program.py", "share"))
        # data: a link followed; the explorer's WebAssembly module is a link that dangles until
        # the WHIPPLE_WASM build has made it (docs/explore.md), and is left out then.
        shutil.copytree(BUILD / "share" / "whipple", target / "share" / "whipple", ignore_dangling_symlinks=True)
        (target / "bin").mkdir()
        shutil.copy2(program, target / "bin" / "whipple")
        (target / "_program.py").write_text(
            "# The `whipple` program that `python3 -m whipple` runs: relative to this folder.\n"
            'PROGRAM = "bin/whipple"\n')


setup(
    version=project("VERSION"),
    description=project("DESCRIPTION"),
    packages=[],
    py_modules=[],
    distclass=BinaryDistribution,
    cmdclass={"build_py": CMakeBuildPy},
    options={"build": {"build_base": str(BUILD / "setuptools")},
             "egg_info": {"egg_base": str(BUILD)}},
)
