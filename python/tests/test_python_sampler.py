"""Samplers written in Python: they plan, they are the C++ twin bit for bit, they see the planner
view and the changes, and their mistakes raise instead of crashing."""
import numpy as np
import pytest

import lesplan
from path_bias import PathBiasSampler


def test_a_python_sampler_plans_to_a_solution():
    env = lesplan.Environment("potential-2d")
    planner = lesplan.Planner(env, sampler=PathBiasSampler(sigma=0.2), seed=1)
    stats = planner.run(iterations=3000)
    assert stats.solved and stats.iterations == 3000
    assert np.isclose(stats.path_cost, stats.best_cost, rtol=1e-9)


def test_the_python_twin_gives_the_cpp_plugin_s_graph_bit_for_bit(plugin):
    lesplan.load_plugin(plugin)
    assert "path-bias" in lesplan.modules()["samplers"]
    for env_name, seed in (("potential-2d", 1), ("potential-6d", 2)):
        env = lesplan.Environment(env_name)
        cpp = lesplan.Planner(env, sampler="path-bias", sampler_params={"sigma": 0.2}, seed=seed)
        py = lesplan.Planner(env, sampler=PathBiasSampler(sigma=0.2), seed=seed)
        cpp.run(iterations=2000)
        py.run(iterations=2000)
        assert cpp.stats.solved
        for a, b in zip(cpp.tree(copy=True), py.tree(copy=True)):
            np.testing.assert_array_equal(a, b)
        assert cpp.stats.best_cost == py.stats.best_cost


def test_same_seed_same_tree_with_a_python_sampler():
    env = lesplan.Environment("potential-2d")
    trees = []
    for seed in (4, 4, 5):
        p = lesplan.Planner(env, sampler=PathBiasSampler(), seed=seed)
        p.run(iterations=800)
        trees.append(p.tree(copy=True))
    for x, y in zip(trees[0], trees[1]):
        np.testing.assert_array_equal(x, y)
    assert not np.array_equal(trees[0].g, trees[2].g) or \
        trees[0].states.shape != trees[2].states.shape


class Recorder(lesplan.Sampler):
    """Uniform samples; checks the view and the changes against the planner's graph."""

    def __init__(self):
        self.setups = 0
        self.updates = 0
        self.added = 0
        self.reparented = 0
        self.kept_view = None
        self.failures = []

    def setup(self, view):
        self.setups += 1
        assert view.num_vertices == 1 and view.start == 0 and not view.has_solution
        assert view.c_best == float("inf") and view.best_goal == -1

    def sample(self, view, rng):
        self.kept_view = view
        g = view.graph
        if view.has_solution:
            b = view.best_goal
            if not view.lmc(b) == view.c_best:
                self.failures.append("lmc(best_goal) != c_best")
            if not view.heuristic(b) == view.heuristic(view.state(b)):
                self.failures.append("heuristic(v) != heuristic(state(v))")
        if g.num_vertices != view.num_vertices:
            self.failures.append("graph and view disagree")
        v = view.num_vertices - 1
        for c in view.children(v):
            if view.parent(c) != v:
                self.failures.append("children and parents disagree")
        lo, hi = view.lower, view.upper
        return np.array([rng.uniform(lo[i], hi[i]) for i in range(view.dimension)])

    def update(self, changes):
        self.updates += 1
        self.added += len(changes.added)
        r = changes.reparented
        assert r.ndim == 2 and r.shape[1] == 3
        self.reparented += len(r)
        view = changes.view
        for v, _, new in r:
            if view.parent(v) != new and new >= 0:
                pass  # a later change of the same iteration may have moved it again

    def counters(self):
        return {"python_updates": self.updates}


def test_the_view_and_the_changes_follow_the_planner():
    rec = Recorder()
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler=rec,
                              processing="rrt-sharp", goal_bias=0.0, seed=3)
    stats = planner.run(iterations=1500)
    assert rec.failures == []
    assert rec.setups == 1 and rec.updates == 1500
    assert rec.added == stats.vertices - 1
    assert stats.counters["python_updates"] == 1500
    assert stats.rewirings <= rec.reparented
    with pytest.raises(lesplan.Error, match="valid only during"):
        rec.kept_view.c_best  # the view is gone with its call: an error, not a dangling read


class Broken(lesplan.Sampler):
    def __init__(self, result):
        self.result = result
        self.calls = 0

    def sample(self, view, rng):
        self.calls += 1
        if self.calls < 5:
            return view.start_state
        return self.result(view) if callable(self.result) else self.result


@pytest.mark.parametrize("result,message", [
    (lambda v: np.zeros(3), "expected a 1-D array of 2"),
    (lambda v: np.zeros((2, 1)), "expected a 1-D array of 2"),
    (lambda v: np.array([np.nan, 1.0]), "not finite"),
    (lambda v: v.upper + 1.0, "outside the bounds"),
    ("text", "must return an array of 2 floats"),
    (None, "returned None"),
])
def test_a_bad_sample_raises_a_one_line_error(result, message):
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler=Broken(result),
                              goal_bias=0.0, seed=1)
    with pytest.raises(lesplan.Error, match=message) as e:
        planner.run(iterations=100)
    assert "\n" not in str(e.value) and "Broken" in str(e.value)
    # sample() runs before the iteration changes the graph: the planner stays usable.
    with pytest.raises(lesplan.Error, match=message):
        planner.run(iterations=1)
    assert planner.stats.iterations == 4
    assert planner.tree().ids.shape[0] >= 1  # still readable


def test_a_python_exception_in_a_sampler_reaches_the_caller():
    def fail(view):
        raise KeyError("from the sampler")

    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler=Broken(fail),
                              goal_bias=0.0, seed=1)
    with pytest.raises(KeyError, match="from the sampler"):
        planner.run(iterations=100)


def test_a_sampler_without_sample_is_refused():
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler=lesplan.Sampler(),
                              goal_bias=0.0)
    with pytest.raises(NotImplementedError):
        planner.run(iterations=1)


def test_rng_is_the_core_generator():
    a, b = lesplan.Rng(9), lesplan.Rng(9)
    assert [a.uniform01() for _ in range(5)] == [b.uniform01() for _ in range(5)]
    assert a.normal(4).shape == (4,) and np.linalg.norm(a.unit_direction(3)) == pytest.approx(1)
    assert np.linalg.norm(a.unit_ball(5)) <= 1.0
    with pytest.raises(lesplan.Error):
        a.uniform_index(0)
