# Type stubs of lesplan.bench (lesplan/bench.py).
import os
from typing import Any, NamedTuple, Optional, Sequence, Union

_Path = Union[str, os.PathLike[str]]

class RunSummary(NamedTuple):
    database: str
    planned: int
    skipped: int
    completed: int
    interrupted: bool
    wall_seconds: float

class Results(NamedTuple):
    runs: Any  # pandas.DataFrame
    progress: Any  # pandas.DataFrame

def run(experiment: _Path, trials: Optional[int] = None, db: Optional[_Path] = None,
        jobs: int = 0, pipelines: Sequence[str] = (), environments: Sequence[str] = (),
        quiet: bool = True) -> RunSummary: ...
def load(db: _Path) -> Results: ...
