"""lesplan.bench: an experiment run from Python lands in its database, and the DataFrames
load() returns are that database's tables."""
import sqlite3

import numpy as np
import pandas
import pytest

import lesplan

EXPERIMENT = """
name: pytest-bench
time: 0.3
trials: 3
seed: 1
period: 0.05
environments:
  - potential-2d
pipelines:
  - {name: informed, sampler: informed, processing: rrt-sharp}
  - name: les
    sampler: {name: les, params: {p_les: 0.5}}
    processing: rrt-sharp
"""


@pytest.fixture
def experiment(tmp_path):
    path = tmp_path / "pytest-bench.yaml"
    path.write_text(EXPERIMENT)
    return path


def test_run_then_load_gives_the_database_tables(experiment, tmp_path):
    db = tmp_path / "out" / "bench.db"
    summary = lesplan.bench.run(experiment, trials=2, db=db, jobs=2)
    assert summary.database == str(db) and summary.planned == 4 and summary.completed == 4
    again = lesplan.bench.run(experiment, trials=2, db=db, jobs=2)
    assert again.completed == 0 and again.skipped == 4  # resumable, as the command is
    runs, progress = lesplan.bench.load(db)
    with sqlite3.connect(db) as c:
        raw_runs = pandas.read_sql_query("SELECT * FROM runs ORDER BY id", c)
        raw_progress = pandas.read_sql_query(
            "SELECT * FROM progress ORDER BY runid, time", c)
        names = dict(c.execute("SELECT id, name FROM plannerConfigs"))
        n_runs = c.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        n_progress = c.execute("SELECT COUNT(*) FROM progress").fetchone()[0]
        best = c.execute("SELECT best_cost FROM runs ORDER BY id").fetchall()
    assert len(runs) == n_runs == 4 and len(progress) == n_progress > 0
    pandas.testing.assert_frame_equal(runs[raw_runs.columns], raw_runs)
    pandas.testing.assert_frame_equal(progress[raw_progress.columns], raw_progress)
    assert list(runs.planner) == [names[i] for i in raw_runs.plannerid]
    assert sorted(set(runs.planner)) == ["informed", "les"]
    assert set(runs.environment) == {"potential-2d"}
    np.testing.assert_array_equal(runs.best_cost.to_numpy(), [b[0] for b in best])
    assert set(progress.trial) == {0, 1}


def test_load_refuses_what_is_not_a_database(tmp_path):
    with pytest.raises(lesplan.Error, match="no database"):
        lesplan.bench.load(tmp_path / "missing.db")
    bad = tmp_path / "bad.db"
    bad.write_text("not sqlite")
    with pytest.raises(lesplan.Error, match="bad.db"):
        lesplan.bench.load(bad)


def test_bad_experiments_raise(tmp_path, experiment):
    with pytest.raises(lesplan.Error):
        lesplan.bench.run(tmp_path / "missing.yaml")
    broken = tmp_path / "broken.yaml"
    broken.write_text(EXPERIMENT.replace("sampler: informed", "sampler: nope"))
    with pytest.raises(lesplan.Error, match="nope"):
        lesplan.bench.run(broken, db=tmp_path / "x.db")
    with pytest.raises(lesplan.Error, match="trials"):
        lesplan.bench.run(experiment, trials=0, db=tmp_path / "y.db")
