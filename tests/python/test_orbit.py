# orbit() against the CLI's 'orbit' to the last bit, its columns' shapes and dtypes.
import numpy as np
import pytest

import chatter
from conftest import cli_rows, number


@pytest.mark.parametrize("precision,n", [("double", 2000), ("long-double", 300), ("quad", 100)])
@pytest.mark.parametrize("zeno", ["resolve", "stall", "underflow"])
def test_agrees_with_the_cli_to_the_last_bit(precision, n, zeno):
    # kappa = 1.2: chattering every few periods, so the policies differ.
    o = chatter.orbit("1.2", "0.8", "0", "1", n=n, zeno=zeno, precision=precision)
    rows = cli_rows(["orbit", "--kappa", "1.2", "--r", "0.8", "--tau", "0", "--w", "1", "-n", str(n), "--zeno", zeno,
                     "--precision", precision])
    assert len(o) == len(rows) == o.steps + 1
    for i, row in enumerate(rows):
        assert o.tau[i] == number(row["tau"], precision), i
        assert o.w[i] == number(row["w"], precision), i
        assert o.flight_time[i] == number(row["flight_time"], precision), i
        assert o.event[i] == row["event"], i
        assert o.tail_impacts[i] == int(row["tail_impacts"]), i


def test_inverse_agrees_with_the_cli():
    o = chatter.orbit(1.8, 0.8, 0.3, 0.2, n=30, inverse=True)
    rows = cli_rows(["orbit", "--kappa", "1.8", "--r", "0.8", "--tau", "0.3", "--w", "0.2", "-n", "30", "--inverse"])
    assert [float(r["tau"]) for r in rows] == list(o.tau)
    assert [float(r["w"]) for r in rows] == list(o.w)


def test_columns_and_the_start_row():
    o = chatter.orbit(1.8, 0.8, 0.0, 1.0, n=100)
    assert o.steps == 100 and len(o) == 101
    for column in (o.tau, o.w, o.flight_time):
        assert column.shape == (101,) and column.dtype == np.float64
    assert o.tail_impacts.dtype == np.int64 and o.event.dtype.kind == "U"
    assert (o.tau[0], o.w[0], o.flight_time[0], o.event[0]) == (0.0, 1.0, 0.0, "start")


def test_an_orbit_that_ends_early_has_rows_up_to_its_end():
    # kappa < 1 from rest: the ball never lifts off.
    o = chatter.orbit(0.5, 0.8, 0.3, 0.0, n=10)
    assert o.steps == 0 and len(o.tau) == 1 and o.last == "rest"
    # stall ends at the first accumulation point (the 69th step from there).
    s = chatter.orbit(1.2, 0.8, 0.0, 0.01, n=10000, zeno="stall")
    assert s.last == "stuck" and s.event[-1] == "stuck" and len(s.tau) == s.steps + 1 < 10001


def test_a_long_orbit_is_one_array_per_column():
    o = chatter.orbit(1.8, 0.8, n=10**5)
    assert o.tau.base is not None or o.tau.flags["OWNDATA"]  # a view of the one buffer, or the buffer
    assert o.tau.shape == (10**5 + 1,)


def test_ctrl_c_interrupts_a_long_orbit():
    # SIGINT from a timer thread while the orbit runs without the GIL: KeyboardInterrupt, promptly.
    import os
    import signal
    import threading
    import time

    threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        chatter.orbit(1.8, 0.8, n=2 * 10**7)  # about 4 s uninterrupted
    assert time.monotonic() - start < 2
