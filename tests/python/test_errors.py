# Bad arguments raise ValueError with the CLI's message (its options' names without the dashes),
# and nothing crashes the interpreter.
import numpy as np
import pytest

import chatter
from conftest import cli_error


def test_bad_model_parameters_say_what_the_cli_says():
    for kappa, r in [("nan", "0.8"), ("1.8", "1.5"), ("1.8", "0"), ("-1", "0.8"), ("inf", "0.8"), ("1.8", "abc")]:
        expected = cli_error(["orbit", "--kappa", kappa, "--r", r, "-n", "3"])
        with pytest.raises(ValueError) as e:
            chatter.orbit(kappa, r, n=3)
        assert str(e.value) == expected


def test_float_arguments_name_their_value():
    with pytest.raises(ValueError, match=r"^r '1.5': r must be finite and lie in \(0, 1\)$"):
        chatter.ImpactMap(1.8, 1.5)
    with pytest.raises(ValueError, match=r"^kappa: 'nan' is not a finite decimal number"):
        chatter.ImpactMap(float("nan"), 0.8)
    with pytest.raises(ValueError, match=r"^r: 'inf' is not a finite decimal number"):
        chatter.ImpactMap(1.8, float("inf"))


def test_bad_states():
    P = chatter.ImpactMap(1.8, 0.8)
    assert str(pytest.raises(ValueError, P.forward, 0.0, -1.0).value) == "w '-1.0': w must be >= 0"
    assert "w[2]" in str(pytest.raises(ValueError, P.forward, [0, 0, 0], [1, 1, -1]).value)
    assert "tau[1]: 'nan' is not a finite decimal number" in str(
        pytest.raises(ValueError, P.forward, [0, float("nan")], [1, 1]).value)
    assert "not a number or a decimal string" in str(pytest.raises(ValueError, P.forward, None, 1.0).value)
    assert "not a number or a decimal string" in str(pytest.raises(ValueError, P.forward, True, 1.0).value)


def test_shapes_and_dtypes():
    P = chatter.ImpactMap(1.8, 0.8)
    assert "do not broadcast" in str(pytest.raises(ValueError, P.forward, np.zeros(3), np.zeros(4)).value)
    assert "dtype complex128" in str(pytest.raises(ValueError, P.forward, np.zeros(3, complex), np.zeros(3)).value)
    assert "dtype bool" in str(pytest.raises(ValueError, P.forward, np.zeros(3, bool), np.zeros(3)).value)
    with pytest.raises(ValueError):
        P.forward([[0, 1], [2]], 1.0)  # ragged


def test_bad_options_say_what_the_cli_says():
    expected = cli_error(["map", "--kappa", "1.8", "--r", "0.8", "--precision", "foo"])
    assert str(pytest.raises(ValueError, chatter.ImpactMap, 1.8, 0.8, precision="foo").value) == expected
    expected = cli_error(["orbit", "--kappa", "1.8", "--r", "0.8", "-n", "3", "--zeno", "foo"])
    assert str(pytest.raises(ValueError, chatter.orbit, 1.8, 0.8, n=3, zeno="foo").value) == expected
    expected = cli_error(["threshold", "--r", "0.8", "--precision", "mpfr:3"])
    assert str(pytest.raises(ValueError, chatter.kappa_hat, 0.8, precision="mpfr:3").value) == expected


def test_bad_counts():
    with pytest.raises(ValueError, match=r"^n: '0' is not a whole number from 1 to 100000000$"):
        chatter.orbit(1.8, 0.8, n=0)
    with pytest.raises(ValueError, match=r"^n: '1.5' is not a whole number"):
        chatter.orbit(1.8, 0.8, n=1.5)
    with pytest.raises(ValueError, match="not with inverse=True"):
        chatter.orbit(1.8, 0.8, n=3, zeno="stall", inverse=True)
    with pytest.raises(ValueError, match="precision"):
        chatter.ImpactMap(1.8, 0.8, precision="auto")
