"""lesplan in a notebook: tree() copies by default (a kept slice does not pin the planner), an
interrupted run (an exception or Ctrl-C in a Python sampler, SIGINT during run()) leaves the planner
consistent and usable, and lesplan.plan() plans in one call."""
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import lesplan


def check_tree(planner):
    """The parents form a forest (every parent chain ends at a vertex without a parent, the
    start's first: no cycle), and the best cost is the cost of the best path recomputed from its
    edges."""
    tree = planner.tree()
    stats = planner.stats
    n = stats.vertices
    assert tree.states.shape == (n, planner.environment.dimension)
    assert tree.parents[0] == -1 and np.all((tree.parents >= -1) & (tree.parents < n))
    for v in range(1, n):
        u, steps = v, 0
        while tree.parents[u] >= 0:
            u, steps = tree.parents[u], steps + 1
            assert steps <= n, "cycle through vertex %d" % v
    if stats.solved:
        assert math.isclose(stats.path_cost, stats.best_cost, rel_tol=1e-9)


def test_tree_copies_by_default_so_kept_slices_do_not_pin_the_planner():
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler="informed", seed=2)
    planner.run(iterations=300)
    tree = planner.tree()
    out_cache = [tree.g[:3], tree.states[1:4], tree.lmc]  # what IPython's Out[] would keep
    assert all(a.flags.owndata or a.base.flags.owndata for a in out_cache)
    assert planner.run(iterations=10).iterations == 310
    np.testing.assert_array_equal(out_cache[0], tree.g[:3])


def test_in_ipython_a_displayed_slice_of_the_tree_does_not_stop_later_runs(tmp_path):
    pytest.importorskip("IPython")
    from IPython.core.interactiveshell import InteractiveShell
    shell = InteractiveShell.instance(ipython_dir=str(tmp_path), history_length=0,
                                      colors="NoColor")
    try:
        cells = ["import lesplan",
                 "p = lesplan.Planner(lesplan.Environment('potential-2d'), seed=1)",
                 "p.run(iterations=200).iterations",
                 "p.tree().g[:3]",  # displayed: Out[] keeps the array
                 "p.run(iterations=10).iterations"]
        results = [shell.run_cell(c, store_history=True) for c in cells]
        for cell, r in zip(cells, results):
            assert r.success, (cell, r.error_in_exec)
        assert results[-1].result == 210
        assert len(shell.user_ns["Out"]) >= 2  # the slice is still in the output history
        # copy=False gives views, and a displayed one pins the planner: run() refuses.
        view = shell.run_cell("p.tree(copy=False).g[:3]", store_history=True)
        assert view.success
        refused = shell.run_cell("p.run(iterations=10)", store_history=True)
        assert isinstance(refused.error_in_exec, lesplan.Error)
        assert "tree(copy=True)" in str(refused.error_in_exec)
    finally:
        InteractiveShell.clear_instance()


def test_tree_copy_false_views_pin_the_planner_until_they_are_gone():
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler="informed", seed=2)
    planner.run(iterations=300)
    view = planner.tree(copy=False)
    kept = view.g[:3]  # a slice of a view shares its memory: it pins the planner too
    assert not view.g.flags.writeable and not view.states.flags.owndata
    np.testing.assert_array_equal(view.states, planner.tree().states)
    del view
    with pytest.raises(lesplan.Error, match="tree\\(copy=True\\)"):
        planner.run(iterations=10)
    del kept
    assert planner.run(iterations=10).iterations == 310


class Uniform(lesplan.Sampler):
    """Uniform samples; raises `error` at sample() call `at` (or update() call `at`), once, and
    counts the vertices the updates report."""

    def __init__(self, at=None, error=None, in_update=False):
        self.at, self.error, self.in_update = at, error, in_update
        self.samples = self.updates = self.added = 0

    def _maybe_raise(self, calls):
        if calls == self.at:
            self.error()

    def sample(self, view, rng):
        self.samples += 1
        if not self.in_update:
            self._maybe_raise(self.samples)
        lo, hi = view.lower, view.upper
        return np.array([rng.uniform(lo[i], hi[i]) for i in range(view.dimension)])

    def update(self, changes):
        self.updates += 1
        if self.in_update:
            self._maybe_raise(self.updates)
        self.added += len(changes.added)


def keyboard_interrupt():
    raise KeyboardInterrupt


def value_error():
    raise ValueError("from the sampler")


def bad_sample():
    return None


def planner_with(sampler, env="potential-2d"):
    return lesplan.Planner(lesplan.Environment(env), sampler=sampler, goal_bias=0.0, seed=1)


@pytest.mark.parametrize("error,raised", [(keyboard_interrupt, KeyboardInterrupt),
                                          (value_error, ValueError)])
@pytest.mark.parametrize("in_update", [False, True])
def test_an_exception_in_a_python_sampler_leaves_the_planner_usable(error, raised, in_update):
    sampler = Uniform(at=200, error=error, in_update=in_update)
    planner = planner_with(sampler)
    with pytest.raises(raised):
        planner.run(iterations=1000)
    stats = planner.stats
    # Raised in sample() of iteration 200: 199 iterations done; in update(): 200.
    assert stats.iterations == (200 if in_update else 199)
    # The clock stopped with the run: planning time does not grow while the planner waits.
    time.sleep(0.05)
    assert planner.stats.planning_time == stats.planning_time
    check_tree(planner)
    assert planner.run(iterations=300).iterations == stats.iterations + 300
    check_tree(planner)
    # Every vertex reaches the sampler's update() once: the changes of an update() that raised
    # come again with the next iteration's.
    assert sampler.added == planner.stats.vertices - 1
    # The sampler raised before drawing: the interrupted and resumed runs are bit for bit one
    # uninterrupted run of as many iterations.
    twin = planner_with(Uniform())
    twin.run(iterations=planner.stats.iterations)
    for a, b in zip(planner.tree(), twin.tree()):
        np.testing.assert_array_equal(a, b)


def test_a_bad_sample_raises_and_the_planner_stays_usable():
    class Bad(Uniform):
        def sample(self, view, rng):
            if self.samples == 49:  # call 50 returns None, drawing nothing
                self.samples += 1
                return None
            return super().sample(view, rng)

    planner = planner_with(Bad())
    with pytest.raises(lesplan.Error, match="returned None"):
        planner.run(iterations=100)
    assert planner.stats.iterations == 49
    assert planner.run(iterations=100).iterations == 149
    check_tree(planner)
    twin = planner_with(Uniform())
    twin.run(iterations=149)
    for a, b in zip(planner.tree(), twin.tree()):
        np.testing.assert_array_equal(a, b)


class Slow(Uniform):
    """A Uniform sampler whose calls take a little while, so that a signal lands in a run."""

    def sample(self, view, rng):
        time.sleep(0.0005)
        return super().sample(view, rng)


def test_sigint_from_a_sampler_callback_stops_run_and_the_planner_goes_on():
    def send_sigint():
        os.kill(os.getpid(), signal.SIGINT)

    sampler = Uniform(at=300, error=send_sigint)
    planner = planner_with(sampler)
    with pytest.raises(KeyboardInterrupt):
        planner.run(iterations=100000)
    n = planner.stats.iterations
    assert 299 <= n <= 300
    check_tree(planner)
    assert planner.run(iterations=200).iterations == n + 200
    assert sampler.added == planner.stats.vertices - 1


def test_sigint_from_a_thread_during_run_with_a_python_sampler_and_the_planner_goes_on():
    sampler = Slow()
    planner = planner_with(sampler, "potential-6d")
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        planner.run(seconds=60.0)
    timer.join()
    assert time.monotonic() - t0 < 30.0
    n = planner.stats.iterations
    assert n > 0
    check_tree(planner)
    assert planner.run(iterations=50).iterations == n + 50
    assert sampler.added == planner.stats.vertices - 1


def test_plan_is_a_planner_run_in_one_call():
    result = lesplan.plan(env="potential-2d", sampler="les", processing="rrt-sharp",
                          iterations=1500, seed=3)
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler="les",
                              processing="rrt-sharp", seed=3)
    stats = planner.run(iterations=1500)
    assert result.solved and result.best_cost == stats.best_cost
    assert result.stats.iterations == 1500 and result.stats.vertices == stats.vertices
    np.testing.assert_array_equal(result.path, planner.path())
    np.testing.assert_array_equal(result.trace[:, 1], planner.trace[:, 1])  # costs
    assert result.path.shape[1] == 2 and isinstance(result.planner, lesplan.Planner)
    assert result.planner.run(iterations=10).iterations == 1510  # plans on


def test_plan_takes_environments_by_object_name_and_file(source):
    env = lesplan.Environment("potential-6d", width=3.0)
    a = lesplan.plan(env=env, iterations=300, seed=2)
    b = lesplan.plan(env="potential-6d", env_params={"width": 3.0}, iterations=300, seed=2)
    assert a.best_cost == b.best_cost and a.stats.vertices == b.stats.vertices
    c = lesplan.plan(env_file=str(source / "environments/data/potential-3d-example.yaml"),
                     iterations=50, seed=1)
    assert c.stats.iterations <= 50 and c.path.shape[1] == 3
    r = lesplan.plan(env="potential-2d", sampler=Uniform(), goal_bias=0.0, iterations=200,
                     target_cost=math.inf)
    assert r.stats.iterations == 0  # inf is reached at once: the target stops the run


def test_plan_refuses_unknown_keywords_listing_the_known_ones():
    with pytest.raises(TypeError, match="unknown keyword seconds.*known: .*env,.*time") as e:
        lesplan.plan(env="potential-2d", seconds=1.0)
    assert "\n" not in str(e.value)
    with pytest.raises(TypeError, match="did you mean sampler"):
        lesplan.plan(env="potential-2d", smapler="les", iterations=10)
    with pytest.raises(TypeError, match="give env"):
        lesplan.plan(iterations=10)
    with pytest.raises(TypeError, match="env_params apply to env given by name"):
        lesplan.plan(env=lesplan.Environment("potential-2d"), env_params={"width": 2.0},
                     iterations=10)
    with pytest.raises(lesplan.Error, match="unknown"):
        lesplan.plan(env="potential-2d", sampler="no-such-sampler", iterations=10)
