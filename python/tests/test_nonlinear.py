"""The nonlinear model at one state: eom, linearize and turn against `whipple eom`,
`linearize` and `turn` with --json."""

import math

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, cli_message, run_python

FISHER = str(BICYCLES_DIR / "FisherBenchmark.txt")


def csv_of(values):
    """Numbers as the command's comma-separated option text, each as repr (the shortest text
    that reads back to the same double)."""
    return ",".join(repr(float(x)) for x in values)


EOM_STATES = [
    ("benchmark", (0, 0, 0, 0, 0, 0, 0), (0, 0, -15.333333333333334)),
    ("benchmark", (0, 0, 0, 0.1, 0.05, 0, 0), (0.5, 0.1, -15)),
    ("benchmark", (1.5, -2.25, 0.3, -0.2, 0.4, 0.1, 0.2), (-0.3, 0.2, -10)),
    ("simplified", (0, 0, 0, 0.3, -0.1, 0, 0), (0.0, 1.0, 5.0)),
    (FISHER, (0, 0, 0, 0.1, 0.05, 0, 0), (0.5, 0.1, -12)),
    (FISHER, (3, 4, -1, 0.6, -0.7, 2, -3), (1.5, -2, -3)),
]


@pytest.mark.parametrize("spec, coordinates, speeds", EOM_STATES)
def test_eom_equals_the_command(cli, same, spec, coordinates, speeds):
    document = cli("eom", "--bicycle", spec, "--coordinates", csv_of(coordinates),
                   "--speeds", csv_of(speeds), "--json")
    bicycle = whipple.Bicycle(spec)
    for q, u in [(coordinates, speeds), (list(coordinates), np.array(speeds, dtype=float))]:
        same(whipple.eom(bicycle, q, u), document)


@pytest.mark.parametrize(
    "coordinates, speeds, expected",
    [
        ((0, 0, 0, 0, 0, 0), (0, 0, 0), "coordinates .*: expected 7 numbers, got 6"),
        ((0, 0, 0, 0, 0, 0, 0, 0), (0, 0, 0), "coordinates .*: expected 7 numbers, got 8"),
        ((0, 0, 0, 0, 0, 0, 0), (0, 0, 0, 0), "speeds .*: expected 3 numbers, got 4"),
        ((0, 0, 0, 0, 0, 0, 0), 0.0, "speeds .*: expected 3 numbers, got an array of 0 dimensions"),
        (np.zeros((7, 1)), (0, 0, 0), "coordinates .*: expected 7 numbers, got an array of 2"),
        ("0,0,0,0,0,0,0", (0, 0, 0), "coordinates .*: expected numbers, got str"),
    ],
)
def test_eom_refuses_wrong_lengths_and_types(coordinates, speeds, expected):
    with pytest.raises(TypeError, match=expected):
        whipple.eom(whipple.Bicycle(), coordinates, speeds)


def test_eom_refuses_non_finite_numbers():
    with pytest.raises(ValueError, match="coordinates .*: nan is not a finite number"):
        whipple.eom(whipple.Bicycle(), (0, 0, 0, math.nan, 0, 0, 0), (0, 0, 0))
    with pytest.raises(ValueError, match="speeds .*: inf is not a finite number"):
        whipple.eom(whipple.Bicycle(), (0, 0, 0, 0, 0, 0, 0), (0, 0, math.inf))


@pytest.mark.parametrize("coordinates", [(0, 0, 0, 1.5, 1.5, 0, 0), (0, 0, 0, -1.5, -1.4, 0, 0)])
def test_eom_without_a_pitch_gives_the_command_message(cli_error, coordinates):
    status, stderr = cli_error("eom", "--coordinates", csv_of(coordinates), "--speeds", "0,0,0")
    assert status == 2
    message = cli_message(stderr)
    # The command names its option, the module its argument: the rest is the same.
    assert message.startswith("--coordinates: ")
    with pytest.raises(ValueError) as raised:
        whipple.eom(whipple.Bicycle(), coordinates, (0, 0, 0))
    text = str(raised.value)
    assert text.startswith("coordinates: ")
    assert text[len("coordinates: "):] == message[len("--coordinates: "):]


def expected_linearization(document, method):
    """The module's dict for one method: the command's bicycle, the method, the speeds and
    methods[method]."""
    return {"bicycle": document["bicycle"], "method": method, "speeds": document["speeds"],
            **document["methods"][method]}


@pytest.mark.parametrize("method", ["ad", "fd"])
@pytest.mark.parametrize(
    "spec, speeds",
    [("benchmark", [1.0, 5.0]), ("benchmark", [0.0, 2.0, 4.6, 7.5]), (FISHER, [3.0, 6.0]),
     ("simplified", [-2.0, 4.0])],
)
def test_linearize_equals_the_command(cli, same, spec, speeds, method):
    document = cli("linearize", "--bicycle", spec, "--speeds", csv_of(speeds), "--method", method,
                   "--json")
    assert list(document["methods"]) == [method]
    bicycle = whipple.Bicycle(spec)
    result = whipple.linearize(bicycle, speeds, method)
    same(result, expected_linearization(document, method))
    assert result["A"].shape == (len(speeds), 4, 4)
    assert result["B"].shape == (len(speeds), 4, 2)
    # The command's Appendix A matrices are the module's matrices().
    same(whipple.matrices(bicycle), {k: document["analytic"][k] for k in ["M", "C1", "K0", "K2"]})


def test_linearize_default_method_is_ad_and_one_speed_is_accepted(cli, same):
    document = cli("linearize", "--speeds", "5", "--method", "ad", "--json")
    same(whipple.linearize(whipple.Bicycle(), 5.0), expected_linearization(document, "ad"))
    same(whipple.linearize(whipple.Bicycle(), np.array([5.0])), expected_linearization(document, "ad"))


def test_linearize_refuses_an_unknown_method():
    # The command also accepts "both" and names its option (--method: ... one of fd, ad, both);
    # the module does one method per call.
    with pytest.raises(ValueError) as raised:
        whipple.linearize(whipple.Bicycle(), [1.0], "xx")
    assert str(raised.value) == "method: 'xx' is not one of ad, fd"


@pytest.mark.parametrize("speeds", [[0.0], [0.0, 0.0, -0.0], 0.0])
def test_linearize_refuses_only_zero_speeds_with_the_command_message(cli_error, speeds):
    given = speeds if isinstance(speeds, list) else [speeds]
    status, stderr = cli_error("linearize", "--speeds", csv_of(given), "--method", "ad")
    assert status == 2
    message = cli_message(stderr)
    assert message.startswith("--speeds: ")
    with pytest.raises(ValueError) as raised:
        whipple.linearize(whipple.Bicycle(), speeds)
    assert str(raised.value) == message[len("--"):]


def test_linearize_refuses_wrong_types():
    with pytest.raises(TypeError):
        whipple.linearize(whipple.Bicycle(), "1,2")
    with pytest.raises(TypeError):
        whipple.linearize(whipple.Bicycle(), np.ones((2, 2)))
    with pytest.raises(ValueError, match="speeds: nan is not a finite number"):
        whipple.linearize(whipple.Bicycle(), [1.0, math.nan])


TURNS = [
    # (command options, module keywords)
    ({"--lean": 0.1, "--steer": 0.05}, {"lean": 0.1, "steer": 0.05}),
    ({"--lean": 0.1, "--speed": 5.0}, {"lean": 0.1, "speed": 5.0}),
    ({"--lean": -0.2, "--speed": 3.0}, {"lean": -0.2, "speed": 3.0}),
    ({"--steer": 0.05, "--steer-torque": 0.1}, {"steer": 0.05, "steer_torque": 0.1}),
    ({"--lean": 0.1, "--steer-torque": 0.0}, {"lean": 0.1, "steer_torque": 0.0}),
    ({"--steer": 0.2, "--speed": 4.0}, {"steer": 0.2, "speed": 4.0}),
    # straight running: radius inf in the module, null in the command's JSON
    ({"--steer": 0.0, "--speed": 5.0}, {"steer": 0.0, "speed": 5.0}),
    ({"--lean": 0.0, "--speed": 5.0}, {"lean": 0.0, "speed": 5.0}),
    # no turn: the reason
    ({"--lean": 0.0, "--steer": 0.0}, {"lean": 0.0, "steer": 0.0}),
]


@pytest.mark.parametrize("options, keywords", TURNS)
def test_turn_equals_the_command(cli, same, options, keywords):
    args = [str(x) for pair in options.items() for x in (pair[0], repr(pair[1]))]
    document = cli("turn", *args, "--json")
    result = whipple.turn(whipple.Bicycle(), **keywords)
    same(result, document)
    for mine, theirs in zip(result["turns"], document["turns"]):
        if theirs["radius"] is None:
            assert mine["radius"] == math.inf
    if not document["turns"]:
        assert result["no_turn_reason"] != ""


@pytest.mark.parametrize("options, keywords", TURNS[:3])
def test_turn_with_the_speed_held_equals_the_command(cli, same, options, keywords):
    args = [str(x) for pair in options.items() for x in (pair[0], repr(pair[1]))]
    document = cli("turn", *args, "--held", "speed", "--json")
    result = whipple.turn(whipple.Bicycle(), held="speed", **keywords)
    same(result, document)
    assert result["held"] == "speed"
    assert all("T_thetaR" in turn and "family_eigenvalue" not in turn for turn in result["turns"])


@pytest.mark.parametrize("held", ["torque", "speed"])
def test_stability_map_equals_the_command(cli, same, held):
    # from 2.5 m/s: the weave's Hopf boundary ends at a double zero near 2.7 to 2.8 m/s (turns.md)
    document = cli("turns", "--stability-map", "--held", held, "--speed", "2.5:7:0.5", "--lean", "0:0.3:0.05", "--json")
    result = whipple.stability_map(whipple.Bicycle(), held=held, speed=(2.5, 7, 0.5), lean=(0, 0.3, 0.05))
    same(result, document)
    assert {b["kind"] for b in result["boundaries"]} == {"hopf", "real"}
    assert [m["kind"] for m in result["meeting_points"]] == ["double-zero"]


@pytest.mark.parametrize(
    "options, keywords",
    [(["--hands-free", "--step", "0.04", "--max-speed", "12"], {"step": 0.04, "max_speed": 12}),
     (["--speed", "5", "--step", "0.04"], {"speed": 5, "step": 0.04})],
    ids=["hands-free", "at one speed"],
)
def test_turns_equal_the_command(cli, same, options, keywords):
    document = cli("turns", *options, "--json")
    result = whipple.turns(whipple.Bicycle(), **keywords)
    same(result, document)
    assert result["families"]
    assert any(family["stable_parts"] for family in result["families"])


def test_turns_refuse_a_step_with_the_command_message(cli_error):
    status, stderr = cli_error("turns", "--hands-free", "--step", "0.5", "--json")
    assert status == 2
    message = cli_message(stderr)
    # The command puts its context, "turns" and the option, before the library's message.
    context = "turns --step: "
    assert message.startswith(context)
    with pytest.raises(ValueError) as raised:
        whipple.turns(whipple.Bicycle(), step=0.5)
    assert str(raised.value) == message[len(context):]


def test_turns_refuse_a_max_speed_at_one_speed():
    with pytest.raises(ValueError, match="max_speed limits the speed of hands-free turns"):
        whipple.turns(whipple.Bicycle(), speed=5, max_speed=10)


def test_turn_straight_running_has_an_infinite_radius():
    result = whipple.turn(whipple.Bicycle(), steer=0.0, speed=5.0)
    assert result["turns"]
    assert all(turn["radius"] == math.inf for turn in result["turns"])


@pytest.mark.parametrize("method", ["ad", "fd"])
def test_turn_of_a_data_bicycle_and_both_methods_equal_the_command(cli, same, method):
    document = cli("turn", "--bicycle", FISHER, "--lean", "0.1", "--speed", "5", "--method", method,
                   "--json")
    same(whipple.turn(whipple.Bicycle(FISHER), lean=0.1, speed=5, method=method), document)


@pytest.mark.parametrize(
    "options, keywords, context",
    [
        ([], {}, "turn"),
        (["--lean", "0.1"], {"lean": 0.1}, "turn"),
        (["--lean", "0.1", "--steer", "0.1", "--speed", "3"], {"lean": 0.1, "steer": 0.1, "speed": 3.0},
         "turn"),
        (["--lean", "0.1", "--steer", "0.1", "--speed", "3", "--steer-torque", "0"],
         {"lean": 0.1, "steer": 0.1, "speed": 3.0, "steer_torque": 0.0}, "turn"),
        (["--speed", "5", "--steer-torque", "0.1"], {"speed": 5.0, "steer_torque": 0.1}, "turn"),
        (["--lean", "2", "--speed", "3"], {"lean": 2.0, "speed": 3.0}, "turn --lean"),
        (["--steer", "4", "--speed", "3"], {"steer": 4.0, "speed": 3.0}, "turn --steer"),
    ],
    ids=["none given", "one given", "three given", "four given", "no lean or steer",
         "lean beyond pi/2", "steer beyond pi"],
)
def test_turn_refuses_other_requests_with_the_command_message(cli_error, options, keywords, context):
    status, stderr = cli_error("turn", *options, "--json")
    assert status == 2
    message = cli_message(stderr)
    # The command puts its context, "turn" and the option concerned, before the message of
    # the turn search (app/turn_output.cpp); the module raises that message.
    assert message.startswith(context + ": ")
    with pytest.raises(ValueError) as raised:
        whipple.turn(whipple.Bicycle(), **keywords)
    assert str(raised.value) == message[len(context + ": "):]


def test_turn_with_none_given_counts_as_not_given():
    # None is a keyword's default: lean=None is the same as leaving lean out.
    with pytest.raises(ValueError, match="1 given"):
        whipple.turn(whipple.Bicycle(), lean=None, steer=0.1)


def test_turn_refuses_wrong_types_and_values():
    with pytest.raises(TypeError):
        whipple.turn(whipple.Bicycle(), lean="0.1", steer=0.1)
    with pytest.raises(TypeError):
        whipple.turn(whipple.Bicycle(), 0.1, 0.1)  # keywords only
    with pytest.raises(ValueError, match="lean: nan is not a finite number"):
        whipple.turn(whipple.Bicycle(), lean=math.nan, steer=0.1)
    with pytest.raises(ValueError, match="method: 'xx' is not one of ad, fd"):
        whipple.turn(whipple.Bicycle(), lean=0.1, steer=0.1, method="xx")


@pytest.mark.parametrize(
    "call",
    [
        "whipple.turn(whipple.Bicycle(), lean=[], steer=0.1)",
        "whipple.turn(whipple.Bicycle(), lean=[0.1, 0.2], steer=0.1)",
    ],
)
def test_turn_refuses_other_than_one_number(call):
    # Run in a child interpreter: an argument read past its end would end the process, not
    # raise. Each quantity is one number: an empty or longer array is not one.
    done = run_python(
        "import whipple\n"
        "try:\n"
        f"    {call}\n"
        "    print('accepted')\n"
        "except TypeError:\n"
        "    print('TypeError')\n"
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "TypeError"
