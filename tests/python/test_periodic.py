# periodic() against the CLI's 'periodic' to the last bit: the bifurcation values, both branches of
# the period-1 orbits with their multipliers, Newton's periodic orbits; bad arguments.
import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_rows


def test_bifurcation_values_agree_with_the_cli():
    t = chatter.periodic("0.8", n_max=7)
    rows = cli_rows(["periodic", "--r", "0.8", "--n-max", "7"])
    assert t.n.dtype == np.int64 and list(t.n) == list(range(1, 8))
    for name in ["kappa_sn", "kappa_pd", "w"]:
        column = getattr(t, name)
        assert column.dtype == np.float64 and column.shape == (7,)
        assert list(column) == [float(row[name]) for row in rows], name
    assert len(chatter.periodic(0.8).n) == 5  # the CLI's default n_max


@pytest.mark.parametrize("kappa", ["0.5", "2.5", "6"])
def test_period_one_orbits_agree_with_the_cli(kappa):
    p = chatter.periodic("0.8", kappa, n_max=4)
    rows = cli_rows(["periodic", "--r", "0.8", "--kappa", kappa, "--n-max", "4"])
    assert len(p.n) == len(rows)
    assert list(p.n) == [int(row["n"]) for row in rows]
    assert list(p.branch) == [row["branch"] for row in rows]
    assert list(p.tau) == [float(row["tau"]) for row in rows]
    assert list(p.w) == [float(row["w"]) for row in rows]
    assert list(p.genuine) == [row["genuine"] == "1" for row in rows]
    assert p.mu1.dtype == np.complex128 and p.stable.dtype == np.bool_
    for i, row in enumerate(rows):
        if row["genuine"] == "1":
            assert p.stable[i] == (row["stable"] == "1")
            assert p.mu1[i] == complex(float(row["mu1_re"]), float(row["mu1_im"]))
            assert p.mu2[i] == complex(float(row["mu2_re"]), float(row["mu2_im"]))
        else:
            assert not p.stable[i] and np.isnan(p.mu1[i].real) and np.isnan(p.mu2[i].imag)


def test_newton_orbit_agrees_with_the_cli():
    row = cli_rows(["periodic", "--r", "0.8", "--kappa", "2.5", "--orbit", "1:1", "--from", "0.72,0.88"])[0]
    o = chatter.periodic("0.8", "2.5", orbit=(1, 1), start=("0.72", "0.88"))
    assert (o.tau, o.w) == (float(row["tau"]), float(row["w"]))
    assert (o.impacts, o.periods, o.iterations) == (1, 1, int(row["iterations"]))
    assert o.mu1 == complex(float(row["mu1_re"]), float(row["mu1_im"]))
    assert o.mu2 == complex(float(row["mu2_re"]), float(row["mu2_im"]))
    assert o.residual == float(row["residual"])
    assert chatter.periodic(0.8, 2.5, orbit=[1, 1], start=[0.72, 0.88]).tau == o.tau  # floats are exact


@pytest.mark.parametrize("args,kwargs", [
    (["--r", "1.5"], dict(r="1.5")),
    (["--r", "nan"], dict(r="nan")),
    (["--r", "0.8", "--kappa", "-1"], dict(r="0.8", kappa="-1")),
    (["--r", "0.8", "--kappa", "2.5", "--orbit", "0:1", "--from", "0.6,2.2"],
     dict(r="0.8", kappa="2.5", orbit=(0, 1), start=("0.6", "2.2"))),
    (["--r", "0.8", "--kappa", "2.5", "--orbit", "1:-1", "--from", "0.6,2.2"],
     dict(r="0.8", kappa="2.5", orbit=(1, -1), start=("0.6", "2.2"))),
    (["--r", "0.8", "--kappa", "2.5", "--orbit", "1:1", "--from", "0.6,-2"],
     dict(r="0.8", kappa="2.5", orbit=(1, 1), start=("0.6", "-2"))),
    (["--r", "0.8", "--kappa", "2.5", "--orbit", "1:1", "--from", "0.55,0.9"],
     dict(r="0.8", kappa="2.5", orbit=(1, 1), start=("0.55", "0.9"))),
])
def test_bad_arguments_say_what_the_cli_says(args, kwargs):
    expected = cli_error(["periodic"] + args).replace("from '", "start '")
    with pytest.raises(ValueError) as e:
        chatter.periodic(**kwargs)
    if "Newton" in expected:  # the arguments as each front end writes them, then the same reason
        assert str(e.value).startswith("orbit (1, 1), start ('0.55', '0.9'): ")
        assert str(e.value).split(": ", 1)[1] == expected.split(": ", 1)[1]
    else:
        assert str(e.value) == expected


def test_arguments_that_do_not_go_together():
    with pytest.raises(ValueError, match="^orbit needs kappa and start$"):
        chatter.periodic(0.8, 2.5, orbit=(1, 1))
    with pytest.raises(ValueError, match="^orbit needs kappa and start$"):
        chatter.periodic(0.8, start=(0.6, 2.2), orbit=(1, 1))
    with pytest.raises(ValueError, match="^n_max goes with the tables"):
        chatter.periodic(0.8, 2.5, orbit=(1, 1), start=(0.6, 2.2), n_max=3)
    with pytest.raises(ValueError, match="^n_max: '0' is not a whole number from 1 to 1000$"):
        chatter.periodic(0.8, n_max=0)
    with pytest.raises(ValueError, match="expected two values"):
        chatter.periodic(0.8, 2.5, orbit=(1, 1, 1), start=(0.6, 2.2))
    with pytest.raises(ValueError, match="expected two values"):
        chatter.periodic(0.8, 2.5, orbit="1:1", start=(0.6, 2.2))
    with pytest.raises(ValueError, match=r"^orbit \(1, 1\), start \(0.6, 1e\+300\): "):
        chatter.periodic(0.8, 2.5, orbit=(1, 1), start=(0.6, 1e300))
