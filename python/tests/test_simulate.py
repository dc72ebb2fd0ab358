"""whipple.simulate against `whipple simulate --json --csv FILE`, bit for bit: every column of
the CSV (17 significant digits: float() gives back the very doubles) and the summary."""

import math
import threading
import time

import numpy as np
import pytest
import whipple

from conftest import BICYCLES_DIR, assert_ctrl_c_interrupts, assert_same, cli_message, read_trajectory_csv, run_cli_json

FISHER = str(BICYCLES_DIR / "FisherBenchmark.txt")


def option_text(value):
    """A value as the command's option text: floats by repr (the shortest text that reads back
    to the same double), ints and str as they are."""
    return repr(value) if isinstance(value, float) else str(value)


def cli_args(keywords):
    """The command's options for the module's keywords: speed=3.0 -> --speed 3.0."""
    args = []
    for key, value in keywords.items():
        if key == "bicycle":
            args += ["--bicycle", value]
        else:
            args += ["--" + key.replace("_", "-"), option_text(value)]
    return args


def without_cpu_seconds(summary):
    # cpu_seconds is the processor time the run took: it differs from one run to the next.
    return {key: value for key, value in summary.items() if key != "cpu_seconds"}


def same_bits(a, b):
    """Whether two float64 arrays are equal bit for bit (NaN matching NaN: a CSV cell 'nan'
    keeps no payload)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return False
    nan = np.isnan(a)
    if not (nan == np.isnan(b)).all():
        return False
    return bool((a[~nan].view(np.uint64) == b[~nan].view(np.uint64)).all())


def command_run(tmp_path, args):
    """(summary, names, units, columns) of `whipple simulate ARGS --json --csv FILE`."""
    csv = tmp_path / f"run-{len(list(tmp_path.iterdir()))}.csv"
    summary = run_cli_json("simulate", *args, "--json", "--csv", str(csv))
    names, units, columns = read_trajectory_csv(csv)
    return summary, names, units, columns


def check_against_command(result, command):
    summary, names, units, columns = command
    assert isinstance(result, whipple.Simulation)
    assert list(result.columns) == names
    assert [result.units[name] for name in names] == units
    assert list(result.units) == names
    rows = len(columns["t"])
    assert len(result) == rows
    for name in names:
        values = result[name]
        assert isinstance(values, np.ndarray) and values.dtype == np.float64, name
        assert same_bits(values, columns[name]), name
        assert getattr(result, name) is values or same_bits(getattr(result, name), values), name
        assert name in result
    assert "cpu_seconds" in result.summary and result.summary["cpu_seconds"] >= 0
    assert_same(without_cpu_seconds(result.summary), without_cpu_seconds(summary), "summary")
    assert result.status == summary["status"]
    assert result.message == summary["message"]


RUNS = {
    "defaults": {},
    "speed 3, lean 0.1, steer rate -0.3": {"speed": 3.0, "lean": 0.1, "steer_rate": -0.3, "duration": 2.0},
    "erk": {"integrator": "erk", "duration": 3.0},
    "erk from a lean": {"integrator": "erk", "speed": 5.5, "lean": 0.05, "lean_rate": 0.0, "duration": 2.0},
    "falls by a wheel's lift-off": {"speed": 1.0, "duration": 3.0},
    "falls past the fall limit": {"speed": 2.0, "lean": 0.2, "fall_limit": 0.4},
    "lean and steer torques": {"lean_torque": 0.5, "steer_torque": -0.2, "duration": 2.0},
    "every option": {"speed": 5.0, "lean": -0.05, "steer": 0.02, "lean_rate": 0.0, "steer_rate": 0.1,
                     "yaw": 0.3, "duration": 1.5, "output_step": 0.02, "fall_limit": 1.0,
                     "rtol": 1e-8, "atol": 1e-10, "max_steps": 100000},
    "a data bicycle": {"bicycle": FISHER, "speed": 6.0, "duration": 2.0},
}


@pytest.mark.parametrize("keywords", RUNS.values(), ids=RUNS.keys())
def test_simulate_equals_the_command(tmp_path, keywords):
    command = command_run(tmp_path, cli_args(keywords))
    python_keywords = dict(keywords)
    bicycle = whipple.Bicycle(python_keywords.pop("bicycle", "benchmark"))
    result = whipple.simulate(bicycle, **python_keywords)
    check_against_command(result, command)


def test_simulate_defaults_are_the_paper_run():
    # Section 8: the benchmark at 4.6 m/s with a lean rate of 0.5 rad/s, 5 s.
    result = whipple.simulate()
    assert result.status == "completed"
    assert result.t[0] == 0 and result.t[-1] == 5.0
    assert len(result) == 501
    assert result.v[0] == 4.6 and result.phi_dot[0] == 0.5
    assert result.summary["bicycle"] == "benchmark"
    assert result.summary["integrator"] == "ida"


# The columns each sample content computes beyond the one before it (trajectory.hpp's
# SampleContent, output/trajectory_columns.cpp).
ADDED_COLUMNS = {
    "energy": ["kinetic_energy", "potential_energy", "total_energy", "holonomic_residual",
               "nonholonomic_residual", "vertical_velocity_residual"],
    "accelerations": ["phi_ddot", "delta_ddot"],
    "everything": ["rear_longitudinal", "rear_lateral", "rear_normal", "front_longitudinal",
                   "front_lateral", "front_normal"],
}


@pytest.mark.parametrize("integrator", ["ida", "erk"])
@pytest.mark.parametrize("content", ["state", "energy", "accelerations"])
def test_less_sample_content_holds_its_columns_and_completes_bit_for_bit(integrator, content):
    # A run that asks for less integrates the same steps (the samples are read from it, never
    # fed back), so its columns and its completed columns equal everything's bit for bit.
    full = whipple.simulate(integrator=integrator, duration=2.0)
    part = whipple.simulate(integrator=integrator, duration=2.0, sample_content=content)
    assert part.sample_content == content and full.sample_content == "everything"
    levels = ["state", *ADDED_COLUMNS]
    omitted = [name for level in levels[levels.index(content) + 1:] for name in ADDED_COLUMNS[level]]
    assert list(part.columns) == [name for name in full.columns if name not in omitted]
    for name in part.columns:
        assert same_bits(part[name], full[name]), name
    for name in omitted:
        assert name not in part
    completed = part.complete()
    assert completed.sample_content == "everything"
    assert list(completed.columns) == list(full.columns)
    for name in full.columns:
        assert same_bits(completed[name], full[name]), name
    if content == "state":  # the samples hold no energy: drift and residuals not measured
        assert math.isnan(part.summary["energy"]["max_relative_drift"])
    else:
        assert part.summary["energy"] == full.summary["energy"]


def test_a_page_of_less_sample_content_is_the_page_of_everything(tmp_path):
    # The animation page draws the energy drift: it is made from the completed samples.
    whipple.simulate(duration=1.0, sample_content="state").to_html(tmp_path / "state.html")
    whipple.simulate(duration=1.0).to_html(tmp_path / "everything.html")
    assert (tmp_path / "state.html").read_bytes() == (tmp_path / "everything.html").read_bytes()


def test_unknown_sample_content_is_a_value_error():
    with pytest.raises(ValueError, match="sample_content: 'forces' is not one of state, energy, accelerations, everything"):
        whipple.simulate(sample_content="forces")


def test_simulation_refuses_unknown_columns():
    result = whipple.simulate(duration=0.1)
    with pytest.raises(KeyError):
        result["no_such_column"]
    with pytest.raises(AttributeError):
        result.no_such_column
    assert "no_such_column" not in result


# An inputs table: t, T_delta, T_phi, T_thetaR, linear between rows, the last held after.
TABLE = {
    "t": [0.0, 0.25, 0.7, 1.1, 1.5],
    "T_delta": [0.0, 0.8, -0.45, 0.1, 0.0],
    "T_phi": [0.0, 0.0, 1.7, -0.3, 0.0],
    "T_thetaR": [0.0, 0.5, 0.5, 0.0, 0.0],
}


def write_table(path, table):
    names = list(table)
    rows = zip(*(table[name] for name in names))
    path.write_text(",".join(names) + "\n" + "".join(",".join(repr(x) for x in row) + "\n" for row in rows))
    return str(path)


@pytest.mark.parametrize("columns", [["t", "T_delta"], ["t", "T_delta", "T_phi"],
                                     ["t", "T_delta", "T_phi", "T_thetaR"]])
def test_inputs_table_as_dict_array_and_file_equals_the_command(tmp_path, columns):
    table = {name: TABLE[name] for name in columns}
    options = {"duration": 2.0, "speed": 4.0}
    command = command_run(tmp_path, cli_args(options) + ["--inputs", write_table(tmp_path / "in.csv", table)])
    as_dict = whipple.simulate(**options, inputs=table)
    as_array = whipple.simulate(**options, inputs=np.array([table[name] for name in columns]).T)
    as_numpy_dict = whipple.simulate(**options, inputs={k: np.array(v) for k, v in table.items()})
    for result in (as_dict, as_array, as_numpy_dict):
        check_against_command(result, command)
    # The torques of the table are those applied: its first row's at t = 0, and its last
    # row's, held, after its last time (1.5 s).
    for name in columns[1:]:
        assert as_dict[name][0] == table[name][0], name
        assert (as_dict[name][as_dict.t > 1.5] == table[name][-1]).all(), name
        assert (as_dict[name] != 0).any() or all(x == 0 for x in table[name]), name


def test_inputs_table_beside_a_constant_of_another_torque_equals_the_command(tmp_path):
    table = {name: TABLE[name] for name in ["t", "T_delta"]}
    options = {"duration": 1.5, "lean_torque": 0.3}
    command = command_run(tmp_path, cli_args(options) + ["--inputs", write_table(tmp_path / "in.csv", table)])
    check_against_command(whipple.simulate(**options, inputs=table), command)


def test_a_dicts_columns_in_any_order_are_the_same_table():
    # A dict's order is not a table's: t need not come first.
    first = whipple.simulate(duration=1.0, inputs={"t": [0.0, 1.0], "T_delta": [0.0, 0.5]})
    last = whipple.simulate(duration=1.0, inputs={"T_delta": [0.0, 0.5], "t": [0.0, 1.0]})
    for name in first.columns:
        assert np.array_equal(first[name], last[name]), name  # exact: the same table


def test_a_column_name_the_csv_text_cannot_carry_is_refused():
    with pytest.raises(ValueError, match="is not a column"):
        whipple.simulate(inputs={"t": [0.0, 1.0], "T_delta": [0.0, 1.0], "T_phi,x": [0.0, 1.0]})


def test_refused_inputs_table_gives_the_command_message(cli_error, tmp_path):
    table = {"t": [0.0, 1.0, 0.5], "T_delta": [0.0, 0.0, 0.0]}
    path = write_table(tmp_path / "bad.csv", table)
    status, stderr = cli_error("simulate", "--inputs", path)
    assert status == 2
    message = cli_message(stderr)
    assert message.startswith(path + ": line 4: ")
    # The module reads the table as the same CSV text, with "inputs" as the source.
    for inputs in (table, np.array([table["t"], table["T_delta"]]).T):
        with pytest.raises(ValueError) as raised:
            whipple.simulate(inputs=inputs)
        assert str(raised.value) == "inputs" + message[len(path):]


@pytest.mark.parametrize(
    "inputs",
    [{"t": [0.0, 1.0]}, {"t": [0.0, 1.0], "T_delta": [0.0, 1.0], "T_steer": [0.0, 1.0]},
     {"t": [0.5, 1.0], "T_delta": [0.0, 1.0]}],
    ids=["no T_delta", "unknown column", "first t above 0"],
)
def test_refused_inputs_tables_give_the_command_messages(cli_error, tmp_path, inputs):
    path = write_table(tmp_path / "bad.csv", inputs)
    status, stderr = cli_error("simulate", "--inputs", path)
    assert status == 2
    message = cli_message(stderr)
    assert message.startswith(path + ": ")
    with pytest.raises(ValueError) as raised:
        whipple.simulate(inputs=inputs)
    assert str(raised.value) == "inputs" + message[len(path):]


@pytest.mark.parametrize(
    "inputs",
    [np.zeros((3, 5)), np.zeros((3, 1)), np.zeros(3), "in.csv",
     {"t": [0.0, 1.0], "T_delta": [0.0]}, {1: [0.0, 1.0]}, {"t": "0,1", "T_delta": [0.0, 1.0]}],
    ids=["5 columns", "1 column", "1-D", "a path", "unequal columns", "non-str name", "a str column"],
)
def test_inputs_of_the_wrong_type_or_shape_are_type_errors(inputs):
    with pytest.raises(TypeError):
        whipple.simulate(duration=0.1, inputs=inputs)


def test_inputs_function_of_constants_equals_constant_torques():
    calls = []

    def inputs(t, q, u):
        if not calls:
            calls.append((t, q, u))
        return (0.5, -0.2, 0.0)

    by_function = whipple.simulate(duration=2.0, inputs=inputs)
    by_constants = whipple.simulate(duration=2.0, lean_torque=0.5, steer_torque=-0.2)
    assert calls
    t, q, u = calls[0]
    assert isinstance(t, float)
    assert np.size(q) == 8 and np.size(u) == 8
    assert list(by_function.columns) == list(by_constants.columns)
    for name in by_constants.columns:
        assert same_bits(by_function[name], by_constants[name]), name
    assert_same(without_cpu_seconds(by_function.summary), without_cpu_seconds(by_constants.summary))


def test_inputs_function_sees_the_state():
    # The function is called with the state the run is at: at the output samples' times the
    # coordinates and rates of the columns (q: x_P ... theta_F, u: their rates).
    names = ["x_P", "y_P", "psi", "phi", "theta_B", "delta", "theta_R", "theta_F"]
    seen = {}

    def inputs(t, q, u):
        seen.setdefault(t, []).append((np.array(q, dtype=float).ravel(), np.array(u, dtype=float).ravel()))
        return (0.0, 0.1 * math.sin(t), 0.0)

    result = whipple.simulate(duration=1.0, inputs=inputs)
    assert result.status == "completed"
    q0 = [result[name][0] for name in names]
    u0 = [result[name + "_dot"][0] for name in names]
    assert any(same_bits(q, q0) and same_bits(u, u0) for q, u in seen[result.t[0]])
    # The steer torque column is the function's value at each sample (a function of t only).
    assert same_bits(result.T_delta, [0.1 * math.sin(t) for t in result.t])


def test_inputs_function_gets_the_eight_coordinates_and_rates_as_1d_arrays():
    # q and u are the eight coordinates and the eight rates: q[3] is the lean phi, a number.
    shapes = set()

    def inputs(t, q, u):
        shapes.add((np.shape(q), np.shape(u)))
        return (0.0, 0.0, 0.0)

    whipple.simulate(duration=0.1, inputs=inputs)
    assert shapes == {((8,), (8,))}


def test_inputs_function_of_the_state_as_feedback():
    # A steer torque proportional to the lean: T_delta = 2 phi, written as one would.
    result = whipple.simulate(duration=1.0, inputs=lambda t, q, u: (0.0, 2.0 * q[3], 0.0))
    assert result.status == "completed"
    # At each sample the torque applied is the function of that sample's state.
    assert same_bits(result.T_delta, 2.0 * result.phi)


class InputsFailure(Exception):
    pass


@pytest.mark.parametrize("error", [ZeroDivisionError, InputsFailure, KeyError])
@pytest.mark.parametrize("integrator", ["ida", "erk"])
def test_inputs_function_exception_is_raised_again(error, integrator):
    # With erk the failed explicit run is repeated by IDA, which must not hide the exception.
    def inputs(t, q, u):
        if t > 0.3:
            raise error("from the inputs function")
        return (0.0, 0.0, 0.0)

    with pytest.raises(error):
        whipple.simulate(duration=1.0, inputs=inputs, integrator=integrator)


def test_inputs_function_raising_at_once_is_raised_again():
    with pytest.raises(ZeroDivisionError):
        whipple.simulate(duration=1.0, inputs=lambda t, q, u: 1 / 0)


@pytest.mark.parametrize("returned", [(1.0, 2.0), (1.0, 2.0, 3.0, 4.0), "abc", None, 5.0])
def test_inputs_function_returning_no_three_torques_is_a_type_error(returned):
    with pytest.raises(TypeError):
        whipple.simulate(duration=1.0, inputs=lambda t, q, u: returned)


def test_inputs_function_returning_a_non_finite_torque_is_a_value_error():
    with pytest.raises(ValueError, match="is not a finite number"):
        whipple.simulate(duration=1.0, inputs=lambda t, q, u: (0.0, math.nan, 0.0))


def test_a_torque_from_two_sources_is_a_value_error(cli_error, tmp_path):
    table = {"t": [0.0, 1.0], "T_delta": [0.0, 0.5], "T_phi": [0.0, 0.0]}
    with pytest.raises(ValueError) as raised:
        whipple.simulate(steer_torque=0.1, inputs=table)
    assert str(raised.value) == "steer_torque and inputs both give T_delta: give each torque once"
    with pytest.raises(ValueError) as raised:
        whipple.simulate(lean_torque=0.1, inputs=table)
    assert str(raised.value) == "lean_torque and inputs both give T_phi: give each torque once"
    # The command refuses the same with its option names and the file's.
    path = write_table(tmp_path / "in.csv", table)
    status, stderr = cli_error("simulate", "--steer-torque", "0.1", "--inputs", path)
    assert status == 2
    assert cli_message(stderr) == (
        f"--steer-torque and --inputs both give T_delta ({path} has a T_delta column): give each torque once"
    )
    for keyword in ("lean_torque", "steer_torque"):
        with pytest.raises(ValueError) as raised:
            whipple.simulate(**{keyword: 0.1}, inputs=lambda t, q, u: (0.0, 0.0, 0.0))
        assert str(raised.value) == f"{keyword} and a function as inputs: the function gives all three torques"


@pytest.mark.parametrize(
    "keywords",
    [{"duration": -1.0}, {"duration": 0.0}, {"output_step": 0.0}, {"rtol": 1.0}, {"rtol": 1e-16},
     {"atol": 0.0}, {"max_steps": 0}, {"lean": 2.0}, {"fall_limit": 2.0}, {"fall_limit": 0.0}],
    ids=lambda k: " ".join(f"{a}={b}" for a, b in k.items()),
)
def test_refused_options_give_the_command_message(cli_error, keywords):
    status, stderr = cli_error("simulate", *cli_args(keywords))
    assert status == 2
    message = cli_message(stderr)
    with pytest.raises(ValueError) as raised:
        whipple.simulate(**keywords)
    assert str(raised.value) == message


def test_unknown_integrator_is_a_value_error(cli_error):
    with pytest.raises(ValueError) as raised:
        whipple.simulate(integrator="rk4")
    assert str(raised.value) == "integrator: 'rk4' is not one of ida, erk"
    # The command refuses it in its option parser, with that parser's own words.
    status, stderr = cli_error("simulate", "--integrator", "rk4")
    assert status == 2
    assert "rk4" in stderr and "--integrator" in stderr


def test_non_finite_options_are_refused():
    # The command's parser refuses them (FLOAT:FINITE); the module's simulator checks each.
    for keyword in ("speed", "lean", "duration", "output_step"):
        with pytest.raises(ValueError):
            whipple.simulate(**{keyword: math.nan})


def test_wrong_argument_types_are_type_errors():
    with pytest.raises(TypeError):
        whipple.simulate(speed="4.6")
    with pytest.raises(TypeError):
        whipple.simulate("benchmark")
    with pytest.raises(TypeError):
        whipple.simulate(whipple.Bicycle(), 4.6)  # keywords only


def test_ctrl_c_stops_a_run_with_keyboard_interrupt():
    # 500 s of simulated time at 1 ms samples: 5 s of processor time here.
    assert_ctrl_c_interrupts("", "whipple.simulate(duration=500, output_step=0.001, integrator='ida')")


def test_simulations_run_with_the_gil_released():
    # Two runs in two threads and a third thread counting, each count stamped with its time.
    # A run that held the GIL would stop the counting thread for its whole length, so no count
    # would fall inside it; the middle half of each run's time is used so that the few
    # instructions around the call (where a thread switch may happen) do not count.
    stop = threading.Event()
    stamps = []

    def count():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)

    windows = []
    results = []

    def run():
        start = time.perf_counter()
        result = whipple.simulate(duration=300.0)  # about 1 s of processor time here
        windows.append((start, time.perf_counter()))
        results.append(result)

    counter = threading.Thread(target=count)
    counter.start()
    runs = [threading.Thread(target=run) for _ in range(2)]
    for thread in runs:
        thread.start()
    for thread in runs:
        thread.join(timeout=120)
    stop.set()
    counter.join(timeout=10)
    assert len(results) == 2
    assert all(result.status == "completed" for result in results)
    # Both runs are the same computation: equal bit for bit, even when run at once.
    for name in results[0].columns:
        assert same_bits(results[0][name], results[1][name]), name
    for start, end in windows:
        quarter = (end - start) / 4
        inside = [t for t in stamps if start + quarter < t < end - quarter]
        assert inside, f"no count in the middle of a run of {end - start:.3f} s"


@pytest.mark.parametrize("name", ["lean_torque", "steer_torque"])
@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_a_torque_that_is_not_finite_is_refused(name, value):
    # The command refuses it too ("--lean-torque: 'nan' is not a finite number").
    with pytest.raises(ValueError, match=name + ": .* is not a finite number"):
        whipple.simulate(duration=0.1, **{name: value})


@pytest.mark.parametrize("returned", [("0", "0", "0"), (1j, 0.0, 0.0), (True, False, True)])
def test_inputs_function_returning_no_real_numbers_is_a_type_error(returned):
    with pytest.raises(TypeError, match="expected numbers"):
        whipple.simulate(duration=0.1, inputs=lambda t, q, u: returned)
