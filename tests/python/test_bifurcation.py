# bifurcation() against the CLI's 'bifurcation' to the last bit, kappa as a grid, a tuple or any
# values, its arrays' shapes and dtypes, and bad arguments with the CLI's messages.
import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_rows


def cli_diagram(grid, *options):
    return cli_rows(["bifurcation", "--kappa", grid, "--r", "0.8"] + list(options))


@pytest.mark.parametrize("zeno", ["resolve", "stall", "underflow"])
def test_agrees_with_the_cli_to_the_last_bit(zeno):
    d = chatter.bifurcation("0.3:2.2:9", "0.8", transient=300, record=4, initial_conditions=3, zeno=zeno, seed=7)
    rows = cli_diagram("0.3:2.2:9", "--transient", "300", "--record", "4", "--ics", "3", "--zeno", zeno, "--seed", "7")
    assert d.flight_time.shape == (9, 3, 4) and len(rows) == 9 * 3 * 4
    for row in rows:
        k, ic, n = int(rows.index(row) // 12), int(row["ic"]), int(row["n"]) - 1
        assert d.kappa[k] == float(row["kappa"])
        assert d.flight_time[k, ic, n] == float(row["flight_time"]), row
        assert d.phase[k, ic, n] == float(row["phase"]), row
        assert d.w[k, ic, n] == float(row["w"]), row
        assert d.event[k, ic, n] == row["event"], row


def test_defaults_are_the_cli_defaults():
    d = chatter.bifurcation("1:2:3", 0.8, threads=2)
    rows = cli_diagram("1:2:3")
    assert d.flight_time.shape == (3, 10, 10)
    assert list(d.flight_time.ravel()) == [float(row["flight_time"]) for row in rows]
    assert list(d.event.ravel()) == [row["event"] for row in rows]


def test_a_tuple_and_the_same_values_give_the_grid_s_diagram():
    grid = chatter.bifurcation("0.3:2.2:11", 0.8, transient=100, record=3, initial_conditions=2)
    as_tuple = chatter.bifurcation((0.3, 2.2, 11), 0.8, transient=100, record=3, initial_conditions=2)
    as_values = chatter.bifurcation(grid.kappa, 0.8, transient=100, record=3, initial_conditions=2)
    as_list = chatter.bifurcation(list(grid.kappa[::-1]), 0.8, transient=100, record=3, initial_conditions=2)
    for other in (as_tuple, as_values):
        assert np.array_equal(other.kappa, grid.kappa)
        for name in ("flight_time", "phase", "w", "event"):
            assert np.array_equal(getattr(other, name), getattr(grid, name)), name
    assert np.array_equal(as_list.flight_time, grid.flight_time[::-1])


def test_the_result_does_not_depend_on_the_threads():
    one = chatter.bifurcation("0.5:2:13", 0.8, transient=200, record=5, initial_conditions=4, threads=1)
    two = chatter.bifurcation("0.5:2:13", 0.8, transient=200, record=5, initial_conditions=4, threads=2)
    assert np.array_equal(one.flight_time, two.flight_time) and np.array_equal(one.w, two.w)


def test_shapes_dtypes_and_starts():
    d = chatter.bifurcation(1.8, 0.8, transient=10, record=2, initial_conditions=5, w0_max=2.0)
    assert d.kappa.shape == (1,) and d.kappa[0] == 1.8
    for a in (d.flight_time, d.phase, d.w):
        assert a.shape == (1, 5, 2) and a.dtype == np.float64
    assert d.event.shape == (1, 5, 2) and d.event.dtype.kind == "U"
    assert d.tau0.shape == d.w0.shape == (5,)
    assert np.all((0 <= d.tau0) & (d.tau0 < 1)) and np.all((0 <= d.w0) & (d.w0 < 2))
    assert np.all((0 <= d.phase) & (d.phase < 1))


def test_empty_and_odd_inputs_do_not_crash():
    d = chatter.bifurcation([], 0.8, record=3, initial_conditions=2)
    assert d.flight_time.shape == (0, 2, 3) and d.kappa.shape == (0,) and d.event.shape == (0, 2, 3)
    assert chatter.bifurcation(np.array([0.0, 0.5]), 0.8, transient=0, record=1, initial_conditions=1).w.shape == (
        2, 1, 1)
    # Resting orbits (kappa < 1) repeat their last state with flight time 0.
    rest = chatter.bifurcation([0.5], 0.8, transient=1000, record=3, initial_conditions=2)
    assert np.all(rest.flight_time == 0) and set(rest.event.ravel()) == {"rest"}
    # stall: orbits stuck at their first accumulation point repeat it with flight time 0.
    stall = chatter.bifurcation("0.3:2.2:20", 0.8, transient=2000, record=2, initial_conditions=3, zeno="stall")
    stuck = stall.event == "stuck"
    assert stuck.any() and np.all(stall.flight_time[stuck] == 0)


@pytest.mark.parametrize("grid,options", [
    ("1", []), ("nan:1:3", []), ("1:0:3", []), ("-1:0:3", []), ("0:inf:3", []), ("0:1:0", []), ("0:1", []),
    ("0:1:3", ["--r", "1.5"]), ("0:1:3", ["--r", "nan"]), ("0:1:3", ["--record", "0"]),
    ("0:1:3", ["--ics", "0"]), ("0:1:3", ["--transient", "-1"]), ("0:1:3", ["--zeno", "foo"]),
    ("0:1:3", ["--seed", "-1"]), ("0:1:3", ["--threads", "2000"]),
    ("0:1:100000", ["--ics", "100", "--record", "100"]),
    ("0:1:1000", ["--ics", "1000", "--transient", "1000000000", "--record", "1"]),
])
def test_bad_arguments_say_what_the_cli_says(grid, options):
    args = ["bifurcation", "--kappa", grid] + (options if "--r" in options else ["--r", "0.8"] + options)
    expected = cli_error(args).replace("ics:", "initial_conditions:")
    keywords = {"r": "0.8"}
    for name, value in zip(options[::2], options[1::2]):
        key = {"--ics": "initial_conditions"}.get(name, name[2:])
        keywords[key] = value if key in ("r", "zeno") else int(value)
    with pytest.raises(ValueError) as e:
        chatter.bifurcation(grid, **keywords)
    assert str(e.value) == expected


def test_bad_values_and_lists():
    with pytest.raises(ValueError, match=r"^kappa\[1\] '-1.0': kappa must be finite and >= 0$"):
        chatter.bifurcation([1.0, -1.0], 0.8)
    with pytest.raises(ValueError, match=r"^kappa\[0\] 'nan'"):
        chatter.bifurcation(np.array([np.nan]), 0.8)
    with pytest.raises(ValueError, match=r"^kappa: 'inf' is not a finite decimal number"):
        chatter.bifurcation(float("inf"), 0.8)
    with pytest.raises(ValueError, match=r"^kappa: a tuple is a grid \(A, B, N\)"):
        chatter.bifurcation((1.0, 2.0), 0.8)
    with pytest.raises(ValueError, match=r"^kappa\[2\]: '0' is not a whole number"):
        chatter.bifurcation((1.0, 2.0, 0), 0.8)
    with pytest.raises(ValueError, match=r"^kappa: '2:1:3': the range must run upwards"):
        chatter.bifurcation((2, 1, 3), 0.8)
    with pytest.raises(ValueError, match=r"^w0_max '0.0': must be > 0$"):
        chatter.bifurcation("1:2:3", 0.8, w0_max=0.0)
    with pytest.raises(ValueError, match=r"^threads: '-1' is not a whole number from 0 to 1024$"):
        chatter.bifurcation("1:2:3", 0.8, threads=-1)
    with pytest.raises(ValueError, match="not a number or a decimal string"):
        chatter.bifurcation([None], 0.8)


def test_help_explains_the_arrays():
    doc = chatter.bifurcation.__doc__
    for word in ["'A:B:N'", "(A, B, N)", "[kappa][ic][n]", "flight_time", "phase (tau mod 1", "event"]:
        assert word in doc
