"""run_study and read_study against `whipple study` and `whipple study export --csv`."""

import csv
import json
import math

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, cli_message, run_cli

# 3 speeds x 2 lean rates, at most 2 s each (erk, the studies' default integrator).
DESCRIPTION = {
    "grid": {"speed": [2.0, 4.6, 6.0], "lean_rate": [0.0, 0.5]},
    "max_duration": 2,
    "outcome": {"steady_hold": 0.5},
}


def export(folder, tmp_path):
    """(headers, rows) of `whipple study export FOLDER --csv FILE`."""
    path = tmp_path / f"export-{len(list(tmp_path.iterdir()))}.csv"
    done = run_cli("study", "export", str(folder), "--csv", str(path))
    assert done.returncode == 0, done.stderr
    with open(path, newline="") as file:
        rows = list(csv.reader(file))
    return rows[0], rows[1:]


def split_header(header):
    """'name [unit]' -> (name, unit); 'name' -> (name, '')."""
    name, bracket, unit = header.partition(" [")
    return (name, unit[:-1]) if bracket else (name, "")


def check_runs_against_export(study, headers, rows, skip=()):
    runs, units = study["runs"], study["units"]
    names = [split_header(h)[0] for h in headers]
    assert list(runs) == names
    assert [units[name] for name in names] == [split_header(h)[1] for h in headers]
    for c, name in enumerate(names):
        if name in skip:
            continue
        column = runs[name]
        assert len(column) == len(rows), name
        cells = [row[c] for row in rows]
        if isinstance(column, list):  # text
            assert all(isinstance(x, str) for x in column), name
            assert column == cells, name
        elif column.dtype == np.int64:
            assert [int(x) for x in column] == [int(cell) for cell in cells], name
        else:
            assert column.dtype == np.float64, name
            for r, cell in enumerate(cells):
                if cell == "":  # absent: NaN in the module
                    assert math.isnan(column[r]), (name, r)
                else:  # 17 significant digits: the very double
                    assert column[r] == float(cell) or (math.isnan(column[r]) and cell == "nan"), (name, r)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """A study run by the module: (folder, report, read_study of it)."""
    folder = tmp_path_factory.mktemp("study") / "grid"
    report = whipple.run_study(DESCRIPTION, str(folder), jobs=2)
    return folder, report, whipple.read_study(str(folder))


def test_read_study_equals_the_export(study, tmp_path):
    folder, _, result = study
    headers, rows = export(folder, tmp_path)
    assert len(rows) == 6
    check_runs_against_export(result, headers, rows)
    assert list(result["runs"]["run"]) == list(range(6))


def test_study_grid_and_identity(study):
    _, report, result = study
    runs, identity = result["runs"], result["identity"]
    assert identity["run_count"] == 6 == len(runs["run"])
    assert identity["boundary_count"] == 0 and result["boundaries"] == []
    assert identity["version"] == whipple.__version__
    # The grid's axes in the order written, the last fastest.
    assert list(runs["speed"]) == [2.0, 2.0, 4.6, 4.6, 6.0, 6.0]
    assert list(runs["lean_rate"]) == [0.0, 0.5] * 3
    assert runs["bicycle"] == ["benchmark"] * 6
    described = identity["description"]
    assert list(described["grid"]["speed"]) == DESCRIPTION["grid"]["speed"]
    assert described["max_duration"] == 2
    # The linear critical speeds recorded are those of critical_speeds (the same code).
    [speeds] = identity["bicycles"]
    linear = whipple.critical_speeds(whipple.Bicycle())
    assert speeds == {"bicycle": "benchmark", "v_d": linear["v_d"], "v_w": linear["v_w"],
                      "v_c": linear["v_c"]}


def test_report_counts_the_runs_outcomes(study):
    _, report, result = study
    assert report["total"] == 6 and report["done_before"] == 0 and report["done_now"] == 6
    outcomes = result["runs"]["outcome"]
    assert sum(report["outcomes"].values()) == 6
    for outcome, count in report["outcomes"].items():
        assert outcomes.count(outcome) == count, outcome
    assert set(outcomes) <= set(report["outcomes"])
    assert report["seconds"] >= 0 and report["cpu_seconds"] >= 0


def test_run_study_equals_the_command(study, tmp_path):
    folder, _, result = study
    description = tmp_path / "grid.json"
    description.write_text(json.dumps(DESCRIPTION))
    output = tmp_path / "by-command"
    done = run_cli("study", str(description), "--output", str(output), "--no-plot", "--jobs", "2")
    assert done.returncode == 0, done.stderr
    headers, rows = export(output, tmp_path)
    # cpu_seconds is the processor time each run took: it differs from one run to the next.
    check_runs_against_export(result, headers, rows, skip={"cpu_seconds"})
    from_description_path = whipple.read_study(str(output))
    assert from_description_path["identity"]["description_hash"] == result["identity"]["description_hash"]


def test_resume_runs_nothing_more(study):
    folder, _, _ = study
    report = whipple.run_study(DESCRIPTION, str(folder), resume=True)
    assert report["total"] == 6 and report["done_before"] == 6 and report["done_now"] == 0


def test_measured_inertia_study_warns_as_the_command(tmp_path):
    # BrowserBenchmark.txt breaks the triangle inequality (data/bicycles/README.md): refused
    # without the description's waiver, run with it, and warned of as `whipple study --resume`
    # of the same study warns (the waiver read from the stored description).
    description = dict(DESCRIPTION, bicycle=str(BICYCLES_DIR / "BrowserBenchmark.txt"))
    with pytest.raises(ValueError) as raised:
        whipple.run_study(description, str(tmp_path / "refused"))
    assert '"accept_measured_inertia": true' in str(raised.value)
    folder = tmp_path / "measured"
    with pytest.warns(UserWarning) as warned:
        report = whipple.run_study(dict(description, accept_measured_inertia=True), str(folder))
    assert report["outcomes"]["failed"] == 0
    command = run_cli("study", "--resume", "--no-plot", "--output", str(folder))
    assert command.returncode == 0, command.stderr
    prefix = "whipple: warning: "
    lines = [line[len(prefix):] for line in command.stderr.splitlines() if line.startswith(prefix)]
    assert [str(w.message) for w in warned] == lines
    assert lines[0].startswith("BrowserBenchmark: rear frame B (IBxx, IByy, IBzz, IBxz): principal moments ")


def test_study_with_a_boundary(tmp_path):
    description = {
        "max_duration": 2,
        "outcome": {"steady_hold": 0.5},
        "boundary": {"push": "lean_rate", "speeds": [5.0], "max": 2, "tolerance": 0.25, "scan": 2},
    }
    folder = tmp_path / "boundary"
    whipple.run_study(description, str(folder), jobs=1)
    result = whipple.read_study(str(folder))
    [boundary] = result["boundaries"]
    assert boundary["bicycle"] == "benchmark" and boundary["speed"] == 5.0
    assert boundary["push"] == "lean_rate"
    assert boundary["runs"] >= 1
    low, high = boundary["recovers"], boundary["does_not_recover"]
    if low is not None and high is not None:
        assert 0 <= low < high <= 2 and high - low <= 0.25
    for edge in boundary["edges"]:
        assert edge["high"] - edge["low"] <= 0.25
        assert "recovered" in (edge["at_low"], edge["at_high"])
    assert isinstance(boundary["converged"], bool)
    assert boundary["linear_push"] is None or 0 < boundary["linear_push"] <= 2
    headers, rows = export(folder, tmp_path)
    check_runs_against_export(result, headers, rows)
    assert result["identity"]["boundary_count"] == 1


@pytest.mark.parametrize(
    "description",
    [
        {**DESCRIPTION, "durration": 2},
        {"grid": {"speed": [1, 2]}, "duration": 2},
        {"grid": {"spead": [1, 2]}},
        {"grid": {"speed": [1, "2"]}},
        {"grid": {"speed": [1, 2]}, "rtol": 1},
        {"grid": {"speed": [1, 2]}, "random": {"count": 3, "ranges": {"lean": [0, 0.1]}}},
    ],
    ids=["unknown field", "the fixed-duration rules", "unknown axis", "a string speed", "rtol out of range", "grid and random"],
)
def test_refused_description_gives_the_command_message(tmp_path, description):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(description))
    done = run_cli("study", str(path), "--output", str(tmp_path / "out"), "--no-plot")
    assert done.returncode == 2
    message = cli_message(done.stderr)
    assert message.startswith(str(path) + ": ")
    # The same file by its path: the same message.
    with pytest.raises(ValueError) as raised:
        whipple.run_study(str(path), str(tmp_path / "out"))
    assert str(raised.value) == message
    # As a dict its source is "description".
    with pytest.raises(ValueError) as raised:
        whipple.run_study(description, str(tmp_path / "out"))
    assert str(raised.value) == "description" + message[len(str(path)):]
    assert not (tmp_path / "out").exists()


def test_folder_of_another_study_is_refused_with_the_command_message(study, tmp_path):
    folder, _, _ = study
    other = {**DESCRIPTION, "max_duration": 1}
    path = tmp_path / "other.json"
    path.write_text(json.dumps(other))
    done = run_cli("study", str(path), "--output", str(folder), "--no-plot")
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        whipple.run_study(str(path), str(folder))
    assert str(raised.value) == cli_message(done.stderr)


def test_read_study_of_an_empty_folder_gives_the_command_message(tmp_path):
    done = run_cli("study", "export", str(tmp_path), "--csv", str(tmp_path / "runs.csv"))
    assert done.returncode == 2
    with pytest.raises(ValueError) as raised:
        whipple.read_study(str(tmp_path))
    assert str(raised.value) == cli_message(done.stderr)


def test_run_study_refuses_wrong_arguments(tmp_path):
    with pytest.raises(ValueError, match="jobs: -1 must be 0"):
        whipple.run_study(DESCRIPTION, str(tmp_path / "out"), jobs=-1)
    with pytest.raises(TypeError):
        whipple.run_study({**DESCRIPTION, "max_duration": object()}, str(tmp_path / "out"))
    with pytest.raises(TypeError):
        whipple.run_study(DESCRIPTION, str(tmp_path / "out"), 2)  # jobs by keyword only


@pytest.mark.parametrize("description", [["grid"], 5, None])
def test_run_study_wants_a_dict_or_a_path(tmp_path, description):
    with pytest.raises(TypeError, match="description"):
        whipple.run_study(description, tmp_path / "out")
