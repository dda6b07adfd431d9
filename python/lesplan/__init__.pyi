# Type stubs of the lesplan package (lesplan/__init__.py); the extension module's names are typed
# in _lesplan.pyi.
import dataclasses
from typing import Any, Dict, NamedTuple, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import bench as bench
from ._lesplan import (
    Changes as Changes,
    Environment as Environment,
    Error as Error,
    Graph as Graph,
    GrowthModule as GrowthModule,
    ProcessingModule as ProcessingModule,
    RefinementModule as RefinementModule,
    Rng as Rng,
    SamplerModule as SamplerModule,
    View as View,
    _Planner,
    growth as growth,
    load_plugin as load_plugin,
    modules as modules,
    processing as processing,
    refinement as refinement,
    sampler as sampler,
)

__version__: str
__all__ = [
    "Changes", "Environment", "Error", "Graph", "Planner", "Result", "Rng", "Sampler",
    "SamplerModule", "Stats", "Tree", "View", "__version__", "bench", "growth", "load_plugin",
    "modules", "plan", "processing", "refinement", "sampler",
]

_Params = Union[bool, int, float, str]
_ParamDict = Optional[Dict[str, _Params]]

class Sampler:
    def setup(self, view: View) -> None: ...
    def sample(self, view: View, rng: Rng) -> npt.ArrayLike: ...
    def update(self, changes: Changes) -> None: ...
    def counters(self) -> Dict[str, int]: ...

@dataclasses.dataclass(frozen=True)
class Stats:
    iterations: int
    vertices: int
    edges: int
    rewirings: int
    state_checks: int
    motion_checks: int
    planning_time: float
    first_solution_time: float
    first_solution_iteration: int
    first_solution_cost: float
    best_cost: float
    best_unrefined_cost: float
    path_cost: float
    counters: Dict[str, int]
    refinement: Dict[str, Any]
    @property
    def solved(self) -> bool: ...

class Tree(NamedTuple):
    ids: npt.NDArray[np.int64]
    parents: npt.NDArray[np.int64]
    g: npt.NDArray[np.float64]
    lmc: npt.NDArray[np.float64]
    states: npt.NDArray[np.float64]

class Planner(_Planner):
    def __init__(self, env: Environment,
                 sampler: Union[str, Sampler, SamplerModule] = "informed",
                 growth: Union[str, GrowthModule] = "extend",
                 processing: Union[str, ProcessingModule] = "rrt-sharp",
                 collision: Optional[str] = None,
                 refinement: Union[str, RefinementModule] = "none", *,
                 sampler_params: _ParamDict = None, growth_params: _ParamDict = None,
                 processing_params: _ParamDict = None, collision_params: _ParamDict = None,
                 refinement_params: _ParamDict = None, goal_bias: Optional[float] = ...,
                 eta: Optional[float] = None, refine_share: Optional[float] = ...,
                 seed: Optional[int] = ..., nearest_index: Optional[str] = ...) -> None: ...
    def run(self, seconds: Optional[float] = None, iterations: Optional[int] = None,
            target_cost: Optional[float] = None) -> Stats: ...
    @property
    def stats(self) -> Stats: ...
    @property
    def trace(self) -> npt.NDArray[np.float64]: ...
    @property
    def trace_iterations(self) -> npt.NDArray[np.int64]: ...
    def tree(self, copy: bool = True) -> Tree: ...

@dataclasses.dataclass(frozen=True)
class Result:
    best_cost: float
    path: npt.NDArray[np.float64]
    stats: Stats
    trace: npt.NDArray[np.float64]
    planner: Planner
    @property
    def solved(self) -> bool: ...

def plan(*, env: Union[Environment, str, None] = None, env_params: _ParamDict = None,
         env_file: Optional[str] = None, time: Optional[float] = None,
         iterations: Optional[int] = None, target_cost: Optional[float] = None,
         plugin: Union[str, Sequence[str], None] = None,
         sampler: Union[str, Sampler, SamplerModule] = "informed",
         growth: Union[str, GrowthModule] = "extend",
         processing: Union[str, ProcessingModule] = "rrt-sharp",
         collision: Optional[str] = None, refinement: Union[str, RefinementModule] = "none",
         sampler_params: _ParamDict = None, growth_params: _ParamDict = None,
         processing_params: _ParamDict = None, collision_params: _ParamDict = None,
         refinement_params: _ParamDict = None, goal_bias: Optional[float] = ...,
         eta: Optional[float] = None, refine_share: Optional[float] = ...,
         seed: Optional[int] = ..., nearest_index: Optional[str] = ...) -> Result: ...
