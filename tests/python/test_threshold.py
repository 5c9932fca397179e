# kappa_hat() against the CLI's 'threshold'.
import numpy as np
import pytest

import chatter
from conftest import cli_rows, number


@pytest.mark.parametrize("precision", ["double", "quad", "mpfr:40"])
def test_agrees_with_the_cli(precision):
    t = chatter.kappa_hat("0.8", precision=precision)
    row = cli_rows(["threshold", "--r", "0.8", "--precision", precision])[0]
    bits_name = "mpfr50" if precision.startswith("mpfr") else precision
    assert t.kappa_hat == row["kappa_hat"]
    assert t.digits == int(row["digits"])
    assert t.evaluations == int(row["evaluations"])
    if precision != "mpfr:40":
        assert t.below == number(row["below"], bits_name) and t.above == number(row["above"], bits_name)
    assert row["kappa_hat"].startswith("1.2234689941404")


def test_an_array_of_r_gives_arrays_of_its_shape():
    t = chatter.kappa_hat(np.array([0.5, 0.8, 0.95]), digits=10)
    assert t.kappa_hat.shape == (3,) and t.below.dtype == np.float64 and t.digits.dtype == np.int64
    for i, r in enumerate([0.5, 0.8, 0.95]):
        one = chatter.kappa_hat(r, digits=10)
        assert (t.below[i], t.above[i], t.kappa_hat[i]) == (one.below, one.above, one.kappa_hat)
    assert list(t.below) == sorted(t.below, reverse=True)  # kappa_hat falls as r grows


def test_the_digits_a_precision_supports():
    with pytest.raises(ValueError, match="digits 30: double supports about 13 significant digits here"):
        chatter.kappa_hat(0.8, digits=30)
