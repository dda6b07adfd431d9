"""lesplan from Python: environments, planners, samplers written in Python, benchmarks.

>>> import lesplan
>>> env = lesplan.Environment("potential-2d")
>>> planner = lesplan.Planner(env, sampler="les", processing="rrt-sharp", seed=1)
>>> stats = planner.run(iterations=2000)
>>> planner.path().shape[1]
2
>>> result = lesplan.plan(env="potential-2d", sampler="les", iterations=2000, seed=1)
>>> result.solved
True

Errors of the C++ core (unknown modules or keys, bad values, a wrong dimension, NaN, a missing
file, ...) raise lesplan.Error with the core's one-line message.
"""

import dataclasses
import difflib
import inspect
import math
from typing import NamedTuple

import numpy as np

from ._lesplan import (  # noqa: F401  (re-exported)
    Changes,
    Environment,
    Error,
    Graph,
    GrowthModule,
    ProcessingModule,
    RefinementModule,
    Rng,
    SamplerModule,
    View,
    growth,
    load_plugin,
    modules,
    processing,
    refinement,
    sampler,
)
from . import _lesplan
from . import bench  # noqa: F401

__version__ = _lesplan.__version__  # the project's version (CMakeLists.txt: project VERSION)

__all__ = [
    "Changes", "Environment", "Error", "Graph", "Planner", "Result", "Rng", "Sampler",
    "SamplerModule", "Stats", "Tree", "View", "__version__", "bench", "growth", "load_plugin",
    "modules", "plan", "processing", "refinement", "sampler",
]


def _default(method):
    method._lesplan_default = True  # the planner then skips the call
    return method


class Sampler:
    """Base class of samplers written in Python.

    A subclass implements ``sample(view, rng)``, returning the next sample as ``view.dimension``
    finite floats inside ``[view.lower, view.upper]``, and may implement ``setup(view)`` (once,
    before planning), ``update(changes)`` (once per iteration, with that iteration's graph
    changes; ``changes.view`` is the planner view) and ``counters()`` (a dict of name -> int).
    ``view`` and ``rng`` are valid only during the call. Every random choice must draw from
    ``rng`` (the planner's seeded generator), so that a seed gives the same run.
    """

    @_default
    def setup(self, view):
        pass

    def sample(self, view, rng):
        raise NotImplementedError(type(self).__name__ + ".sample(view, rng)")

    @_default
    def update(self, changes):
        pass

    def counters(self):
        return {}


@dataclasses.dataclass(frozen=True)
class Stats:
    """A planner's counters, cumulative since construction (times in seconds of planning)."""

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
    counters: dict
    refinement: dict

    @property
    def solved(self):
        return math.isfinite(self.best_cost)


class Tree(NamedTuple):
    """The planner's graph as its tree: vertex ids, parents (-1: none), cost-to-come g, lmc and
    the (n, d) states."""

    ids: np.ndarray
    parents: np.ndarray
    g: np.ndarray
    lmc: np.ndarray
    states: np.ndarray


# The pipeline settings (Planner's keywords besides the modules: goal_bias, eta, seed, ...) with
# their defaults, types and docs, from their one declaration in the C++ core.
_SETTINGS = _lesplan._pipeline_settings()
_SETTING_NAMES = tuple(name for name, _, _, _ in _SETTINGS)


class Planner(_lesplan._Planner):
    """A planner: sampler -> growth -> processing on an Environment.

    Modules are given by registered name (with ``*_params`` dicts) or as objects:
    ``lesplan.sampler("les", p_les=0.5)``, a ``lesplan.Sampler`` subclass instance,
    ``lesplan.growth(...)``, ``lesplan.processing(...)``, ``lesplan.refinement(...)``. The other
    keywords are the pipeline settings of ``lesplan plan`` (listed below; None: the default): as
    there, the sampler is wrapped in a goal bias (``goal_bias``; 0: none) and eta defaults to the
    environment's. The same environment, modules, seed and iteration budget give the same graph
    bit for bit.
    """

    def __init__(self, env, sampler="informed", growth="extend", processing="rrt-sharp",
                 collision=None, refinement="none", *, sampler_params=None, growth_params=None,
                 processing_params=None, collision_params=None, refinement_params=None,
                 **settings):
        unknown = sorted(set(settings) - set(_SETTING_NAMES))
        if unknown:
            raise TypeError("Planner() got an unexpected keyword argument %r (pipeline settings: "
                            "%s)" % (unknown[0], ", ".join(_SETTING_NAMES)))
        if not isinstance(sampler, (str, Sampler, SamplerModule)):
            raise TypeError("sampler must be a registered name, lesplan.sampler(...) or a "
                            "lesplan.Sampler instance, got " + type(sampler).__name__)
        super().__init__(env, sampler=sampler, growth=growth, processing=processing,
                         collision=collision, refinement=refinement,
                         sampler_params=sampler_params, growth_params=growth_params,
                         processing_params=processing_params, collision_params=collision_params,
                         refinement_params=refinement_params, settings=settings)

    def run(self, seconds=None, iterations=None, target_cost=None):
        """Plans until the first budget is reached (seconds of planning, iterations) or the best
        cost is <= target_cost, with the GIL released; returns the stats."""
        self._run(seconds=seconds, iterations=iterations, target_cost=target_cost)
        return self.stats

    @property
    def stats(self):
        return Stats(**self._stats())

    @property
    def trace(self):
        """The (time, cost) pairs of every improvement of the best cost, as a (k, 2) array."""
        return self._trace()[:, :2]

    @property
    def trace_iterations(self):
        """The iteration of each improvement of the best cost."""
        return self._trace()[:, 2].astype(np.int64)

    def tree(self, copy=True):
        """The graph as a Tree of new arrays. With ``copy=False``, ``g``, ``lmc`` and ``states``
        are read-only views of the planner's memory instead (no copy): they pin the planner, whose
        run() refuses to plan while such a view is alive (it would move that memory), and so do
        arrays derived from them that share it (slices; IPython's output history keeps those)."""
        return Tree(*self._tree(copy))


@dataclasses.dataclass(frozen=True)
class Result:
    """What lesplan.plan() returns: the best cost, the best path ((n, d) array, start to goal;
    (0, d) without a solution), the stats, the (k, 2) trace of (time, cost) improvements, and the
    planner itself (for tree(), graph, or planning on with run())."""

    best_cost: float
    path: np.ndarray
    stats: Stats
    trace: np.ndarray
    planner: Planner

    @property
    def solved(self):
        return math.isfinite(self.best_cost)


def _planner_signature():
    """Planner.__init__'s signature with the pipeline settings as keywords with their defaults."""
    own = [p for p in inspect.signature(Planner.__init__).parameters.values()
           if p.kind != inspect.Parameter.VAR_KEYWORD]
    return inspect.Signature(own + [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY,
                                                      default=default)
                                    for name, default, _, _ in _SETTINGS])


# help(lesplan.Planner), inspect and IPython show each setting with its default and doc.
Planner.__init__.__signature__ = _planner_signature()
Planner.__doc__ += "\n    Pipeline settings:\n\n" + "".join(
    "    ``%s`` (%s, default %s): %s\n" % (name, kind, default, doc)
    for name, default, kind, doc in _SETTINGS)

# plan()'s keywords: its own, then Planner's with Planner's defaults (declared there only).
_KEYWORD = inspect.Parameter.KEYWORD_ONLY
_PLAN_OWN = [inspect.Parameter(name, _KEYWORD, default=None) for name in (
    "env", "env_params", "env_file", "time", "iterations", "target_cost", "plugin")]
_PLANNER_PARAMETERS = [p.replace(kind=_KEYWORD) for p in
                       list(inspect.signature(Planner.__init__).parameters.values())[2:]]
_PLANNER_KEYWORDS = tuple(p.name for p in _PLANNER_PARAMETERS)
_PLAN_KEYWORDS = tuple(p.name for p in _PLAN_OWN) + _PLANNER_KEYWORDS


_DEFAULT_TIME = 5.0  # seconds: the default of `lesplan plan --time`


def plan(**options):
    """Plans once, as ``lesplan plan`` does, and returns a Result: one call for a notebook.

    Keywords are the command's flags (``--time`` is ``time``, ``--env-param`` is ``env_params``)
    and Planner's arguments: ``env`` (an Environment or a registered name, with ``env_params``) or
    ``env_file`` (an environment file); ``sampler``, ``growth``, ``processing``, ``collision``,
    ``refinement`` and their ``*_params``, and the pipeline settings (``goal_bias``, ``eta``,
    ``seed``, ...) as in Planner; the budget ``time`` (seconds; without it and ``iterations``, 5 as ``lesplan
    plan --time``; with ``iterations`` alone, none, so that the run is reproducible),
    ``iterations`` and ``target_cost``; ``plugin``, a plugin library path (or a list of them) to load first.
    An unknown keyword raises TypeError listing the known ones.
    """
    unknown = sorted(set(options) - set(_PLAN_KEYWORDS))
    if unknown:
        hints = [h for u in unknown for h in difflib.get_close_matches(u, _PLAN_KEYWORDS, 1)]
        raise TypeError("plan(): unknown keyword%s %s%s; known: %s" % (
            "s" if len(unknown) > 1 else "", ", ".join(unknown),
            " (did you mean %s?)" % ", ".join(hints) if hints else "",
            ", ".join(sorted(_PLAN_KEYWORDS))))
    plugins = options.get("plugin") or ()
    for path in [plugins] if isinstance(plugins, str) else plugins:
        load_plugin(path)
    env = _plan_environment(options)
    planner = Planner(env, **{k: options[k] for k in _PLANNER_KEYWORDS if k in options})
    seconds, iterations = options.get("time"), options.get("iterations")
    if seconds is None and iterations is None:
        seconds = _DEFAULT_TIME
    stats = planner.run(seconds=seconds, iterations=iterations,
                        target_cost=options.get("target_cost"))
    return Result(best_cost=stats.best_cost, path=planner.path(), stats=stats,
                  trace=planner.trace, planner=planner)


# help(lesplan.plan), IPython's completion and inspect show every keyword with its default.
plan.__signature__ = inspect.Signature(_PLAN_OWN + _PLANNER_PARAMETERS,
                                       return_annotation=Result)


def _plan_environment(options):
    env, env_file, params = options.get("env"), options.get("env_file"), options.get("env_params")
    if (env is None) == (env_file is None):
        raise TypeError("plan(): give env (an Environment or a registered name) or env_file")
    if env_file is not None:
        if params:
            raise TypeError("plan(): env_params apply to env given by name")
        return Environment.from_file(env_file)
    if isinstance(env, Environment):
        if params:
            raise TypeError("plan(): env_params apply to env given by name")
        return env
    if not isinstance(env, str):
        raise TypeError("plan(): env must be an Environment or a registered name, got "
                        + type(env).__name__)
    return Environment(env, **(params or {}))
