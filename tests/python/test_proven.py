# precision='auto': orbit(), return_number() and kappa_hat() proven on balls, against the CLI's
# --precision auto to the last character (its decimal strings are the module's).
import decimal

import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_rows, run_cli

ORBIT_COLUMNS = ["tau", "tau_radius", "w", "w_radius", "flight_time", "flight_time_radius", "event"]


def orbit_args(kappa, r, tau, w, n, *extra):
    return ["orbit", "--kappa", kappa, "--r", r, "--tau", tau, "--w", w, "-n", str(n), "--precision", "auto", *extra]


def summary(args):
    """The CLI's --summary line as a dict, and its standard error."""
    out, err, status = run_cli(args + ["--summary"])
    assert status == 0, err
    return dict(field.split("=", 1) for field in out.split()), err


def assert_orbit_is_the_cli(o, args):
    rows = cli_rows(args)
    assert len(o) == len(rows) == o.steps + 1
    for i, row in enumerate(rows):
        for column in ORBIT_COLUMNS:
            assert getattr(o, column)[i] == row[column], (i, column)
        assert o.tail_impacts[i] == int(row["tail_impacts"]), i
    line, err = summary(args)
    assert (o.steps, o.last, o.digits, o.proven) == (int(line["impacts"]), line["event"], int(line["digits"]),
                                                    line["proven"] == "1")
    assert err == ("" if o.proven else f"orbit: not proven at {o.digits} digits: {o.reason}\n")


@pytest.mark.parametrize("kappa,r,tau,w,n,zeno", [
    ("1.8", "0.8", "0", "1", 20, "resolve"),
    # From w = 0.01 the ball chatters towards tau_inf = 0.0450915...
    ("1.2", "0.8", "0", "0.01", 100, "resolve"),
    ("1.2", "0.8", "0", "0.01", 100, "stall"),
    ("0.5", "0.8", "0.3", "0", 10, "resolve"),  # kappa < 1 from rest: never lifts off
])
def test_orbit_is_the_cli(kappa, r, tau, w, n, zeno):
    o = chatter.orbit(kappa, r, tau, w, n=n, zeno=zeno, precision="auto")
    assert isinstance(o, chatter.ProvenOrbit) and o.proven and o.reason == ""
    assert o.tau.dtype == object and isinstance(o.tau[0], str) and o.event[0] == "start"
    assert_orbit_is_the_cli(o, orbit_args(kappa, r, tau, w, n, "--zeno", zeno))


def test_inverse_orbit_is_the_cli():
    o = chatter.orbit("1.8", "0.8", "0.3", "0.2", n=10, precision="auto", inverse=True)
    assert_orbit_is_the_cli(o, orbit_args("1.8", "0.8", "0.3", "0.2", 10, "--inverse"))


def test_an_orbit_beyond_the_ladders_limit_is_not_proven():
    o = chatter.orbit("1.8", "0.8", n=2000, precision="auto", max_digits=40)
    assert not o.proven and o.digits == 40 and "fewer than 17 correct digits" in o.reason
    assert_orbit_is_the_cli(o, orbit_args("1.8", "0.8", "0", "1", 2000, "--max-digits", "40"))


def test_a_float_is_its_exact_binary_value():
    exact = str(decimal.Decimal(0.1))  # 0.1000000000000000055511151231257827021181583404541015625
    o = chatter.orbit(1.2, 0.8, 0.1, 0.01, n=5, precision="auto")
    assert o.tau[0] == exact
    args = orbit_args(str(decimal.Decimal(1.2)), str(decimal.Decimal(0.8)), exact, str(decimal.Decimal(0.01)), 5)
    assert_orbit_is_the_cli(o, args)
    # Whole floats and ints are their digits, as the defaults tau = 0.0, w = 1.0 are "0" and "1".
    assert chatter.orbit(2, "0.8", 0.0, 1.0, n=1, precision="auto").w[0] == "1"


def return_number_row(kappa, r, *extra):
    return cli_rows(["return-number", "--kappa", kappa, "--r", r, "--precision", "auto", *extra])[0]


def assert_return_number_is_the_cli(t, row, i=None):
    """Element i of t's columns (t's scalars where i is None) against the CLI's row."""
    def get(column):
        return getattr(t, column) if i is None else getattr(t, column)[i]

    assert get("kappa") == row["kappa"]
    assert get("R") == (int(row["R"]) if row["R"] else -1)
    assert get("status") == row["status"]
    assert get("proven") == (row["proven"] == "1")
    assert get("digits") == int(row["digits"])
    assert get("tau_inf") == row["tau_inf"] and get("tau_inf_radius") == row["tau_inf_radius"]
    assert get("period") == (int(row["period"]) if row["period"] else -1)
    assert get("impacts") == int(row["impacts"])
    assert get("reason").replace(",", ";") == row["reason"]  # the CSV writes its commas as ';'


def test_return_numbers_are_the_cli():
    # R = 13 at 1.3; no return within R_max = 200 at 1.35 (R = 1095 there).
    t = chatter.return_number(["1.3", "1.35"], "0.8", precision="auto", max_impacts=200)
    assert isinstance(t, chatter.ProvenReturnNumbers)
    assert list(t.status) == ["returned", "no-return"] and t.R[0] == 13 and all(t.proven)
    assert t.R.dtype == np.int64 and t.proven.dtype == bool and t.tau_inf.dtype == object
    for i, kappa in enumerate(["1.3", "1.35"]):
        assert_return_number_is_the_cli(t, return_number_row(kappa, "0.8", "--max-impacts", "200"), i)


def test_an_undecided_return_number_is_the_cli():
    t = chatter.return_number("1.35", "0.8", precision="auto", max_digits=20)
    assert (t.status, t.proven, t.R, t.tau_inf) == ("undecided", False, -1, "")
    assert "overlapping balls" in t.reason
    assert_return_number_is_the_cli(t, return_number_row("1.35", "0.8", "--max-digits", "20"))


def test_return_numbers_keep_kappas_shape_and_not_the_threads():
    k = np.array([["1.3", "1.32"], ["1.4", "1.45"]])
    a = chatter.return_number(k, "0.8", precision="auto", max_impacts=300, threads=1)
    b = chatter.return_number(k, "0.8", precision="auto", max_impacts=300, threads=2)
    assert a.R.shape == a.tau_inf.shape == (2, 2)
    assert np.array_equal(a.R, b.R) and list(a.tau_inf.flat) == list(b.tau_inf.flat)


def test_kappa_hat_is_the_cli():
    t = chatter.kappa_hat("0.8", precision="auto", digits=15)
    assert isinstance(t, chatter.ProvenThreshold) and t.proven
    row = cli_rows(["threshold", "--r", "0.8", "--precision", "auto", "--digits", "15"])[0]
    assert (t.r, t.kappa_hat, t.digits, t.below, t.above, t.evaluations, t.proven) == (
        row["r"], row["kappa_hat"], int(row["digits"]), row["below"], row["above"], int(row["evaluations"]),
        row["proven"] == "1")
    assert t.kappa_hat.startswith("1.2234689941404")


def test_kappa_hat_over_an_array_of_r():
    t = chatter.kappa_hat(["0.5", "0.8"], precision="auto", digits=8, threads=2)
    assert t.kappa_hat.shape == (2,) and t.proven.dtype == bool
    one = chatter.kappa_hat("0.5", precision="auto", digits=8)
    assert (t.below[0], t.above[0], t.kappa_hat[0]) == (one.below, one.above, one.kappa_hat)


def test_errors_say_what_the_cli_says():
    base = ["orbit", "--kappa", "1.8", "--r", "0.8", "-n", "5"]
    expected = cli_error(base + ["--precision", "auto", "--zeno", "underflow"])
    with pytest.raises(ValueError) as e:
        chatter.orbit("1.8", "0.8", n=5, zeno="underflow", precision="auto")
    assert str(e.value) == expected
    expected = cli_error(["orbit", "--kappa", "1.8", "--r", "0.8", "-n", "100001", "--precision", "auto"])
    with pytest.raises(ValueError) as e:
        chatter.orbit("1.8", "0.8", n=100001, precision="auto")
    assert str(e.value) == expected.replace("-n ", "n ", 1) == "n 100001: at most 100000 impacts with precision auto"
    for kappa in ["1.2.3", "nan"]:
        expected = cli_error(["orbit", "--kappa", kappa, "--r", "0.8", "-n", "5", "--precision", "auto"])
        with pytest.raises(ValueError) as e:
            chatter.orbit(kappa, "0.8", n=5, precision="auto")
        assert str(e.value) == expected
    expected = cli_error(["return-number", "--kappa", "1", "--r", "0.8", "--precision", "auto"])
    with pytest.raises(ValueError) as e:
        chatter.return_number("1", "0.8", precision="auto")
    assert str(e.value) == expected
    with pytest.raises(ValueError, match=r"^kappa\[1\] '0.5': every kappa must be > 1"):
        chatter.return_number(["1.3", "0.5"], "0.8", precision="auto")
    expected = cli_error(["threshold", "--r", "0.8", "--precision", "auto", "--digits", "30", "--max-digits", "40"])
    with pytest.raises(ValueError) as e:
        chatter.kappa_hat("0.8", precision="auto", digits=30, max_digits=40)
    assert str(e.value) == expected.replace("max-digits", "max_digits")


@pytest.mark.parametrize("call,cli", [
    (lambda: chatter.orbit(1.8, 0.8, n=5, max_digits=40), ["orbit", "--kappa", "1.8", "--r", "0.8", "-n", "5"]),
    (lambda: chatter.return_number(1.3, 0.8, max_digits=40), ["return-number", "--kappa", "1.3", "--r", "0.8"]),
    (lambda: chatter.kappa_hat(0.8, precision="quad", max_digits=40),
     ["threshold", "--r", "0.8", "--precision", "quad"]),
])
def test_max_digits_needs_auto(call, cli):
    expected = cli_error(cli + ["--max-digits", "40"]).replace("max-digits", "max_digits")
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == expected == "max_digits: the ladder's limit needs precision auto"


def test_numpy_scalars_and_zero_dimensional_arrays_are_their_values():
    for value, text in [(np.array("1.3"), "1.3"), (np.int64(2), "2"), (np.array(2), "2"), (np.float32(1.5), "1.5"),
                        (np.array(1.3), str(decimal.Decimal(1.3)))]:
        assert chatter.return_number(value, "0.8", precision="auto", max_impacts=50).kappa == text
    with pytest.raises(ValueError, match=r"^kappa: '.*' is not a number or a decimal string$"):
        chatter.return_number(object(), "0.8", precision="auto")
