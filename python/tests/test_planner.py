"""lesplan from Python against the C++ core and the lesplan command: modules, environments,
planners (by name and as objects), arrays, the GIL, determinism and errors."""
import csv
import inspect
import json
import math
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import lesplan


def test_modules_list_every_kind_with_parameters():
    m = lesplan.modules()
    assert set(m) == {"environments", "samplers", "growth", "processing", "refinement",
                      "collision"}
    assert {"uniform", "informed", "relevant-region", "les"} <= set(m["samplers"])
    assert {"rrt", "rrt-star", "rrt-sharp"} <= set(m["processing"])
    assert "potential-6d" in m["environments"]
    les = m["samplers"]["les"]
    assert les["description"]
    p = les["params"]["p_les"]
    assert p["type"] == "double" and p["default"] == 0.5 and p["description"]


def test_environment_by_name_with_parameters_and_from_files(source):
    env = lesplan.Environment("potential-6d", width=3.0)
    assert env.name == "potential-6d" and env.dimension == 6
    assert env.start.shape == (6,) and np.all(env.lower < env.upper)
    assert env.state_cost(env.start) > 0
    f = lesplan.Environment.from_file(str(source / "environments/data/potential-3d-example.yaml"))
    assert f.dimension == 3
    robot = lesplan.Environment.from_file(
        str(source / "environments/robot/data/panda-shelf.yaml"))
    assert robot.dimension == 7 and len(robot.coordinates) == 7


def test_moveit_environments_from_a_file_and_from_the_problem_files(source, tmp_path):
    data = source / "tests/data/moveit"
    problems = data / "problems"
    spec = tmp_path / "panda-problem.yaml"
    spec.write_text("\n".join([
        "type: moveit",
        f"urdf: {source / 'environments/robot/data/panda.urdf'}",
        f"srdf: {data / 'panda.srdf'}",
        "group: panda_arm",
        f"scene: {problems / 'scene0001.yaml'}",
        f"request: {problems / 'request0001.yaml'}",
    ]) + "\n")
    from_file = lesplan.Environment.from_file(str(spec))
    direct = lesplan.Environment.from_moveit(
        urdf=str(source / "environments/robot/data/panda.urdf"), srdf=str(data / "panda.srdf"),
        group="panda_arm", scene=str(problems / "scene0001.yaml"),
        request=str(problems / "request0001.yaml"))
    assert from_file.dimension == direct.dimension == 7
    np.testing.assert_array_equal(from_file.start, direct.start)
    planner = lesplan.Planner(direct, sampler="informed", seed=1)
    assert planner.run(iterations=20).iterations == 20


def test_start_state_values_of_fixed_joints_are_ignored_and_listed(source):
    data = source / "tests/data/moveit/fixed-fingers"
    files = dict(urdf=str(data / "arm.urdf"), srdf=str(data / "arm.srdf"), group="panda_arm",
                 scene=str(data / "set/scene0001.yaml"), request=str(data / "set/request0001.yaml"))
    env = lesplan.Environment.from_moveit(**files)
    assert env.ignored_joints == ["panda_finger_joint1", "panda_finger_joint2"]
    assert lesplan.Environment("potential-2d").ignored_joints == []
    with pytest.raises(lesplan.Error, match="declares fixed"):
        lesplan.Environment.from_moveit(**files, strict=True)


def test_planner_by_name_runs_and_reports():
    env = lesplan.Environment("potential-2d")
    planner = lesplan.Planner(env, sampler="les", processing="rrt-sharp", growth="extend",
                              sampler_params={"p_les": 0.5}, seed=1)
    stats = planner.run(iterations=3000)
    assert isinstance(stats, lesplan.Stats) and stats.iterations == 3000 and stats.solved
    assert stats == planner.stats
    path = planner.path()
    assert path.ndim == 2 and path.shape[1] == 2 and path.shape[0] >= 2
    np.testing.assert_array_equal(path[0], env.start)
    segments = np.linalg.norm(np.diff(path, axis=0), axis=1)
    assert np.all(segments <= planner.eta * (1 + 1e-9))
    trace = planner.trace
    assert trace.shape[1] == 2 and trace.shape[0] >= 1
    assert np.all(np.diff(trace[:, 1]) < 0) and trace[-1, 1] == stats.best_cost
    assert math.isclose(stats.path_cost, stats.best_cost, rel_tol=1e-9)
    t = planner.run(seconds=0.2)
    assert t.iterations > 3000 and t.planning_time >= 0.2


def test_tree_arrays_are_the_graph_and_g_lmc_states_are_zero_copy():
    planner = lesplan.Planner(lesplan.Environment("potential-2d"), sampler="informed", seed=2)
    planner.run(iterations=500)
    tree = planner.tree(copy=False)
    n = planner.stats.vertices
    assert tree.ids.shape == (n,) and tree.states.shape == (n, 2)
    assert tree.parents[0] == -1 and np.all(tree.parents >= -1)
    in_tree = np.flatnonzero(tree.parents >= 0)
    assert len(in_tree) > n // 2
    views = (tree.g, tree.lmc, tree.states)
    assert all(not a.flags.writeable and not a.flags.owndata for a in views)
    del views  # a view keeps the planner's memory pinned (run() refuses below while one exists)
    graph = planner.graph
    for v in (0, in_tree[len(in_tree) // 2], in_tree[-1]):
        assert graph.g(v) == tree.g[v] and graph.lmc(v) == tree.lmc[v]
        assert graph.parent(v) == tree.parents[v]
        np.testing.assert_array_equal(graph.state(v), tree.states[v])
    # g along the tree: g(v) = g(parent) + cost of the parent edge.
    v = in_tree[-1]
    edge = dict(graph.neighbors(v))[tree.parents[v]]
    assert math.isclose(tree.g[v], tree.g[tree.parents[v]] + edge, rel_tol=1e-12)
    # run() refuses to move the memory a view still shows; copies are free to keep.
    with pytest.raises(lesplan.Error, match="tree\\(copy=True\\)"):
        planner.run(iterations=10)
    kept = planner.tree()  # copies by default
    assert kept.states.flags.owndata and kept.g.flags.owndata and kept.lmc.flags.owndata
    del tree
    planner.run(iterations=10)
    assert kept.states.shape == (n, 2)


def read_tree_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))[1:]
    a = np.array([[float(x) for x in r] for r in rows])
    return a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4:]


@pytest.mark.parametrize("env,sampler,processing", [("potential-2d", "les", "rrt-sharp"),
                                                    ("potential-6d", "informed", "rrt-star")])
def test_a_run_from_python_is_bit_for_bit_the_command_line_run(cli, tmp_path, env, sampler,
                                                               processing):
    out = tmp_path / "cli"
    subprocess.run([cli, "plan", "--env", env, "--sampler", sampler, "--processing", processing,
                    "--iterations", "1500", "--time", "1000", "--seed", "5", "--quiet",
                    "--out", str(out)], check=True)
    planner = lesplan.Planner(lesplan.Environment(env), sampler=sampler, processing=processing,
                              seed=5)
    stats = planner.run(iterations=1500)
    ids, parents, g, lmc, states = read_tree_csv(out / "tree.csv")
    tree = planner.tree(copy=True)
    np.testing.assert_array_equal(tree.ids, ids)
    np.testing.assert_array_equal(tree.parents, parents)
    np.testing.assert_array_equal(tree.g, g)  # %.17g text reads back to the same double
    np.testing.assert_array_equal(tree.lmc, lmc)
    np.testing.assert_array_equal(tree.states, states)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["best_cost"] == (stats.best_cost if stats.solved else None)
    assert summary["rewirings"] == stats.rewirings and summary["edges"] == stats.edges


def test_same_seed_same_tree_and_another_seed_another():
    env = lesplan.Environment("potential-2d")

    def tree(seed):
        p = lesplan.Planner(env, sampler="les", seed=seed)
        p.run(iterations=1000)
        return p.tree(copy=True)

    a, b, c = tree(3), tree(3), tree(4)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert a.states.shape != c.states.shape or not np.array_equal(a.states, c.states)


def test_modules_as_objects_give_the_same_run_as_by_name():
    env = lesplan.Environment("potential-2d")
    by_name = lesplan.Planner(env, sampler="les", sampler_params={"p_les": 0.25},
                              processing="rrt-star", growth="extend", seed=7)
    as_objects = lesplan.Planner(env, sampler=lesplan.sampler("les", p_les=0.25),
                                 processing=lesplan.processing("rrt-star"),
                                 growth=lesplan.growth("extend"), seed=7)
    by_name.run(iterations=800)
    as_objects.run(iterations=800)
    for x, y in zip(by_name.tree(copy=True), as_objects.tree(copy=True)):
        np.testing.assert_array_equal(x, y)
    spent = lesplan.sampler("informed")
    lesplan.Planner(env, sampler=spent)
    with pytest.raises(lesplan.Error, match="belongs to a planner already"):
        lesplan.Planner(env, sampler=spent)


def test_refinement_by_name_and_as_an_object():
    env = lesplan.Environment("potential-2d")
    p = lesplan.Planner(env, sampler="les", refinement="shortcut+relax",
                        refinement_params={"relax.sweeps": 10}, seed=1)
    s = p.run(iterations=1500)
    assert s.refinement["calls"] >= 1 and s.best_cost <= s.best_unrefined_cost
    q = lesplan.Planner(env, sampler="les", refinement=lesplan.refinement("shortcut"), seed=1)
    assert q.run(iterations=500).iterations == 500


def test_run_releases_the_gil():
    planner = lesplan.Planner(lesplan.Environment("potential-6d"), sampler="les", seed=1)
    worker = threading.Thread(target=planner.run, kwargs={"seconds": 1.0})
    ticks = 0
    worker.start()
    time.sleep(0.05)
    while worker.is_alive():
        ticks += 1
        sum(range(100))
    worker.join()
    assert planner.stats.planning_time >= 1.0
    assert ticks > 1000, ticks  # the main thread ran Python code while the planner planned
    with pytest.raises(lesplan.Error, match="already running"):
        t = threading.Thread(target=planner.run, kwargs={"seconds": 0.5})
        t.start()
        time.sleep(0.1)
        try:
            planner.run(iterations=1)
        finally:
            t.join()


def test_the_planner_cannot_be_read_while_it_plans():
    planner = lesplan.Planner(lesplan.Environment("potential-6d"), seed=1)
    t = threading.Thread(target=planner.run, kwargs={"seconds": 0.5})
    t.start()
    time.sleep(0.1)
    try:
        with pytest.raises(lesplan.Error, match="is running"):
            planner.tree()
        with pytest.raises(lesplan.Error, match="is running"):
            planner.stats
    finally:
        t.join()
    assert planner.stats.iterations > 0


def cli_error(cli, *args):
    r = subprocess.run([cli, *args], capture_output=True, text=True)
    assert r.returncode == 2
    return r.stderr.strip().removeprefix("lesplan: error: ")


def test_errors_carry_the_core_s_one_line_message(cli):
    env = lesplan.Environment("potential-2d")
    with pytest.raises(lesplan.Error) as e:
        lesplan.Planner(env, sampler="nope")
    assert str(e.value) == cli_error(cli, "plan", "--sampler", "nope", "--quiet")
    assert "\n" not in str(e.value) and "les" in str(e.value)
    with pytest.raises(lesplan.Error) as e:
        lesplan.Planner(env, sampler="les", sampler_params={"p_les": 2.0})
    assert str(e.value) == cli_error(cli, "plan", "--sampler", "les", "--sampler-param",
                                     "p_les=2.0", "--quiet")
    with pytest.raises(lesplan.Error) as e:
        lesplan.Environment("nowhere")
    assert str(e.value) == cli_error(cli, "plan", "--env", "nowhere", "--quiet")
    with pytest.raises(lesplan.Error):
        lesplan.Environment.from_file("/no/such/file.yaml")


def test_bad_arguments_raise_and_never_crash():
    env = lesplan.Environment("potential-2d")
    with pytest.raises(lesplan.Error, match="NaN|nan"):
        lesplan.Planner(env, sampler="les", sampler_params={"p_les": float("nan")})
    with pytest.raises(lesplan.Error):
        lesplan.Planner(env, eta=float("nan"))
    with pytest.raises(lesplan.Error):
        lesplan.Planner(env, eta=-1.0)
    with pytest.raises(lesplan.Error):
        lesplan.Planner(env, goal_bias=1.5)
    with pytest.raises(lesplan.Error, match="unknown growth"):
        lesplan.Planner(env, growth="nope")
    with pytest.raises(lesplan.Error, match="unknown processing"):
        lesplan.Planner(env, processing="nope")
    with pytest.raises(lesplan.Error, match="unknown collision"):
        lesplan.Planner(env, collision="nope")
    with pytest.raises(lesplan.Error, match="must be a bool, int, float or str"):
        lesplan.Planner(env, sampler="les", sampler_params={"p_les": [1]})
    with pytest.raises(lesplan.Error, match="expected a 1-D array of 2"):
        env.state_cost([1.0, 2.0, 3.0])
    with pytest.raises(lesplan.Error):
        env.state_cost([1.0, float("nan")])
    with pytest.raises(TypeError):
        lesplan.Planner(env, sampler=42)
    planner = lesplan.Planner(env, seed=1)
    with pytest.raises(lesplan.Error, match="budget"):
        planner.run()
    with pytest.raises(lesplan.Error, match="seconds must be positive"):
        planner.run(seconds=float("nan"))
    with pytest.raises(lesplan.Error, match="iterations must be >= 1"):
        planner.run(iterations=0)
    with pytest.raises(lesplan.Error, match="does not exist"):
        planner.graph.g(10**6)
    with pytest.raises(lesplan.Error, match="does not exist"):
        planner.graph.state(-1)
    assert planner.run(iterations=5).iterations == 5  # still usable


def test_ctrl_c_stops_run_between_iterations_and_the_planner_goes_on():
    planner = lesplan.Planner(lesplan.Environment("potential-6d"), sampler="les", seed=1)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        planner.run(seconds=60.0)
    timer.join()
    assert time.monotonic() - t0 < 10.0
    n = planner.stats.iterations
    assert n > 0
    assert planner.run(iterations=10).iterations == n + 10


def test_scene_fields_that_are_ignored_are_listed_as_warnings(source, tmp_path):
    data = source / "tests/data/moveit"
    problems = data / "arm-sets/shelf"
    scene = (problems / "scene0001.yaml").read_text()
    padded = tmp_path / "scene.yaml"
    padded.write_text(scene.replace(
        "\nworld:", "\nlink_padding: [{link_name: panda_link3, padding: 0.02}]\nworld:", 1))
    files = dict(urdf=str(source / "environments/robot/data/panda.urdf"),
                 srdf=str(data / "panda.srdf"), group="panda_arm",
                 request=str(problems / "request0001.yaml"))
    env = lesplan.Environment.from_moveit(**files, scene=str(padded))
    assert len(env.warnings) == 1 and "link_padding" in env.warnings[0]
    assert lesplan.Environment.from_moveit(**files, scene=str(problems / "scene0001.yaml")).warnings == []


def test_pipeline_settings_are_keywords_with_the_declared_defaults():
    declared = {name: default for name, default, _, _ in lesplan._lesplan._pipeline_settings()}
    assert declared["eta"] is None and declared["seed"] == 1
    for function in (lesplan.Planner.__init__, lesplan.plan):
        parameters = inspect.signature(function).parameters
        for name, default in declared.items():
            assert parameters[name].default == default, (function, name)
    assert "nearest_index" in lesplan.Planner.__doc__
    env = lesplan.Environment("potential-2d")
    with pytest.raises(TypeError, match="nearest_indx"):
        lesplan.Planner(env, nearest_indx="brute-force")
    with pytest.raises(lesplan.Error, match="must be one of bucket-kd-tree"):
        lesplan.Planner(env, nearest_index="fast")
    with pytest.raises(lesplan.Error, match="unknown parameter 'sweeps'"):
        lesplan.Planner(env, refinement_params={"sweeps": 3})  # "none" has none
    big = lesplan.Planner(env, seed=2**64 - 1, eta=0.1)
    assert big.seed == 2**64 - 1 and big.eta == 0.1
    # Every nearest-neighbour structure gives the same graph (speed only).
    trees = [lesplan.Planner(env, sampler="les", seed=4, nearest_index=index)
             for index in ("bucket-kd-tree", "nanoflann", "brute-force")]
    for planner in trees:
        planner.run(iterations=400)
    for planner in trees[1:]:
        assert np.array_equal(planner.tree().states, trees[0].tree().states)
        assert np.array_equal(planner.tree().parents, trees[0].tree().parents)


def test_a_pose_goal_from_python_is_reached(source):
    data = source / "tests/data/moveit"
    files = dict(urdf=str(source / "environments/robot/data/panda.urdf"),
                 srdf=str(data / "panda.srdf"), group="panda_arm",
                 scene=str(data / "scene0001.yaml"))
    pose = ("panda_hand", [0.218, -0.5606, 0.3092, 0.825448, -0.564478, 0.0, 0.0])
    env = lesplan.Environment.from_moveit(**files, goal_pose=pose, collision="spheres",
                                          position_tolerance=1e-3)
    planner = lesplan.Planner(env, growth="connect", seed=2)
    planner.run(seconds=30, iterations=200)
    path = planner.path()
    assert len(path) >= 2
    assert env.goal_distance(path[-1]) == 0.0  # the reached state meets the pose
    nearest = lesplan.Environment.from_moveit(**files, goal_pose=pose, collision="spheres",
                                              pose_goal_mode="nearest-ik",
                                              nearest_ik_solutions=8)
    assert nearest.dimension == 7
    with pytest.raises(lesplan.Error, match="quaternion is zero"):
        lesplan.Environment.from_moveit(**files, goal_pose=("panda_hand", [0, 0, 0, 0, 0, 0, 0]))
    with pytest.raises(lesplan.Error, match="position_tolerance must be finite and > 0"):
        lesplan.Environment.from_moveit(**files, goal_pose=pose, position_tolerance=-1.0)
    with pytest.raises(lesplan.Error, match="apply to goal_pose only"):
        lesplan.Environment.from_moveit(**files, orientation_tolerance=0.1)
