# lambda_map() against the CLI's 'lambda' to the last bit.
import numpy as np
import pytest

import chatter
from conftest import cli_rows


def test_the_fixed_point_and_the_parabola_agree_with_the_cli():
    row = cli_rows(["lambda", "--r", "0.8", "--kappa", "1.4"])[0]
    t = chatter.lambda_map(0.8, kappa=1.4)
    for name in ["r", "lambda_inf", "theta_inf", "kappa", "tau_d", "coefficient"]:
        assert getattr(t, name) == float(row[name]), name


def test_the_table_agrees_with_the_cli():
    rows = cli_rows(["lambda", "--r", "0.8", "--table", "7"])
    lam = np.array([float(r["lambda"]) for r in rows])
    t = chatter.lambda_map(0.8, lam=lam)
    assert t.f.shape == (7,) and t.f.dtype == np.float64
    assert list(t.f) == [float(r["f"]) for r in rows]
    assert list(t.theta) == [float(r["theta"]) for r in rows]
    assert chatter.lambda_map(0.8).lam is None


def test_the_fixed_point_is_one():
    t = chatter.lambda_map(0.8, lam=chatter.lambda_map(0.8).lambda_inf)
    assert t.f == pytest.approx(t.lam, rel=1e-14)


def test_bad_arguments():
    with pytest.raises(ValueError, match=r"^lam\[1\] '0.7': lambda must lie in \(0, 2/3\)$"):
        chatter.lambda_map(0.8, lam=[0.1, 0.7])
    with pytest.raises(ValueError, match="kappa '0.9': the invariant parabola needs kappa > 1"):
        chatter.lambda_map(0.8, kappa=0.9)
    with pytest.raises(ValueError, match="r must be finite"):
        chatter.lambda_map(1.0)
