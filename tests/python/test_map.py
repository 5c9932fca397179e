# ImpactMap against the CLI's 'map' to the last bit, and its arrays' shapes and dtypes.
import numpy as np
import pytest

import chatter
from conftest import cli_rows, number

STATES = [("0", "1"), ("0.3", "0.05"), ("0.7", "0"), ("12.25", "3.5"), ("0.62", "0.001")]


@pytest.mark.parametrize("precision", ["double", "long-double", "quad", "mpfr50"])
@pytest.mark.parametrize("inverse", [False, True])
def test_agrees_with_the_cli_to_the_last_bit(precision, inverse):
    P = chatter.ImpactMap("1.8", "0.8", precision=precision)
    text = "".join(f"{t},{w}\n" for t, w in STATES)
    args = ["map", "--kappa", "1.8", "--r", "0.8", "--precision", precision] + (["--inverse"] if inverse else [])
    rows = cli_rows(args, text)
    assert len(rows) == len(STATES)
    name = "prev" if inverse else "next"
    for (t, w), row in zip(STATES, rows):
        s = (P.backward if inverse else P.forward)(t, w)
        assert s.tau == number(row[f"tau_{name}"], precision)
        assert s.w == number(row[f"w_{name}"], precision)
        assert s.event == row["event"]


def test_scalars_in_scalars_out():
    s = chatter.ImpactMap(1.8, 0.8).forward(0.0, 1.0)
    assert isinstance(s.tau, float) and isinstance(s.w, float) and isinstance(s.flight_time, float)
    assert s.event == "flight"
    assert s.flight_time > 0


def test_arrays_broadcast_with_float64_columns():
    P = chatter.ImpactMap(1.8, 0.8)
    tau = np.linspace(0, 1, 5)
    w = np.array([[0.5], [1.0], [2.0]])
    s = P.forward(tau, w)
    for column in (s.tau, s.w, s.flight_time):
        assert column.shape == (3, 5) and column.dtype == np.float64
    assert s.event.shape == (3, 5) and s.event.dtype.kind == "U"
    for i in range(3):
        for j in range(5):
            one = P.forward(float(tau[j]), float(w[i, 0]))
            assert (s.tau[i, j], s.w[i, j], s.flight_time[i, j], s.event[i, j]) == (
                one.tau, one.w, one.flight_time, one.event)


def test_a_non_contiguous_array_gives_what_its_copy_gives():
    P = chatter.ImpactMap(1.8, 0.8)
    tau = np.linspace(0, 3, 40)[::3]
    w = np.linspace(0.1, 2, 40)[::3]
    assert not tau.flags["C_CONTIGUOUS"] or tau.strides[0] != 8
    a, b = P.forward(tau, w), P.forward(tau.copy(), w.copy())
    assert np.array_equal(a.tau, b.tau) and np.array_equal(a.w, b.w)


def test_empty_arrays_give_empty_columns():
    s = chatter.ImpactMap(1.8, 0.8).forward(np.zeros(0), np.zeros(0))
    assert s.tau.shape == (0,) and s.event.shape == (0,)


def test_beyond_double_the_columns_are_mpf_at_the_precisions_bits():
    import mpmath
    P = chatter.ImpactMap("1.8", "0.8", precision="quad")
    s = P.forward(["0", "0.3"], [1, "0.05"])
    assert s.tau.dtype == object and all(isinstance(x, mpmath.mpf) for x in s.tau)
    # More digits than double holds: not a float in disguise.
    assert mpmath.mpf(float(s.tau[0])) != s.tau[0]


def test_backward_undoes_forward():
    P = chatter.ImpactMap(1.8, 0.8)
    s = P.forward(0.3, 0.7)
    back = P.backward(s.tau, s.w)
    assert back.tau == pytest.approx(0.3, abs=1e-12) and back.w == pytest.approx(0.7, abs=1e-12)


def test_phases_and_parameters():
    P = chatter.ImpactMap(1.8, 0.8)
    assert 0.5 < P.tau_d < 0.75 < P.tau_a < 1
    assert P.kappa == 1.8 and P.r == 0.8 and P.precision == "double"
    assert chatter.ImpactMap(0.5, 0.8).tau_d is None
