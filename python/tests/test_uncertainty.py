"""The parameters' uncertainties propagated to the critical speeds and the eigenvalues:
speed_uncertainty, eigen_uncertainty and monte_carlo against `whipple speeds` and `eigen` with
--uncertainty or --samples and --json (exact: the same code, 17-digit JSON)."""

import json
import warnings

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, assert_ctrl_c_interrupts

# Measured bicycles whose files give the parameters' standard uncertainties (+/-).
MEASURED = [str(BICYCLES_DIR / name) for name in
            ["FisherBenchmark.txt", "PistaBenchmark.txt", "Balanceassistv1Benchmark.txt"]]
# Without sigmas: the paper's benchmark, and a file without +/- whose v_c is absent.
WITHOUT_SIGMAS = ["benchmark", str(BICYCLES_DIR / "TmsBenchmark.txt")]
# The command's START:STOP:STEP; the module is given the speeds the command used.
SPEEDS = "0.5:8:2.5"


@pytest.mark.parametrize("spec", [*WITHOUT_SIGMAS, *MEASURED])
def test_speed_uncertainty_equals_the_command(cli, same, spec):
    result = whipple.speed_uncertainty(whipple.Bicycle(spec))
    same(result, cli("speeds", "--uncertainty", "--json", "--bicycle", spec))
    if spec in MEASURED:  # the files' sigmas reach the weave speed
        assert result["v_w"]["sigma"] > 0.0


def test_speed_uncertainty_is_zero_without_sigmas():
    # The benchmark's Table 1 values carry no uncertainty: every sigma is 0, every value the
    # plain critical speed.
    result = whipple.speed_uncertainty(whipple.Bicycle())
    plain = whipple.critical_speeds(whipple.Bicycle())
    for key in ["v_d", "v_w", "v_c"]:
        assert result[key]["sigma"] == 0.0, key
        assert result[key]["value"] == plain[key], key


@pytest.mark.parametrize("spec", MEASURED)
def test_eigen_uncertainty_equals_the_command(cli, same, spec):
    document = cli("eigen", "--uncertainty", "--json", "--bicycle", spec, "--speeds", SPEEDS)
    speeds = np.array(document["speeds"])
    assert len(speeds) == 4
    result = whipple.eigen_uncertainty(whipple.Bicycle(spec), speeds)
    same(result, document)
    # The values are those of eigen(), slot by slot.
    values, _ = whipple.eigen(whipple.Bicycle(spec), speeds)
    for i, row in enumerate(result["eigenvalues"]):
        for k, slot in enumerate(row):
            assert complex(slot["re"]["value"], slot["im"]["value"]) == values[i, k]


def test_monte_carlo_speeds_equal_the_command_for_any_thread_count(cli, same):
    spec = MEASURED[0]
    document = cli("speeds", "--samples", 400, "--seed", 7, "--json", "--bicycle", spec)
    for threads in [1, 3]:
        same(whipple.monte_carlo(whipple.Bicycle(spec), 400, seed=7, threads=threads), document)


def test_monte_carlo_eigenvalues_equal_the_command(cli, same):
    spec = MEASURED[1]
    document = cli("eigen", "--samples", 300, "--seed", 11, "--json", "--bicycle", spec, "--speeds", SPEEDS)
    result = whipple.monte_carlo(whipple.Bicycle(spec), 300, seed=11, threads=2, speeds=document["speeds"])
    same(result, document)


def test_monte_carlo_of_a_bicycle_with_measured_inertias(cli, same):
    # Yellow's front frame breaks the triangle inequality as measured: its draws may too, when
    # accepted as the command's --accept-measured-inertia accepts them.
    spec = str(BICYCLES_DIR / "YellowBenchmark.txt")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        bicycle = whipple.Bicycle(spec, accept_measured_inertia=True)
    result = whipple.monte_carlo(bicycle, 200, seed=5, accept_measured_inertia=True)
    document = cli("speeds", "--samples", 200, "--seed", 5, "--json", "--bicycle", spec,
                   "--accept-measured-inertia")
    same(result, document)
    strict = whipple.monte_carlo(bicycle, 200, seed=5)
    assert strict["rejected"] > result["rejected"]


def test_monte_carlo_takes_numpy_integers(same):
    bicycle = whipple.Bicycle(MEASURED[0])
    result = whipple.monte_carlo(bicycle, np.int64(50), seed=np.uint64(2**64 - 1), threads=np.int32(2))
    assert result["samples"] == 50 and result["seed"] == 2**64 - 1
    # The same document as from Python ints (made a plain JSON tree, the form `same` compares with).
    same(result, json.loads(json.dumps(whipple.monte_carlo(bicycle, 50, seed=2**64 - 1), default=list)))


# The command's ranges (--samples, --seed, --threads) in its words, then the library's rules.
@pytest.mark.parametrize("arguments, message", [
    ({"samples": 1}, "samples: 1 is not an integer in [2, 100000000]"),
    ({"samples": 2**63}, "samples: 9223372036854775808 is not an integer in [2, 100000000]"),
    ({"samples": 10, "seed": -1}, "seed: -1 is not an integer in [0, 18446744073709551615]"),
    ({"samples": 10, "seed": 2**64}, "seed: 18446744073709551616 is not an integer in [0, 18446744073709551615]"),
    ({"samples": 10, "threads": 0}, "threads: 0 is not an integer in [1, 1024]"),
    ({"samples": 10, "threads": 2**40}, "threads: 1099511627776 is not an integer in [1, 1024]"),
    ({"samples": 10, "speeds": [1.0, float("nan")]}, "speeds: nan is not a finite number"),
    ({"samples": 2000000, "speeds": [1.0, 2.0]}, "samples = 2000000: times (1 + the number of speeds) must not exceed 4e6"),
])
def test_monte_carlo_refuses_bad_options(arguments, message):
    with pytest.raises(ValueError) as error:
        whipple.monte_carlo(whipple.Bicycle(MEASURED[0]), **arguments)
    assert message in str(error.value)


@pytest.mark.parametrize("arguments", [{"samples": 10.0}, {"samples": True}, {"samples": 10, "seed": "1"},
                                       {"samples": 10, "threads": 1.5}])
def test_monte_carlo_refuses_what_is_not_an_integer(arguments):
    with pytest.raises(TypeError) as error:
        whipple.monte_carlo(whipple.Bicycle(MEASURED[0]), **arguments)
    assert "expected an integer" in str(error.value)


def test_ctrl_c_stops_a_monte_carlo_with_keyboard_interrupt():
    # 4e6 sets take about two minutes on one thread; the workers stop after the set in hand
    # and the calling thread asks Python every 50 ms.
    assert_ctrl_c_interrupts(f"bicycle = whipple.Bicycle({MEASURED[0]!r})",
                             "whipple.monte_carlo(bicycle, 4000000, threads=2)")
