# The Python examples run and draw their figures (examples/python/).
import os
import subprocess
import sys

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def run_example(name, *args):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name)] + [str(a) for a in args],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_fig12_draws_the_return_numbers(tmp_path):
    png = tmp_path / "fig12.png"
    out = run_example("fig12_return_numbers.py", png, 60)
    assert png.stat().st_size > 10000
    assert out.startswith(f"{png}: ") and "confirmed by quad" in out


def test_the_walkthrough_draws_its_four_figures(tmp_path):
    out = run_example("walkthrough.py", tmp_path)
    for name in ["1-motion", "2-orbit", "3-lambda-map", "4-return-numbers"]:
        assert (tmp_path / f"walkthrough-{name}.png").stat().st_size > 10000, name
    assert "kappa_hat(0.8) = 1.2234689941404" in out
