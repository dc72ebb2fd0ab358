"""The transfer functions and mode shapes of (5.3): whipple.bode and whipple.modes against
`whipple bode --json` and `whipple modes --json`, to every digit (conftest.py: the same code,
17-digit JSON), and their refusals."""

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR

FISHER = str(BICYCLES_DIR / "FisherBenchmark.txt")


@pytest.mark.parametrize("spec", ["benchmark", FISHER])
@pytest.mark.parametrize("inp,out", [("T_delta", "phi"), ("T_phi", "delta_dot"), ("T_delta", "delta")])
def test_bode_equals_the_command(cli, same, spec, inp, out):
    document = cli("bode", "--json", "--bicycle", spec, "--speed", "1,4.6,-2", "--input", inp, "--output", out,
                   "--frequencies", "0.2:60:37")
    result = whipple.bode(whipple.Bicycle(spec), [1.0, 4.6, -2.0], input=inp, output=out,
                          frequencies=document["frequencies"])
    same(result, document)


def test_bode_default_frequencies_are_the_commands(cli, same):
    document = cli("bode", "--json", "--speed", "5")
    result = whipple.bode(whipple.Bicycle(), 5.0)
    assert len(document["frequencies"]) == 200
    same(result, document)
    assert isinstance(result["magnitude_db"], np.ndarray) and result["magnitude_db"].shape == (1, 200)


@pytest.mark.parametrize("spec", ["benchmark", "simplified", FISHER])
def test_modes_equal_the_command(cli, same, spec):
    document = cli("modes", "--json", "--bicycle", spec, "--speeds", "0:10:0.5")
    same(whipple.modes(whipple.Bicycle(spec), document["speeds"]), document)


def test_modes_at_one_speed_equal_the_command(cli, same):
    same(whipple.modes(whipple.Bicycle(), 4.6), cli("modes", "--json", "--speed", "4.6"))


@pytest.mark.parametrize(
    "kwargs,message",
    [
        ({"input": "T_psi"}, "input: 'T_psi' is not T_phi or T_delta"),
        ({"output": "psi"}, "output: 'psi' is not phi, delta, phi_dot or delta_dot"),
        ({"frequencies": [1.0, 0.5]}, "frequencies: frequency 1 = .* must increase"),
        ({"frequencies": [0.0, 1.0]}, "frequencies: frequency 0 = .* not positive"),
        ({"frequencies": [-1.0, 1.0]}, "frequencies: frequency 0 = .* not positive"),
    ],
)
def test_bode_refusals(kwargs, message):
    with pytest.raises(ValueError, match=message):
        whipple.bode(whipple.Bicycle(), 5.0, **kwargs)


def test_bode_and_modes_want_numbers():
    with pytest.raises(TypeError, match="speeds: expected numbers"):
        whipple.bode(whipple.Bicycle(), "5")
    with pytest.raises(TypeError, match="frequencies: expected numbers"):
        whipple.bode(whipple.Bicycle(), 5.0, frequencies=["a"])
    with pytest.raises(TypeError, match="speeds: expected numbers"):
        whipple.modes(whipple.Bicycle(), "5")
