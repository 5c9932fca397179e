# icr() against the CLI's 'icr' to the last bit: the border, tau_C and tau_D, the states tested
# (--test) and the pre-image grid (--preimages); bad arguments.
import numpy as np
import pytest

import chatter
from conftest import cli_error, cli_options, cli_rows, number, run_cli


@pytest.mark.parametrize("precision", ["double", "long-double"])
def test_border_agrees_with_the_cli(precision):
    args = ["icr", "--kappa", "1.4", "--r", "0.8", "--precision", precision]
    rows = cli_rows(args)
    c = chatter.icr("1.4", "0.8", precision=precision)
    for name, column in [("tau", c.border_tau), ("phase", c.border_phase), ("w", c.border_w)]:
        assert column.shape == (len(rows),)
        assert list(column) == [number(row[name], precision) for row in rows], name
    _, err, _ = run_cli(args)
    summary = err.strip().splitlines()[-1]
    assert summary.startswith("icr: tau_C = ") and f"area {c.area:.6g}," in summary
    tau_c = summary.split("tau_C = ")[1].split(" ")[0]
    tau_d = summary.split("tau_D = ")[1].split(",")[0]
    assert (c.tau_c, c.tau_d) == (number(tau_c, precision), number(tau_d, precision))
    assert c.tau is None and c.entry_grid is None


def test_tested_states_agree_with_the_cli():
    states = "0.05,0.01\n0.1,0.2\n0.3,0\n0.9,0.5\n0.02,0.04\n"
    rows = cli_rows(["icr", "--kappa", "1.4", "--r", "0.8", "--test"], stdin=states)
    tau = [line.split(",")[0] for line in states.split()]
    w = [line.split(",")[1] for line in states.split()]
    c = chatter.icr("1.4", "0.8", tau=np.array([float(t) for t in tau]), w=np.array([float(v) for v in w]))
    assert list(c.tau) == [float(row["tau"]) for row in rows]
    assert list(c.inside_border) == [row["border"] == "1" for row in rows]
    assert list(c.inside_dynamic) == [row["dynamic"] == "1" for row in rows]
    assert list(c.entry) == [int(row["entry"]) for row in rows]
    assert c.inside_border.dtype == np.bool_ and c.entry.dtype == np.int64
    one = chatter.icr("1.4", "0.8", tau="0.05", w="0.01")
    assert one.inside_border is bool(rows[0]["border"] == "1") and one.entry == int(rows[0]["entry"])


def test_preimage_grid_agrees_with_the_cli():
    rows = cli_rows(["icr", "--kappa", "1.4", "--r", "0.8", "--preimages", "2", "--grid", "24x12", "--w-max", "0.5"])
    c = chatter.icr("1.4", "0.8", preimages=2, grid=(24, 12), w_max=0.5, threads=2)
    assert c.entry_grid.shape == (12, 24) and c.grid_phase.shape == (24,) and c.grid_w.shape == (12,)
    assert list(c.entry_grid.ravel()) == [int(row["entry"]) for row in rows]
    assert [c.grid_phase[i % 24] for i in range(len(rows))] == [float(row["phase"]) for row in rows]
    assert [c.grid_w[i // 24] for i in range(len(rows))] == [float(row["w"]) for row in rows]


@pytest.mark.parametrize("given", [
    {"kappa": "1"}, {"kappa": "1.2"}, {"r": "0"}, {"w_max": "0"}, {"precision": "auto"}, {"levels": "0"},
])
def test_bad_arguments_say_what_the_cli_says(given):
    keywords = {"kappa": "1.4", "r": "0.8", **given}
    expected = cli_error(["icr"] + cli_options(keywords))
    if "levels" in given:  # CLI11 words its own range check
        expected = "levels: '0' is not a whole number from 1 to 5000"
        keywords["levels"] = 0
    with pytest.raises(ValueError) as e:
        chatter.icr(**keywords)
    assert str(e.value) == expected.replace("chatter threshold gives", "chatter.kappa_hat gives")


def test_arguments_that_do_not_go_together():
    with pytest.raises(ValueError, match="^tau and w go together"):
        chatter.icr(1.4, 0.8, tau=0.1)
    with pytest.raises(ValueError, match="^preimages excludes tau and w$"):
        chatter.icr(1.4, 0.8, tau=0.1, w=0.1, preimages=1)
    with pytest.raises(ValueError, match="^grid needs preimages$"):
        chatter.icr(1.4, 0.8, grid=(10, 10))
    with pytest.raises(ValueError, match="^grid: '0' is not a whole number from 1 to 4000$"):
        chatter.icr(1.4, 0.8, preimages=1, grid=(0, 10))
    with pytest.raises(ValueError, match=r"^w\[1\] 'nan': w must be >= 0$"):
        chatter.icr(1.4, 0.8, tau=[0.1, 0.2], w=[0.1, float("nan")])
    with pytest.raises(ValueError, match=r"^tau: 'inf' is not a finite decimal number"):
        chatter.icr(1.4, 0.8, tau=float("inf"), w=0.1)
    with pytest.raises(ValueError, match=r"^w\[1\] '-0.1': w must be >= 0$"):
        chatter.icr(1.4, 0.8, tau=[0.1, 0.2], w=[0.1, -0.1])
    with pytest.raises(ValueError, match="do not broadcast"):
        chatter.icr(1.4, 0.8, tau=[0.1, 0.2, 0.3], w=[0.1, 0.2])
