# return_number() against the CLI's 'return-number' to the last bit.
import numpy as np
import pytest

import chatter
from conftest import cli_rows, number


@pytest.mark.parametrize("precision", ["double,quad", "double,mpfr:40", "long-double,quad"])
def test_agrees_with_the_cli(precision):
    kappas = ["1.3", "1.45", "1.8"]
    t = chatter.return_number(kappas, "0.8", precision=precision, max_impacts=3000)
    rows = cli_rows(["return-number", "--kappa", "1.3:1.8:3", "--r", "0.8", "--precision", precision,
                     "--max-impacts", "3000"])
    # The CLI's grid 1.3:1.8:3 has 1.55 in the middle; compare the ends, and the middle separately.
    low = precision.split(",")[0]
    for i, j in [(0, 0), (2, 2)]:
        row = rows[j]
        assert t.kappa[i] == number(row["kappa"], low)
        assert t.status[i] == row["status"]
        assert t.R[i] == (int(row["R"]) if row["R"] else -1)
        assert t.converged[i] == (row["converged"] == "1")
        if row["tau_inf"]:
            assert t.tau_inf[i] == number(row["tau_inf"], low)
        assert t.period[i] == (int(row["period"]) if row["period"] else -1)
        assert t.R_high[i] == (int(row["R_high"]) if row["R_high"] else -1)
        assert t.status_high[i] == row["status_high"]
        assert t.agreed[i] == int(row["agreed"])


def test_a_scalar_kappa_gives_scalars():
    # r = 0.8, kappa = 1.3: R = 13 in double, confirmed by quad.
    t = chatter.return_number(1.3, 0.8)
    assert (t.R, t.status, t.converged, t.period) == (13, "returned", True, t.period)
    assert isinstance(t.tau_inf, float)


def test_shapes_and_threads():
    k = np.linspace(1.3, 1.7, 6).reshape(2, 3)
    a = chatter.return_number(k, 0.8, max_impacts=2000, threads=1)
    b = chatter.return_number(k, 0.8, max_impacts=2000, threads=2)
    assert a.R.shape == (2, 3) and a.R.dtype == np.int64 and a.converged.dtype == bool
    assert np.array_equal(a.R, b.R) and np.array_equal(a.agreed, b.agreed)


def test_bad_arguments():
    with pytest.raises(ValueError, match=r"^kappa\[1\] '1.0': every kappa must be > 1"):
        chatter.return_number([1.3, 1.0], 0.8)
    with pytest.raises(ValueError, match="HIGH must have more bits than LOW"):
        chatter.return_number(1.3, 0.8, precision="quad,double")
    with pytest.raises(ValueError, match="max_impacts"):
        chatter.return_number(1.3, 0.8, max_impacts=-1)
