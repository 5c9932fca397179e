# manifold() and discontinuity() against the CLI's 'manifold' and 'discontinuity' to the last bit
# (the tracked points, branches and crossings), in double and beyond; bad view and tracking keywords
# with the CLI's messages.
import csv

import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_options, cli_rows, number, run_cli

CURVE = ["branch", "tau", "phase", "w"]


def assert_columns(result, rows, names, precision="double"):
    for name in names:
        column = getattr(result, name)
        assert column.shape == (len(rows),), name
        if name in ("branch", "level", "k"):
            assert column.dtype == np.int64
            assert list(column) == [int(row[name]) for row in rows], name
        else:
            assert list(column) == [number(row[name], precision) for row in rows], name


@pytest.mark.parametrize("precision", ["double", "quad"])
def test_manifold_agrees_with_the_cli(precision):
    args = ["manifold", "--kappa", "1.4", "--r", "0.8", "--levels", "8", "--step", "1e-2", "--precision", precision]
    rows = cli_rows(args)
    m = chatter.manifold("1.4", "0.8", levels=8, step="1e-2", precision=precision)
    assert len(rows) > 100
    assert_columns(m, rows, CURVE + ["sigma", "level"], precision)
    assert m.branches == len(set(m.branch)) and not m.truncated
    _, err, _ = run_cli(args)
    assert f"{m.branches} branches, {len(rows)} points, {m.jumps} discontinuities, {m.evaluations} evaluations" in err


def test_manifold_view_keywords_agree_with_the_cli():
    args = ["manifold", "--kappa", "1.8", "--r", "0.8", "--levels", "6", "--w-max", "0.6", "--w-min", "0.1",
            "--phase-span", "0.5", "--seed-distance", "1e-2", "--step", "5e-3"]
    m = chatter.manifold(1.8, 0.8, levels=6, w_max=0.6, w_min=0.1, phase_span=0.5, seed_distance="1e-2", step=5e-3)
    assert_columns(m, cli_rows(args), CURVE + ["sigma", "level"])


def test_discontinuity_sets_and_crossings_agree_with_the_cli(tmp_path):
    crossings = tmp_path / "h.csv"
    args = ["discontinuity", "--kappa", "1.4", "--r", "0.8", "--k", "3", "--manifold-levels", "4", "--step", "1e-2",
            "--crossings", str(crossings)]
    rows = cli_rows(args)
    for threads in (1, 2):
        d = chatter.discontinuity("1.4", "0.8", k=3, manifold_levels=4, step="1e-2", crossings=True, threads=threads)
        assert list(d.set) == [row["set"] for row in rows]
        assert_columns(d, rows, CURVE + ["k", "s"])
        with open(crossings) as f:
            h = list(csv.DictReader(f))
        assert len(d.crossings.b_k) == len(h) > 0
        assert list(d.crossings.b_k) == [int(row["b_k"]) for row in h]
        assert list(d.crossings.f_k) == [int(row["f_k"]) for row in h]
        for name in ["phase", "w", "s_b", "s_f"]:
            assert list(getattr(d.crossings, name)) == [float(row[name]) for row in h], name
    assert set(d.set) == {"B", "F", "W"} and d.points == len(rows)


def test_discontinuity_one_family_beyond_double():
    rows = cli_rows(["discontinuity", "--kappa", "1.4", "--r", "0.8", "--k", "2", "--sets", "B", "--step", "1e-2",
                     "--precision", "long-double"])
    d = chatter.discontinuity("1.4", "0.8", k=2, sets="B", step="1e-2", precision="long-double")
    assert set(d.set) == {"B"} and d.crossings is None
    assert_columns(d, rows, CURVE + ["k", "s"], "long-double")


@pytest.mark.parametrize("given", [
    {"w_max": "0"}, {"w_max": "nan"}, {"w_max": "-1"}, {"step": "1"}, {"step": "1e-7"}, {"w_min": "2"},
    {"w_min": "-0.1"}, {"phase_span": "0"}, {"phase_span": "1.5"}, {"kappa": "1"}, {"kappa": "nan"}, {"r": "1"},
    {"seed_distance": "0.5"}, {"seed_distance": "1e-200"}, {"seed_distance": "1e-3000", "precision": "quad"},
    {"precision": "mpfr:30"}, {"precision": "auto"},
])
def test_bad_manifold_arguments_say_what_the_cli_says(given):
    keywords = {"kappa": "1.4", "r": "0.8", "levels": 3, **given}
    expected = cli_error(["manifold"] + cli_options(keywords))
    with pytest.raises(ValueError) as e:
        chatter.manifold(**keywords)
    assert str(e.value) == expected


@pytest.mark.parametrize("given", [
    {"kappa": "0.9"}, {"step": "0.5"}, {"sets": "X"}, {"sets": "B", "k_f": 2}, {"w_min": "0.5"},
    {"precision": "auto"},
])
def test_bad_discontinuity_arguments_say_what_the_cli_says(given):
    keywords = {"kappa": "1.4", "r": "0.8", "k": 2, **given}
    expected = cli_error(["discontinuity"] + cli_options(keywords))
    with pytest.raises(ValueError) as e:
        chatter.discontinuity(**keywords)
    assert str(e.value) == expected


def test_counts_out_of_range():
    with pytest.raises(ValueError, match="^levels: '0' is not a whole number from 1 to 400$"):
        chatter.manifold(1.4, 0.8, levels=0)
    with pytest.raises(ValueError, match="^manifold_levels: '401' is not a whole number from 0 to 400$"):
        chatter.discontinuity(1.4, 0.8, manifold_levels=401)


def test_odd_keywords_do_not_crash():
    with pytest.raises(ValueError, match="^crossings: '1' is not a bool$"):
        chatter.discontinuity(1.4, 0.8, crossings=1)
    with pytest.raises(ValueError, match="^w_max: 'None' is not a finite decimal number"):
        chatter.manifold(1.4, 0.8, w_max=None)
    with pytest.raises(ValueError, match="^k: '61' is not a whole number from 1 to 60$"):
        chatter.discontinuity(1.4, 0.8, k=61)
