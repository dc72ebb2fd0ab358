"""Simulation.to_html and Simulation._repr_html_: the run's animation page from Python is the
page of `whipple simulate --animation FILE` for the same input, byte for byte (the same C++
writer, whipple/animation/animation_page.hpp), and Jupyter is given that page in an iframe.

The module finds the page's viewer as the command does (docs/python.md, "The animation page"):
the tests point WHIPPLE_SHARE_DIR at the share/whipple folder beside the command under test.
"""

import html
import pathlib
import re

import pytest
import whipple

from conftest import BICYCLES_DIR, executable, run_cli

FISHER = str(BICYCLES_DIR / "FisherBenchmark.txt")


@pytest.fixture(autouse=True)
def share_dir(monkeypatch):
    folder = pathlib.Path(executable()).parent.parent / "share" / "whipple"
    monkeypatch.setenv("WHIPPLE_SHARE_DIR", str(folder))


def command_page(tmp_path, *args):
    """The bytes of the page `whipple simulate ARGS --animation FILE` writes."""
    page = tmp_path / "command.html"
    done = run_cli("simulate", *args, "--animation", page)
    assert done.returncode == 0, done.stderr
    return page.read_bytes()


@pytest.mark.parametrize(
    "keywords, args",
    [
        ({}, []),  # the section 8 run
        ({"speed": 1.0, "duration": 3.0}, ["--speed", "1.0", "--duration", "3.0"]),  # falls
        ({"bicycle": FISHER, "duration": 1.0, "steer_torque": 0.1},
         ["--bicycle", FISHER, "--duration", "1.0", "--steer-torque", "0.1"]),
    ],
)
def test_to_html_writes_the_commands_page(tmp_path, keywords, args):
    keywords = dict(keywords)
    run = whipple.simulate(whipple.Bicycle(keywords.pop("bicycle", "benchmark")), **keywords)
    run.to_html(tmp_path / "python.html")
    assert (tmp_path / "python.html").read_bytes() == command_page(tmp_path, *args)


def test_repr_html_is_the_page_in_an_iframe(tmp_path):
    run = whipple.simulate(duration=0.5)
    run.to_html(tmp_path / "python.html")
    shown = run._repr_html_()
    # The summary's tables (python/tests/test_jupyter.py) come first, then the page's iframe.
    match = re.fullmatch(r'<div class="whipple-simulation">(?:<table>.*?</table>)+'
                         r'<iframe style="[^"]*" srcdoc="([^"]*)"></iframe></div>', shown, re.DOTALL)
    assert match, shown[:200]
    page = html.unescape(match.group(1))
    assert page == (tmp_path / "python.html").read_text(encoding="utf-8")
    assert 'id="whipple-run"' in page


def test_to_html_to_an_unwritable_path_raises_naming_it(tmp_path):
    path = tmp_path / "no-such-folder" / "page.html"
    with pytest.raises(ValueError, match=re.escape(str(path))):
        whipple.simulate(duration=0.5).to_html(path)
    assert not path.exists()


def test_without_three_js_raises_naming_the_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("WHIPPLE_THREE_DIR", str(tmp_path))
    run = whipple.simulate(duration=0.5)
    with pytest.raises(ValueError, match="three.min.js"):
        run.to_html(tmp_path / "page.html")
    with pytest.raises(ValueError, match="three.min.js"):
        run._repr_html_()
