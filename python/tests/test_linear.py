"""The linearized model (5.3): matrices, eigen, critical_speeds against `whipple matrices`,
`eigen` and `speeds` with --json; state_space against the first-order form of matrices()."""

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, run_python

BICYCLES = [
    "benchmark",
    "simplified",
    str(BICYCLES_DIR / "FisherBenchmark.txt"),
    str(BICYCLES_DIR / "PistaBenchmark.txt"),
    str(BICYCLES_DIR / "TmsBenchmark.txt"),  # no capsize speed: v_c and the range absent
]


@pytest.mark.parametrize("spec", BICYCLES)
def test_matrices_equal_the_command(cli, same, spec):
    result = whipple.matrices(whipple.Bicycle(spec))
    assert sorted(result) == ["C1", "K0", "K2", "M"]
    document = cli("matrices", "--json", "--bicycle", spec)
    assert document["bicycle"] == whipple.Bicycle(spec).name
    for key in ["M", "C1", "K0", "K2"]:
        assert isinstance(result[key], np.ndarray) and result[key].shape == (2, 2)
        assert result[key].dtype == np.float64
        same(result[key], document[key], key)


def check_eigen(values, modes, document):
    """values (n, 4) complex and modes n lists of 4 names equal the slots of
    `whipple eigen --json`, in its order."""
    rows = document["eigenvalues"]
    assert isinstance(values, np.ndarray) and values.dtype == np.complex128
    assert values.shape == (len(rows), 4)
    assert len(modes) == len(rows)
    for i, row in enumerate(rows):
        assert len(row) == 4 and len(modes[i]) == 4
        for k, slot in enumerate(row):
            assert values[i, k].real == slot["re"], (i, k)
            assert values[i, k].imag == slot["im"], (i, k)
            assert modes[i][k] == slot["mode"], (i, k)


@pytest.mark.parametrize("spec", ["benchmark", str(BICYCLES_DIR / "FisherBenchmark.txt")])
def test_eigen_sweep_equals_the_command(cli, spec):
    document = cli("eigen", "--speeds", "0:10:0.5", "--json", "--bicycle", spec)
    speeds = document["speeds"]  # the command's own speeds: the same doubles to the module
    assert len(speeds) == 21 and speeds[0] == 0 and speeds[-1] == 10
    bicycle = whipple.Bicycle(spec)
    for given in (speeds, tuple(speeds), np.array(speeds)):
        values, modes = whipple.eigen(bicycle, given)
        check_eigen(values, modes, document)


@pytest.mark.parametrize("speed", [0.0, 0.3, 4.6, 5.0, 12.0, -2.0])
def test_eigen_at_one_speed_equals_the_command(cli, speed):
    document = cli("eigen", "--speed", repr(speed), "--json")
    assert document["speeds"] == [speed]
    bicycle = whipple.Bicycle()
    givens = [speed, np.float64(speed), [speed], (speed,), np.array([speed])]
    if speed == int(speed):
        givens.append(int(speed))
    for given in givens:
        values, modes = whipple.eigen(bicycle, given)
        check_eigen(values, modes, document)


def test_eigen_of_no_speeds_is_empty():
    values, modes = whipple.eigen(whipple.Bicycle(), [])
    assert values.shape == (0, 4)
    assert modes == []


@pytest.mark.parametrize("spec", BICYCLES)
def test_critical_speeds_equal_the_command(cli, same, spec):
    result = whipple.critical_speeds(whipple.Bicycle(spec))
    document = cli("speeds", "--json", "--bicycle", spec)
    same(result, document)
    # None where the command has null: a speed the bicycle does not have (not a NaN).
    for key in ["v_d", "v_w", "v_c", "self_stable_range"]:
        if document[key] is None:
            assert result[key] is None, key


def test_critical_speeds_of_the_benchmark():
    # The paper's section 6 values, to the digits it prints (v_w = 4.292 m/s, v_c = 6.024 m/s).
    result = whipple.critical_speeds(whipple.Bicycle())
    assert round(result["v_w"], 3) == 4.292
    assert round(result["v_c"], 3) == 6.024
    assert isinstance(result["self_stable_range"], np.ndarray)
    assert list(result["self_stable_range"]) == [result["v_w"], result["v_c"]]


def first_order_form(bicycle, v):
    """(A, B) of x' = A x + B u from matrices(): x = (phi, delta, phi_dot, delta_dot)."""
    m = whipple.matrices(bicycle)
    M_inv = np.linalg.inv(m["M"])
    K = bicycle.g * m["K0"] + v * v * m["K2"]
    A = np.zeros((4, 4))
    A[:2, 2:] = np.eye(2)
    A[2:, :2] = -M_inv @ K
    A[2:, 2:] = -M_inv @ (v * m["C1"])
    B = np.zeros((4, 2))
    B[2:, :] = M_inv
    return A, B


@pytest.mark.parametrize("spec", ["benchmark", "simplified", str(BICYCLES_DIR / "FisherBenchmark.txt")])
@pytest.mark.parametrize("v", [0.0, 1.0, 4.6, 10.0, -3.0])
def test_state_space_is_the_first_order_form(spec, v):
    bicycle = whipple.Bicycle(spec)
    A, B = whipple.state_space(bicycle, v)
    assert A.shape == (4, 4) and B.shape == (4, 2)
    assert A.dtype == np.float64 and B.dtype == np.float64
    # The kinematic rows [0 I] and the zero rows of B are exact: no arithmetic makes them.
    assert (A[:2, :2] == 0).all()
    assert (A[:2, 2:] == np.eye(2)).all()
    assert (B[:2, :] == 0).all()
    A_np, B_np = first_order_form(bicycle, v)
    # Tolerance: 16 ulps of the largest entry. The module solves with Eigen's inverse of M
    # and numpy with LAPACK's: the same products, rounded differently in the last bits
    # (entries of 1e1..1e2, each a sum of two products of a 2x2 inverse).
    eps = np.finfo(float).eps
    assert np.abs(A - A_np).max() <= 16 * eps * np.abs(A_np).max()
    assert np.abs(B - B_np).max() <= 16 * eps * np.abs(B_np).max()


def test_state_space_eigenvalues_match_eigen():
    bicycle = whipple.Bicycle()
    A, _ = whipple.state_space(bicycle, 5.0)
    values, _ = whipple.eigen(bicycle, 5.0)
    # Tolerance 1e-9 [1/s]: numpy's eigenvalues of A against the module's (another
    # algorithm on the same matrix); the roots are of order 1..14 and simple.
    ours = sorted(values[0], key=lambda z: (round(z.real, 6), z.imag))
    numpys = sorted(np.linalg.eigvals(A), key=lambda z: (round(z.real, 6), z.imag))
    assert np.abs(np.array(ours) - np.array(numpys)).max() < 1e-9


@pytest.mark.parametrize(
    "speeds",
    [np.zeros((2, 2)), [[1.0, 2.0]], np.zeros((1, 1, 1))],
    ids=["2-D array", "nested list", "3-D array"],
)
def test_eigen_refuses_arrays_of_more_dimensions(speeds):
    with pytest.raises(TypeError, match="speeds: expected a number or a 1-D array"):
        whipple.eigen(whipple.Bicycle(), speeds)


@pytest.mark.parametrize("speeds", ["5", b"5", None, ["a", "b"], {"v": 5}])
def test_eigen_refuses_non_numbers(speeds):
    with pytest.raises(TypeError, match="speeds: expected numbers"):
        whipple.eigen(whipple.Bicycle(), speeds)


@pytest.mark.parametrize("v", ["5", None, np.zeros((2, 2))])
def test_state_space_refuses_non_numbers(v):
    with pytest.raises(TypeError):
        whipple.state_space(whipple.Bicycle(), v)


@pytest.mark.parametrize("v", ["[]", "[1.0, 2.0]", "np.array([3.0, 4.0])"])
def test_state_space_refuses_other_than_one_speed(v):
    # v is one forward speed: an empty array or several speeds are not one. Run in a child
    # interpreter: an argument read past its end would end the process, not raise.
    done = run_python(
        "import numpy as np, whipple\n"
        "try:\n"
        f"    whipple.state_space(whipple.Bicycle(), {v})\n"
        "    print('accepted')\n"
        "except TypeError:\n"
        "    print('TypeError')\n"
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "TypeError"


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_speed_is_a_value_error(bad):
    with pytest.raises(ValueError, match="speeds: .* is not a finite number"):
        whipple.eigen(whipple.Bicycle(), bad)
    with pytest.raises(ValueError, match="speeds: .* is not a finite number"):
        whipple.eigen(whipple.Bicycle(), [1.0, bad])
    with pytest.raises(ValueError, match="v: .* is not a finite number"):
        whipple.state_space(whipple.Bicycle(), bad)


def test_functions_refuse_a_non_bicycle():
    for function in (whipple.matrices, whipple.critical_speeds):
        with pytest.raises(TypeError):
            function("benchmark")
    with pytest.raises(TypeError):
        whipple.eigen("benchmark", 5.0)


@pytest.mark.parametrize("v", [range(0), range(3), [], [4.6], np.array([4.6]), np.array([]), True, 4.6 + 0j])
def test_state_space_wants_one_real_number(v):
    # One speed: an empty or longer sequence, a bool or a complex number is no speed.
    with pytest.raises(TypeError, match="v: expected"):
        whipple.state_space(whipple.Bicycle(), v)


@pytest.mark.parametrize("speeds", [["5"], np.array([1 + 2j]), np.array([True]), [None]])
def test_eigen_wants_real_numbers(speeds):
    with pytest.raises(TypeError, match="speeds: expected numbers"):
        whipple.eigen(whipple.Bicycle(), speeds)
