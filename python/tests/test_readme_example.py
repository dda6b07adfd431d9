"""The Python example of README.md and docs/python.md runs as printed (from a directory holding experiments/)."""
import os
import subprocess
import sys


def test_the_readme_python_example_runs(source, tmp_path):
    os.symlink(source / "experiments", tmp_path / "experiments")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(source / "python/tests"), env.get("PYTHONPATH", "")])
    r = subprocess.run([sys.executable, str(source / "python/tests/readme_example.py")],
                       cwd=tmp_path, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "'les'" in r.stdout and "relevant-region" in r.stdout
    assert (tmp_path / "results/quick.db").stat().st_size > 0
