"""examples/python/plan_and_compare.py runs: it plans, draws the tree and compares two samplers."""
import subprocess
import sys


def test_the_example_script_plans_plots_and_compares(source, tmp_path):
    out = tmp_path / "example"
    r = subprocess.run([sys.executable, str(source / "examples/python/plan_and_compare.py"),
                        "--out", str(out), "--iterations", "1500", "--seeds", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (out / "tree.png").stat().st_size > 1000
    assert "informed: median best cost" in r.stdout and "les: median best cost" in r.stdout
