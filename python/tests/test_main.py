"""`python3 -m whipple ARGS` runs the `whipple` program with ARGS (python/whipple/__main__.py):
the same bytes on stdout and stderr and the same exit status as the program run directly."""

import subprocess
import sys

import pytest

from conftest import executable


@pytest.mark.parametrize("args", [
    ["params", "--json"],
    ["speeds", "--bicycle", "simplified", "--json"],
    ["params", "--bicycle", "no-such-file.txt"],  # refused: exit status 2 and the same message
])
def test_python_m_whipple_is_the_command(args):
    direct = subprocess.run([executable(), *args], capture_output=True, check=False)
    through = subprocess.run([sys.executable, "-m", "whipple", *args], capture_output=True, check=False)
    assert through.returncode == direct.returncode
    assert through.stdout == direct.stdout
    assert through.stderr == direct.stderr
    assert direct.stdout or direct.stderr


def test_the_program_is_this_builds():
    import whipple._program
    assert whipple._program.PROGRAM == executable()


def test_without_the_program_it_says_where_it_looked():
    code = ("import runpy, whipple._program\n"
            "whipple._program.PROGRAM = '/no-such-folder/whipple'\n"
            "runpy.run_module('whipple', run_name='__main__')\n")
    done = subprocess.run([sys.executable, "-c", code, "params"], capture_output=True, text=True, check=False)
    assert done.returncode == 2
    assert done.stderr == "whipple: the whipple program is not at /no-such-folder/whipple (installed with the package)\n"
