"""whipple.Bicycle against `whipple params --json`: the built-in bicycles, parameter files,
dicts, and the messages of refused parameters."""

import json
import math
import warnings

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, cli_message, run_cli

# The 26 parameter names, in the order of parameter files (whipple/core/parameter_fields.hpp).
NAMES = [
    "w", "c", "lam", "g", "rR", "mR", "IRxx", "IRyy", "xB", "zB", "mB", "IBxx", "IByy",
    "IBzz", "IBxz", "xH", "zH", "mH", "IHxx", "IHyy", "IHzz", "IHxz", "rF", "mF", "IFxx", "IFyy",
]


def check_against_params(bicycle, document):
    """The bicycle's name, values and uncertainties equal those of `whipple params --json`,
    whose parameters are each {"value", "uncertainty"} or a bare number (no uncertainty)."""
    assert bicycle.name == document["name"]
    parameters = document["parameters"]
    assert list(parameters) == NAMES
    values = bicycle.to_dict()
    assert list(values) == NAMES
    uncertainties = bicycle.uncertainties
    assert list(uncertainties) == NAMES
    for name, entry in parameters.items():
        if isinstance(entry, dict):
            value, sigma = entry["value"], entry["uncertainty"]
        else:
            value, sigma = entry, None
        assert getattr(bicycle, name) == value, name
        assert values[name] == value, name
        if sigma is None:
            assert uncertainties[name] is None, name
        else:
            assert uncertainties[name] == sigma, name


@pytest.mark.parametrize("name", ["benchmark", "simplified"])
def test_builtin_bicycle_equals_params(cli, name):
    check_against_params(whipple.Bicycle(name), cli("params", "--json", "--bicycle", name))


def test_default_bicycle_is_the_benchmark():
    assert whipple.Bicycle() == whipple.Bicycle("benchmark")
    assert repr(whipple.Bicycle()) == "<whipple.Bicycle 'benchmark'>"


@pytest.mark.parametrize("name", ["Fisher", "FisherBenchmark"])
def test_data_bicycle_by_name_is_its_file(cli, name):
    """A measured bicycle of whipple's data by name (docs/python.md, "Bicycles"): the file's
    bicycle, as the command's --bicycle NAME gives it (17-digit JSON: exact)."""
    bicycle = whipple.Bicycle(name)
    assert bicycle == whipple.Bicycle.from_file(BICYCLES_DIR / "FisherBenchmark.txt")
    assert bicycle.name == "FisherBenchmark"
    check_against_params(bicycle, cli("params", "--json", "--bicycle", name))


@pytest.mark.parametrize("spec", ["fisher", "Fischer"])
def test_unknown_bicycle_name_lists_the_data_as_the_command_does(cli_error, spec):
    status, stderr = cli_error("params", "--bicycle", spec)
    assert status == 2
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle(spec)
    assert str(raised.value) == cli_message(stderr)
    for file in BICYCLES_DIR.glob("*Benchmark.txt"):
        assert file.name.removesuffix("Benchmark.txt") in str(raised.value)
    assert ("did you mean 'Fisher'?" in str(raised.value)) == (spec == "fisher")


@pytest.mark.parametrize(
    "file",
    [
        "FisherBenchmark.txt",  # every parameter with an uncertainty
        "Balanceassistv1Benchmark.txt",  # g without one
        "TmsBenchmark.txt",  # no uncertainties, zero wheel radii
        "BenchmarkBenchmark.txt",
    ],
)
def test_text_file_equals_params(cli, file):
    path = str(BICYCLES_DIR / file)
    bicycle = whipple.Bicycle.from_file(path)
    check_against_params(bicycle, cli("params", "--json", "--bicycle", path))
    assert whipple.Bicycle(path) == bicycle


def test_json_file_equals_params(cli, tmp_path):
    # data/bicycles holds text files only: the JSON file is the command's own JSON of one.
    document = cli("params", "--json", "--bicycle", str(BICYCLES_DIR / "PistaBenchmark.txt"))
    path = tmp_path / "Pista.json"
    path.write_text(json.dumps(document))
    bicycle = whipple.Bicycle.from_file(str(path))
    check_against_params(bicycle, cli("params", "--json", "--bicycle", str(path)))
    check_against_params(bicycle, document)
    assert whipple.Bicycle(str(path)) == bicycle
    assert bicycle == whipple.Bicycle.from_file(str(BICYCLES_DIR / "PistaBenchmark.txt"))


def test_to_dict_from_dict_round_trip():
    for source in ["benchmark", "simplified", str(BICYCLES_DIR / "FisherBenchmark.txt")]:
        bicycle = whipple.Bicycle(source)
        values = bicycle.to_dict()
        copy = whipple.Bicycle.from_dict(values)
        assert copy.to_dict() == values  # exact: the same doubles
        assert copy.name == "dict"
        # to_dict gives values only: the copy has no uncertainties.
        assert all(sigma is None for sigma in copy.uncertainties.values())
        assert whipple.Bicycle.from_dict(values, name="copy").name == "copy"


def test_from_dict_with_uncertainties_and_a_changed_value():
    fisher = whipple.Bicycle.from_file(str(BICYCLES_DIR / "FisherBenchmark.txt"))
    entries = {
        name: {"value": value, "uncertainty": fisher.uncertainties[name]}
        for name, value in fisher.to_dict().items()
    }
    copy = whipple.Bicycle.from_dict(entries, name="FisherBenchmark")
    assert copy == fisher
    longer = whipple.Bicycle.from_dict({**fisher.to_dict(), "w": 1.1}, name="longer")
    assert longer.w == 1.1
    assert {k: v for k, v in longer.to_dict().items() if k != "w"} == {
        k: v for k, v in fisher.to_dict().items() if k != "w"
    }


def test_from_dict_in_file_form(cli):
    path = str(BICYCLES_DIR / "FisherBenchmark.txt")
    document = cli("params", "--json", "--bicycle", path)
    bicycle = whipple.Bicycle.from_dict(document)
    check_against_params(bicycle, document)
    assert bicycle == whipple.Bicycle.from_file(path)
    assert whipple.Bicycle.from_dict(document, name="other").name == "other"


# Refused parameters: the module's ValueError carries the message the command prints after
# "whipple: " for the same file. from_dict reads the same JSON with "dict" as the source, so
# its message is the file's with the file's path (the message's start) replaced by "dict".
def benchmark_document():
    bicycle = whipple.Bicycle("benchmark")
    return {
        "name": "broken",
        "parameters": {
            name: {"value": value, "uncertainty": 0.0} for name, value in bicycle.to_dict().items()
        },
    }


def negative_mass(document):
    document["parameters"]["mB"]["value"] = -1.0


def broken_inertia_triangle(document):
    document["parameters"]["IByy"]["value"] = 20.0  # > IBxx + IBzz of the benchmark


def missing_field(document):
    del document["parameters"]["w"]


def unknown_field(document):
    document["parameters"]["wheelbase"] = 1.02


def negative_uncertainty(document):
    document["parameters"]["c"]["uncertainty"] = -0.01


def unknown_entry_field(document):
    document["parameters"]["c"]["sigma"] = 0.01


def python_message(command_message):
    """The module's message for the command's `command_message`: a refusal that the
    command's --accept-measured-inertia lifts names the module's argument instead."""
    return command_message.replace("--accept-measured-inertia", "accept_measured_inertia=True")


@pytest.mark.parametrize(
    "change",
    [negative_mass, broken_inertia_triangle, missing_field, unknown_field,
     negative_uncertainty, unknown_entry_field],
)
def test_refused_json_parameters_give_the_command_message(cli_error, tmp_path, change):
    document = benchmark_document()
    change(document)
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(document))
    status, stderr = cli_error("params", "--json", "--bicycle", str(path))
    assert status == 2
    message = python_message(cli_message(stderr))
    assert message.startswith(str(path) + ": ")
    for load in (whipple.Bicycle.from_file, whipple.Bicycle):
        with pytest.raises(ValueError) as raised:
            load(str(path))
        assert str(raised.value) == message
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle.from_dict(document)
    assert str(raised.value) == "dict" + message[len(str(path)):]
    # The same from the "parameters" dict alone.
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle.from_dict(document["parameters"])
    assert str(raised.value) == "dict" + message[len(str(path)):]


def test_refused_measured_bicycle_gives_the_command_message(cli_error):
    # BrowserBenchmark.txt: its rear frame's principal moments break the triangle inequality
    # (data/bicycles/README.md).
    path = str(BICYCLES_DIR / "BrowserBenchmark.txt")
    status, stderr = cli_error("params", "--bicycle", path)
    assert status == 2
    message = python_message(cli_message(stderr))
    assert "no principal moment of inertia may exceed the sum of the other two" in message
    assert message.endswith("; accept_measured_inertia=True loads a measured bicycle that breaks it, with a warning)")
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle.from_file(path)
    assert str(raised.value) == message
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle(path)
    assert str(raised.value) == message


MEASURED_INERTIA_SUFFIX = "; accepted by accept_measured_inertia=True"


@pytest.mark.parametrize(
    "file, body",
    [("BrowserBenchmark.txt", "rear frame B (IBxx, IByy, IBzz, IBxz)"),
     ("YellowBenchmark.txt", "front frame H (IHxx, IHyy, IHzz, IHxz)")],
)
def test_measured_inertia_loads_with_one_warning_worded_as_the_command(file, body):
    # Refused by default, loaded with the option (data/bicycles/README.md); the warning is the
    # command's (`whipple eom --accept-measured-inertia`) but for the option's name.
    path = str(BICYCLES_DIR / file)
    command = run_cli("eom", "--accept-measured-inertia", "--bicycle", path,
                      "--coordinates", "0,0,0,0,0,0,0", "--speeds", "0,0,-13")
    assert command.returncode == 0, command.stderr
    prefix, suffix = "whipple: warning: ", "; accepted by --accept-measured-inertia\n"
    assert command.stderr.startswith(prefix) and command.stderr.endswith(suffix), command.stderr
    expected = command.stderr[len(prefix):-len(suffix)] + MEASURED_INERTIA_SUFFIX
    assert expected.startswith(f"{path}: {body}: principal moments ")
    for load in (whipple.Bicycle, whipple.Bicycle.from_file):
        with pytest.raises(ValueError):
            load(path)
        with pytest.warns(UserWarning) as warned:
            bicycle = load(path, accept_measured_inertia=True)
        assert [str(w.message) for w in warned] == [expected]
        assert bicycle.name == file[:-len(".txt")]
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with pytest.raises(UserWarning):
                load(path, accept_measured_inertia=True)
    # The same values and uncertainties from a dict: the same warning, "dict" its source.
    document = {name: {"value": getattr(bicycle, name), "uncertainty": bicycle.uncertainties[name]} for name in NAMES}
    with pytest.raises(ValueError):
        whipple.Bicycle.from_dict(document)
    with pytest.warns(UserWarning) as warned:
        whipple.Bicycle.from_dict(document, accept_measured_inertia=True)
    assert [str(w.message) for w in warned] == ["dict" + expected[len(path):]]


def test_measured_inertia_option_is_silent_for_a_rigid_bicycle():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert whipple.Bicycle("benchmark", accept_measured_inertia=True) == whipple.Bicycle()
        path = str(BICYCLES_DIR / "FisherBenchmark.txt")
        assert whipple.Bicycle.from_file(path, accept_measured_inertia=True) == whipple.Bicycle.from_file(path)


@pytest.mark.parametrize(
    "file, text",
    [
        ("malformed.txt", "w = abc\n"),
        ("malformed_line.txt", "this is not a parameter\n"),
        ("malformed.json", '{"parameters": {'),
        ("not_an_object.json", "[1, 2, 3]"),
    ],
)
def test_malformed_file_gives_the_command_message(cli_error, tmp_path, file, text):
    path = tmp_path / file
    path.write_text(text)
    status, stderr = cli_error("params", "--bicycle", str(path))
    assert status == 2
    message = cli_message(stderr)
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle.from_file(str(path))
    assert str(raised.value) == message
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle(str(path))
    assert str(raised.value) == message


@pytest.mark.parametrize("spec", ["no-such-bicycle", "missing.json", "missing.txt"])
def test_unknown_bicycle_or_missing_file_gives_the_command_message(cli_error, tmp_path, spec):
    path = str(tmp_path / spec) if "." in spec else spec
    status, stderr = cli_error("params", "--bicycle", path)
    assert status == 2
    with pytest.raises(ValueError) as raised:
        whipple.Bicycle(path)
    assert str(raised.value) == cli_message(stderr)


def test_wrong_value_type_in_from_dict_is_a_type_error():
    # docs/python.md: arguments of the wrong type (a string where numbers are expected) raise
    # TypeError.
    with pytest.raises(TypeError):
        whipple.Bicycle.from_dict({**whipple.Bicycle().to_dict(), "w": "1.02"})


def test_from_dict_reads_numbers_as_the_json_file_does(tmp_path):
    # numpy scalars are numbers; an int beyond 64 bits is a JSON integer too, which the JSON
    # reader takes as the double nearest to it (the command reads the same file so).
    values = whipple.Bicycle().to_dict()
    assert whipple.Bicycle.from_dict({**values, "mR": np.int64(2)}).mR == 2.0
    assert whipple.Bicycle.from_dict({**values, "mR": np.float64(2.5)}).mR == 2.5
    path = tmp_path / "heavy.json"
    path.write_text(json.dumps({"name": "heavy", "parameters": {**values, "mR": 10**30}}))
    from_file = whipple.Bicycle.from_file(str(path))
    assert from_file.mR == 1e30
    assert whipple.Bicycle.from_dict({**values, "mR": 10**30}).to_dict() == from_file.to_dict()


def test_non_str_key_in_from_dict_is_a_type_error():
    values = whipple.Bicycle().to_dict()
    with pytest.raises(TypeError, match="a key is not a str: 1"):
        whipple.Bicycle.from_dict({**values, 1: 2.0})
    with pytest.raises(TypeError, match="w: object is not a number"):
        whipple.Bicycle.from_dict({**values, "w": object()})


def test_from_dict_of_a_non_dict_is_a_type_error():
    with pytest.raises(TypeError):
        whipple.Bicycle.from_dict([1.0, 2.0])
    with pytest.raises(TypeError):
        whipple.Bicycle(3.0)


@pytest.mark.parametrize("attribute", NAMES + ["name", "uncertainties"])
def test_attributes_are_read_only(attribute):
    bicycle = whipple.Bicycle()
    before = getattr(bicycle, attribute)
    with pytest.raises(AttributeError):
        setattr(bicycle, attribute, 1.0)
    assert getattr(bicycle, attribute) == before


def test_uncertainties_dict_is_a_copy():
    bicycle = whipple.Bicycle.from_file(str(BICYCLES_DIR / "FisherBenchmark.txt"))
    sigma = bicycle.uncertainties["mB"]
    assert sigma == 0.02
    bicycle.uncertainties["mB"] = 5.0
    assert bicycle.uncertainties["mB"] == sigma


@pytest.mark.parametrize("value", [math.nan, -math.inf, {"value": 2.0, "uncertainty": math.nan}])
def test_from_dict_refuses_a_number_that_is_not_finite(value):
    # As the text reader refuses "mR = nan": the source, the field and the rule.
    with pytest.raises(ValueError, match="^dict: mR: .*finite"):
        whipple.Bicycle.from_dict({**whipple.Bicycle().to_dict(), "mR": value})


def test_a_dict_that_contains_itself_is_refused_not_a_crash():
    nested = []
    nested.append(nested)
    with pytest.raises(ValueError, match="nested more than 100 levels"):
        whipple.Bicycle.from_dict({"parameters": whipple.Bicycle().to_dict(), "notes": nested})


def test_paths_may_be_pathlib_paths():
    path = BICYCLES_DIR / "BenchmarkBenchmark.txt"
    assert whipple.Bicycle(path.with_suffix(".txt")) == whipple.Bicycle.from_file(path)
    with pytest.raises(TypeError, match="expected a path"):
        whipple.Bicycle.from_file(3.0)
