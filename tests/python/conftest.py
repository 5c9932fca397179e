# Shared by the module's tests: the CLI to compare with (CHATTER_CLI, set by ctest) and mpmath
# numbers read at a precision's bits.
import csv
import io
import os
import re
import subprocess

import mpmath
import pytest

BITS = {"double": 53, "long-double": 64, "quad": 113, "mpfr50": 169}


def cli_path():
    path = os.environ.get("CHATTER_CLI")
    if not path:
        pytest.skip("CHATTER_CLI is not set (ctest sets it)")
    return path


def run_cli(args, stdin=""):
    """The CLI's standard output, error and exit status."""
    p = subprocess.run([cli_path()] + args, input=stdin, capture_output=True, text=True)
    return p.stdout, p.stderr, p.returncode


def cli_rows(args, stdin=""):
    out, err, status = run_cli(args, stdin)
    assert status == 0, err
    return list(csv.DictReader(io.StringIO(out)))


def cli_error(args, stdin=""):
    """The CLI's one error line without 'error: ', the options named as the keywords ('--w-max'
    as 'w_max')."""
    out, err, status = run_cli(args, stdin)
    assert status == 2 and out == "", (status, out, err)
    line = err.strip()
    assert line.startswith("error: ")
    return re.sub(r"--([a-z][a-z0-9-]*)", lambda m: m.group(1).replace("-", "_"), line[len("error: "):])


def cli_options(keywords):
    """The CLI's options for keyword arguments of text values: w_max='1' as --w-max 1."""
    args = []
    for name, value in keywords.items():
        args += ["--" + name.replace("_", "-"), str(value)]
    return args


def number(text, precision):
    """A CLI decimal as the module returns it: float in double, mpmath.mpf at the bits beyond."""
    if precision == "double":
        return float(text)
    with mpmath.workprec(BITS[precision]):
        return mpmath.mpf(text)
