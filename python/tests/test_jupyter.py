"""How Bicycle, a steady turn (whipple.TurnSearch) and Simulation show themselves in Jupyter
(_repr_html_ and their one-line repr), and Bicycle's pickling and hashing, on which
multiprocessing pools and dict keys depend.

Numbers in the HTML are written in their shortest text that reads back as the same double,
so float() of a cell equals the value it shows exactly."""

import html.parser
import multiprocessing
import pathlib
import pickle
import warnings

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, executable

from test_bicycle import NAMES

# Elements HTML writes without an end tag (HTML Living Standard, "Void elements").
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


class Tables(html.parser.HTMLParser):
    """Parses an HTML fragment, asserting that every element opened is closed in order, and
    keeps the text of each table's cells, row by row, by caption."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.open = []
        self.tables = {}
        self.caption = None
        self.row = None
        self.text = None

    def handle_starttag(self, tag, attrs):
        if tag in VOID:
            return
        self.open.append(tag)
        if tag == "caption":
            self.text = ""
        elif tag == "tr":
            self.row = []
        elif tag in ("td", "th"):
            self.text = ""

    def handle_endtag(self, tag):
        assert self.open and self.open[-1] == tag, f"</{tag}> closes {self.open}"
        self.open.pop()
        if tag == "caption":
            self.caption = self.text
            self.tables[self.caption] = []
            self.text = None
        elif tag in ("td", "th"):
            self.row.append(self.text)
            self.text = None
        elif tag == "tr":
            self.tables[self.caption].append(self.row)

    def handle_data(self, data):
        if self.text is not None:
            self.text += data


def tables_of(fragment):
    """The tables of a well-formed fragment: {caption: [header row, row, ...]}."""
    parser = Tables()
    parser.feed(fragment)
    parser.close()
    assert parser.open == [], f"left open: {parser.open}"
    return parser.tables


def rows_by_first_cell(table):
    header, *rows = table
    return {row[0]: dict(zip(header, row)) for row in rows}


def shown(x):
    """A value as a cell shows it: 'none' for an absent one."""
    return None if x == "none" else float(x)


@pytest.mark.parametrize("name", ["benchmark", "simplified"])
def test_bicycle_html_holds_its_critical_speeds_and_parameters(name):
    bicycle = whipple.Bicycle(name)
    tables = tables_of(bicycle._repr_html_())
    speeds = rows_by_first_cell(tables[f"Bicycle {name}: critical speeds"])
    expected = whipple.critical_speeds(bicycle)
    for key in ("v_d", "v_w", "v_c"):
        assert shown(speeds[key]["value"]) == expected[key]
    low, high = expected["self_stable_range"]
    assert shown(speeds["self-stable from"]["value"]) == low
    assert shown(speeds["self-stable to"]["value"]) == high
    parameters = rows_by_first_cell(tables[f"Bicycle {name}: parameters"])
    assert list(parameters) == NAMES
    for key in NAMES:
        assert float(parameters[key]["value"]) == getattr(bicycle, key)
        assert shown(parameters[key]["uncertainty"]) == bicycle.uncertainties[key]


def test_bicycle_html_has_no_uncertainty_column_without_uncertainties():
    values = whipple.Bicycle().to_dict()
    bicycle = whipple.Bicycle.from_dict(values, name="bare")  # bare numbers: no uncertainties
    assert set(bicycle.uncertainties.values()) == {None}
    header = tables_of(bicycle._repr_html_())["Bicycle bare: parameters"][0]
    assert header == ["parameter", "value", "unit", "meaning"]


def test_bicycle_html_holds_the_uncertainties_of_a_measured_bicycle():
    bicycle = whipple.Bicycle(BICYCLES_DIR / "FisherBenchmark.txt")
    parameters = rows_by_first_cell(tables_of(bicycle._repr_html_())["Bicycle FisherBenchmark: parameters"])
    for key in NAMES:
        assert shown(parameters[key]["uncertainty"]) == bicycle.uncertainties[key]
    assert any(sigma is not None for sigma in bicycle.uncertainties.values())


def test_html_escapes_the_name():
    bicycle = whipple.Bicycle.from_dict(whipple.Bicycle().to_dict(), name='<b>&"x"')
    assert '<b>&"x"' not in bicycle._repr_html_()
    assert 'Bicycle <b>&"x": critical speeds' in tables_of(bicycle._repr_html_())


def test_reprs_are_one_line():
    assert repr(whipple.Bicycle()) == "<whipple.Bicycle 'benchmark'>"
    turns = whipple.turn(whipple.Bicycle(), lean=0.1, speed=5.0)
    assert "\n" not in repr(turns) and repr(turns).startswith("<whipple.TurnSearch 'benchmark': ")
    run = whipple.simulate(duration=0.5)
    assert repr(run) == f"<whipple.Simulation 'benchmark' {run.status} at t = {run.summary['t_end']!r} s, {len(run)} samples>"


def test_turn_html_holds_each_turn_its_eigenvalues_and_stability():
    turns = whipple.turn(whipple.Bicycle(), lean=0.1, speed=5.0)
    assert isinstance(turns, dict) and isinstance(turns, whipple.TurnSearch)
    assert turns["turns"], "lean 0.1 rad at 5 m/s has a steady turn (docs/turns.md)"
    (caption, table), = tables_of(turns._repr_html_()).items()
    assert caption == "Steady turns of benchmark (phi = 0.1, v = 5)"
    header, *rows = table
    assert len(rows) == len(turns["turns"])
    for row, turn in zip(rows, turns["turns"]):
        cells = dict(zip(header, row))
        assert float(cells["phi [rad]"]) == turn["phi"]
        assert float(cells["delta [rad]"]) == turn["delta"]
        assert float(cells["v [m/s]"]) == turn["v"]
        assert float(cells["T_delta [N m]"]) == turn["T_delta"]
        assert cells["stability"] == ("stable" if turn["stable"] else "unstable")
        assert len(cells["eigenvalues [1/s]"].split(", ")) == len(turn["eigenvalues"])
        first = turn["eigenvalues"][0]
        assert cells["eigenvalues [1/s]"].startswith(repr(float(first["re"])))


def test_turn_html_gives_the_reason_when_there_is_no_turn():
    turns = whipple.turn(whipple.Bicycle(), lean=0.1, steer_torque=1000.0)  # v^2 < 0: no turn
    assert turns["turns"] == [] and turns["no_turn_reason"]
    shown_html = turns._repr_html_()
    tables_of(shown_html)
    assert f"<p>{turns['no_turn_reason']}</p>" in html.unescape(shown_html)


def test_simulation_html_holds_the_summary_above_the_page(monkeypatch):
    # the page's viewer beside the command under test, as python/tests/test_animation.py finds it
    monkeypatch.setenv("WHIPPLE_SHARE_DIR", str(pathlib.Path(executable()).parent.parent / "share" / "whipple"))
    run = whipple.simulate(duration=0.5)
    shown_html = run._repr_html_()
    tables = tables_of(shown_html)
    assert shown_html.index("<table>") < shown_html.index("<iframe")
    entries = rows_by_first_cell(tables["Simulation of benchmark: summary"])
    assert entries["status"]["value"] == run.status == "completed"
    assert float(entries["t_end"]["value"]) == run.summary["t_end"]
    assert float(entries["energy max_relative_drift"]["value"]) == run.summary["energy"]["max_relative_drift"]
    samples = rows_by_first_cell(tables["initial and final samples"])
    for key in ("t", "phi", "delta", "v"):
        assert float(samples[key]["initial"]) == run.summary["initial"][key]
        assert float(samples[key]["final"]) == run.summary["final"][key]
        assert samples[key]["unit"] == run.units[key]


def assert_same_bicycle(a, b):
    assert a.name == b.name
    for key in NAMES:
        assert getattr(a, key) == getattr(b, key), key
    assert a.uncertainties == b.uncertainties
    assert a == b


def test_pickle_round_trip_is_equal_field_by_field():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # the waived bodies' warnings, tested elsewhere
        browser = whipple.Bicycle(BICYCLES_DIR / "BrowserBenchmark.txt", accept_measured_inertia=True)
    for bicycle in (whipple.Bicycle(), whipple.Bicycle(BICYCLES_DIR / "FisherBenchmark.txt"), browser):
        for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # unpickling a waived bicycle warns no more
                assert_same_bicycle(pickle.loads(pickle.dumps(bicycle, protocol)), bicycle)


def test_a_broken_state_is_refused():
    bicycle = whipple.Bicycle.__new__(whipple.Bicycle)
    with pytest.raises(TypeError, match="26 values"):
        bicycle.__setstate__(("x", (1.0,), ()))
    name, values, sigmas = whipple.Bicycle().__getstate__()
    with pytest.raises(ValueError, match="pickle"):
        bicycle.__setstate__((name, (-1.0,) + values[1:], sigmas))


def test_equal_bicycles_hash_equal():
    a, b = whipple.Bicycle(), whipple.Bicycle("benchmark")
    assert a is not b and a == b and hash(a) == hash(b)
    longer = whipple.Bicycle.from_dict({**a.to_dict(), "w": 1.1}, name="benchmark")
    assert longer != a
    renamed = whipple.Bicycle.from_dict(a.to_dict(), name="other")
    assert renamed != a
    table = {a: "a", longer: "longer", renamed: "renamed"}
    assert table[b] == "a" and len(table) == 3


def test_a_pool_maps_over_bicycles():
    bicycles = [whipple.Bicycle(), whipple.Bicycle("simplified"), whipple.Bicycle(BICYCLES_DIR / "FisherBenchmark.txt")]
    # spawn: each worker a fresh interpreter, so the bicycles cross only by pickle
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        # whipple's functions pickle by name (whipple/__init__.py), as Pool.map sends them
        speeds = pool.map(whipple.critical_speeds, bicycles)
        back = pool.map(pickle.loads, [pickle.dumps(b) for b in bicycles])
    for got, bicycle in zip(speeds, bicycles):
        expected = whipple.critical_speeds(bicycle)
        assert list(got) == list(expected)
        for key in expected:  # the same doubles: the same code on the same bicycle
            np.testing.assert_array_equal(got[key], expected[key])
    for got, bicycle in zip(back, bicycles):
        assert_same_bicycle(got, bicycle)
