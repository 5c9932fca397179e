# simulate() against the CLI's 'simulate' to the last bit (time series, --impacts, --summary,
# --intervals), its columns' shapes and dtypes, and bad arguments with the CLI's messages.
import csv

import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_rows, run_cli

SERIES = ["t", "gap", "velocity", "table", "ball"]


def cli_simulate(tmp_path, args):
    """The CLI's time series rows, impacts rows, summary line and intervals row for the arguments."""
    impacts = tmp_path / "impacts.csv"
    series = cli_rows(["simulate"] + args + ["--impacts", str(impacts)])
    with open(impacts) as f:
        impact_rows = list(csv.DictReader(f))
    out, err, status = run_cli(["simulate"] + args + ["--summary"])
    assert status == 0, err
    summary = dict(part.split("=") for part in out.split())
    intervals = cli_rows(["simulate"] + args + ["--intervals"])[0]
    return series, impact_rows, summary, intervals


def assert_agrees(s, series, impacts, summary, intervals):
    assert len(s.t) == len(series)
    for name in SERIES:
        column = getattr(s, name)
        assert column.dtype == np.float64 and column.shape == (len(series),)
        assert list(column) == [float(row[name]) for row in series], name
    assert len(s.impact_n) == len(impacts)
    assert list(s.impact_n) == [int(row["n"]) for row in impacts]
    assert list(s.impact_tau) == [float(row["tau"]) for row in impacts]
    assert list(s.impact_w) == [float(row["w"]) for row in impacts]
    assert list(s.impact_event) == [row["event"] for row in impacts]
    assert list(s.impact_detail) == [int(row["detail"]) for row in impacts]
    assert s.steps == int(summary["steps"]) and s.impacts == int(summary["impacts"])
    assert s.contact_phases == int(summary["contact_phases"])
    if "accumulations" in summary:
        assert s.accumulations == int(summary["accumulations"]) and s.last == summary["last"]
    else:
        assert s.accumulations is None and s.last is None
    assert len(s.event_times) == int(intervals["events"])
    assert len(s.intervals) == int(intervals["distinct_intervals"])
    assert " ".join(f"{d:.1f}x{c}" for d, c in s.intervals) == intervals["intervals"]


@pytest.mark.parametrize("zeno", ["resolve", "stall", "underflow"])
@pytest.mark.parametrize("start", [("0", "0", "0"), ("0.25", "0.3", "-0.5"), ("1.5", "0", "2")])
def test_event_agrees_with_the_cli_to_the_last_bit(tmp_path, zeno, start):
    t0, x0, v0 = start
    s = chatter.simulate("1.2", "0.8", "30", t0=t0, x0=x0, v0=v0, zeno=zeno, samples=700)
    args = ["--kappa", "1.2", "--r", "0.8", "--t-end", "30", "--t0", t0, "--x0", x0, "--v0", v0, "--zeno", zeno,
            "--samples", "700"]
    assert_agrees(s, *cli_simulate(tmp_path, args))


def test_floats_are_read_as_the_cli_reads_their_decimals(tmp_path):
    s = chatter.simulate(1.8, 0.8, 12.5, x0=0.1, v0=0.7, samples=300)
    args = ["--kappa", "1.8", "--r", "0.8", "--t-end", "12.5", "--x0", "0.1", "--v0", "0.7", "--samples", "300"]
    assert_agrees(s, *cli_simulate(tmp_path, args))


@pytest.mark.parametrize("h", ["1e-3", "2.5e-4"])
def test_moreau_agrees_with_the_cli_to_the_last_bit(tmp_path, h):
    s = chatter.simulate("1.2", "0.8", "8", method="moreau", h=h, x0="0.2", samples=500)
    args = ["--kappa", "1.2", "--r", "0.8", "--t-end", "8", "--method", "moreau", "--h", h, "--x0", "0.2",
            "--samples", "500"]
    assert_agrees(s, *cli_simulate(tmp_path, args))


def test_columns_shapes_and_dtypes():
    s = chatter.simulate(1.2, 0.8, 10, samples=100)
    assert s.t.shape == (101,) and s.t[0] == 0.0 and s.t[-1] == 10.0
    assert np.array_equal(s.ball, s.gap + s.table)
    assert s.impact_n.dtype == np.int64 and s.impact_detail.dtype == np.int64
    assert s.impact_event.dtype.kind == "U" and s.event_times.dtype == np.float64
    assert s.accumulations == len(s.event_times) > 0
    m = chatter.simulate(1.2, 0.8, 2, method="moreau", h=1e-3, samples=1)
    assert m.steps == 2000 and len(m.t) >= 2 and set(m.impact_event) <= {"impact", "contact"}


def test_odd_inputs_do_not_crash():
    # At rest below lift-off: one step (rest), no events, a series all at the table.
    s = chatter.simulate(0.5, 0.8, 3, samples=1)
    assert list(s.impact_event) == ["rest"] and s.last == "rest" and len(s.event_times) == 0
    assert s.intervals == [] and list(s.t) == [0.0, 3.0] and list(s.gap) == [0.0, 0.0]
    # A flight that ends after t_end.
    s = chatter.simulate(1.2, 0.8, 0.01, x0=5, samples=4)
    assert s.impacts == 0 and len(s.impact_n) == 0 and len(s.t) == 5
    # The largest start gap.
    assert len(chatter.simulate(1.2, 0.8, 1, x0=1e12, samples=2).t) == 3


def python_message(cli_message):
    return cli_message.replace("t-end", "t_end")


@pytest.mark.parametrize("option,value", [
    ("kappa", "nan"), ("kappa", "inf"), ("kappa", "-1"), ("r", "1.5"), ("r", "0"), ("r", "1"), ("r", "nan"),
    ("t_end", "0"), ("t_end", "-1"), ("t_end", "nan"), ("t_end", "inf"), ("t_end", "abc"), ("x0", "-1"),
    ("x0", "-1e-300"), ("x0", "2e12"), ("v0", "2e6"), ("v0", "nan"), ("t0", "inf"), ("zeno", "foo"), ("method", "foo"),
    ("samples", "0"), ("samples", "100000001"),
])
def test_bad_arguments_say_what_the_cli_says(option, value):
    given = {"kappa": "1.2", "r": "0.8", "t_end": "5"}
    given[option] = int(value) if option == "samples" else value
    args = ["simulate"]
    for name, v in given.items():
        args += ["--" + name.replace("_", "-"), str(v)]
    expected = python_message(cli_error(args))
    kappa, r, t_end = given.pop("kappa"), given.pop("r"), given.pop("t_end")
    with pytest.raises(ValueError) as e:
        chatter.simulate(kappa, r, t_end, **given)
    assert str(e.value) == expected


def test_bad_moreau_arguments_say_what_the_cli_says():
    base = ["simulate", "--kappa", "1.2", "--r", "0.8", "--method", "moreau"]
    expected = python_message(cli_error(base + ["--t-end", "5", "--h", "0"]))
    assert str(pytest.raises(ValueError, chatter.simulate, 1.2, 0.8, 5, method="moreau", h="0").value) == expected
    expected = python_message(cli_error(base + ["--t-end", "1e8", "--h", "1e-4"]))
    assert str(pytest.raises(ValueError, chatter.simulate, 1.2, 0.8, "1e8", method="moreau").value) == expected


def test_float_values_and_options_of_the_other_method():
    with pytest.raises(ValueError, match=r"^t_end: 'nan' is not a finite decimal number"):
        chatter.simulate(1.2, 0.8, float("nan"))
    with pytest.raises(ValueError, match=r"^t_end '0.0': must be > 0$"):
        chatter.simulate(1.2, 0.8, 0.0)
    with pytest.raises(ValueError, match=r"^r '1.5': r must be finite and lie in \(0, 1\)$"):
        chatter.simulate(1.2, 1.5, 1.0)
    with pytest.raises(ValueError, match=r"^x0 '-1e-300': the initial gap"):
        chatter.simulate(1.2, 0.8, 1.0, x0=-1e-300)
    with pytest.raises(ValueError, match="method='event' only"):
        chatter.simulate(1.2, 0.8, 1.0, method="moreau", zeno="stall")
    with pytest.raises(ValueError, match="belongs to method='moreau'"):
        chatter.simulate(1.2, 0.8, 1.0, h=1e-3)
    # Given at all, as the CLI's --h and --zeno: also at their defaults.
    with pytest.raises(ValueError, match="^h: the time step belongs to method='moreau'"):
        chatter.simulate(1.2, 0.8, 1.0, h=1e-4)
    with pytest.raises(ValueError, match="^zeno: accumulation points are resolved by method='event' only$"):
        chatter.simulate(1.2, 0.8, 1.0, method="moreau", zeno="resolve")
    assert chatter.simulate(1.2, 0.8, 1.0, method="moreau").steps == 10000  # h = 1e-4
    with pytest.raises(ValueError, match="not a number or a decimal string"):
        chatter.simulate(1.2, 0.8, None)
    with pytest.raises(ValueError, match=r"^samples: '1.5' is not a whole number"):
        chatter.simulate(1.2, 0.8, 1.0, samples=1.5)


def test_help_explains_the_columns():
    doc = chatter.simulate.__doc__
    for word in ["t (periods)", "gap", "velocity", "table", "ball = gap + table", "impact_detail", "intervals"]:
        assert word in doc


def test_si_units_agree_with_the_cli_to_the_last_bit(tmp_path):
    s = chatter.simulate("1.2", "0.8", "5", g="9.81", omega="62.8", samples=300)
    rows = cli_rows(["simulate", "--kappa", "1.2", "--r", "0.8", "--t-end", "5", "--g", "9.81", "--omega", "62.8",
                     "--samples", "300"])
    for name in SERIES + ["t_s", "gap_m", "velocity_m_s", "table_m", "ball_m"]:
        column = getattr(s, name)
        assert column.dtype == np.float64 and column.shape == (len(rows),)
        assert list(column) == [float(row[name]) for row in rows], name
    plain = chatter.simulate("1.2", "0.8", "5", samples=300)
    assert plain.t_s is None and plain.ball_m is None


def test_kappa_from_the_amplitude_agrees_with_the_cli(tmp_path):
    args = ["--amplitude", "0.003", "--g", "9.81", "--omega", "62.8", "--r", "0.8", "--t-end", "5"]
    series, impacts, summary, intervals = cli_simulate(tmp_path, args)
    s = chatter.simulate(r="0.8", t_end="5", amplitude="0.003", g="9.81", omega="62.8")
    assert_agrees(s, series, impacts, summary, intervals)
    assert list(s.ball_m) == [float(row["ball_m"]) for row in series]
    assert chatter.simulate(None, 0.8, 5, amplitude=0.003, g=9.81, omega=62.8).impacts == s.impacts


@pytest.mark.parametrize("kappa,given", [
    ("1.2", {"g": "9.81"}), ("1.2", {"omega": "62.8"}), ("1.2", {"g": "0", "omega": "1"}),
    ("1.2", {"g": "9.81", "omega": "-1"}), ("1.2", {"g": "nan", "omega": "1"}), (None, {"amplitude": "0.003"}),
    (None, {"amplitude": "0.003", "g": "9.81"}), (None, {"amplitude": "-1", "g": "9.81", "omega": "62.8"}),
    ("1.2", {"amplitude": "0.003", "g": "9.81", "omega": "62.8"}), (None, {}),
])
def test_bad_units_say_what_the_cli_says(kappa, given):
    args = ["simulate", "--r", "0.8", "--t-end", "5"] + (["--kappa", kappa] if kappa else [])
    for name, v in given.items():
        args += ["--" + name, v]
    expected = cli_error(args)
    with pytest.raises(ValueError) as e:
        chatter.simulate(kappa, "0.8", "5", **given)
    assert str(e.value) == expected
