"""Experiments from Python: run an experiment file into its database, read a database as pandas
DataFrames.

>>> result = lesplan.bench.run("experiments/quick.yaml", trials=2)
>>> runs, progress = lesplan.bench.load(result.database)
"""

import contextlib
import os
import sqlite3
from typing import NamedTuple


class RunSummary(NamedTuple):
    database: str
    planned: int      # trials of the experiment
    skipped: int      # already in the database
    completed: int    # run and committed now
    interrupted: bool
    wall_seconds: float


class Results(NamedTuple):
    runs: "pandas.DataFrame"      # noqa: F821
    progress: "pandas.DataFrame"  # noqa: F821


def run(experiment, trials=None, db=None, jobs=0, pipelines=(), environments=(), quiet=True):
    """Runs an experiment file as ``lesplan bench`` does (trials in parallel on ``jobs`` threads,
    0: one per core; every finished trial committed at once; a second call runs only the missing
    trials) into ``db`` (default ``results/NAME.db``). ``trials`` overrides the file's count;
    ``pipelines`` and ``environments`` select by name. Ctrl-C lets the running trials finish,
    then raises KeyboardInterrupt."""
    from . import _lesplan
    summary = RunSummary(**_lesplan._bench_run(
        os.fspath(experiment), "" if db is None else os.fspath(db), trials, jobs,
        list(pipelines), list(environments), quiet))
    if summary.interrupted:
        raise KeyboardInterrupt("bench.run interrupted: run it again to run the missing trials")
    return summary


_RUNS = """
SELECT runs.*, plannerConfigs.name AS planner, experiments.name AS experiment,
       experiments.bench_name AS bench_name, experiments.environment AS environment
FROM runs
JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
JOIN experiments ON experiments.id = runs.experimentid
ORDER BY runs.id"""

_PROGRESS = """
SELECT progress.*, plannerConfigs.name AS planner, experiments.name AS experiment,
       runs.trial AS trial
FROM progress
JOIN runs ON runs.id = progress.runid
JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid
JOIN experiments ON experiments.id = runs.experimentid
ORDER BY progress.runid, progress.time"""


def load(db):
    """The database's runs and progress tables as pandas DataFrames (Results(runs, progress)):
    every column of each table, plus the planner (pipeline) name, the experiment name and, for
    runs, the bench and environment names; for progress, the run's trial. The file is opened
    read-only; a missing file raises lesplan.Error."""
    import pandas
    from . import _lesplan
    path = os.fspath(db)
    if not os.path.isfile(path):
        raise _lesplan.Error("bench.load: no database at " + path)
    uri = "file:" + os.path.abspath(path) + "?mode=ro"
    try:
        with contextlib.closing(sqlite3.connect(uri, uri=True)) as connection:
            runs = pandas.read_sql_query(_RUNS, connection)
            progress = pandas.read_sql_query(_PROGRESS, connection)
    except (sqlite3.DatabaseError, pandas.errors.DatabaseError) as e:
        raise _lesplan.Error("bench.load: " + path + ": " + str(e).splitlines()[0]) from None
    return Results(runs, progress)
