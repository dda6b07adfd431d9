#!/usr/bin/python3
"""Writes the MoveIt-format fixtures of the tests, for the project's Panda
(environments/robot/data/panda.urdf), as MoveIt and MotionBenchMaker write them
(moveit_msgs/PlanningScene and moveit_msgs/MotionPlanRequest YAML):

  equivalence/scene_moveit.yaml, equivalence/scene_lesplan.yaml
      one scene in both formats: the bookcase of the LES paper's Panda experiment, moved and
      turned as one object (an object pose composed with primitive poses), a rotated box, a
      rotated cylinder and a sphere;
  problems/sceneNNNN.yaml, problems/requestNNNN.yaml
      a problem set: the bookcase shifted and its shelves moved per problem (seeded), with the
      start and goal of the LES paper's Panda experiment in the request.

Usage: make_fixtures.py OUT_DIR [--candidates N] [--keep 1,2,5,...]
The committed files: make_fixtures.py tests/data/moveit --candidates 28
  --keep 1,2,3,4,5,6,8,9,10,11,13,14,15,16,17,19,20,21,22,23,25,26,27,28
--keep renumbers the kept candidates 0001, 0002, ... (the committed set keeps the candidates
whose start and goal are free of collision).
"""
import argparse
import math
import os
import random

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
START = [1.794, -1.761, -2.144, -1.568, -0.805, 2.537, 0.808]
GOAL = [1.817, 1.762, -1.196, -1.676, 1.639, 1.871, 0.926]


def quat_from_rpy(r, p, y):
    """URDF convention R = Rz(y) Ry(p) Rx(r), as an (x, y, z, w) quaternion."""
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def rotate(q, v):
    x, y, z, w = qmul(qmul(q, (v[0], v[1], v[2], 0.0)), (-q[0], -q[1], -q[2], q[3]))
    return (x, y, z)


def rpy_from_quat(q):
    x, y, z, w = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return (roll, pitch, yaw)


def fmt(v):
    return "[" + ", ".join(f"{x:.12g}" for x in v) + "]"


def bookcase(shelf_heights):
    """(name, size, centre) of the bookcase's boxes in its own frame."""
    boxes = [(f"shelf_{i}", (0.6, 1.1, 0.02), (0.0, 0.0, z)) for i, z in enumerate(shelf_heights)]
    boxes += [("wall_left", (0.6, 0.02, 1.4), (0.0, 0.55, 0.7)),
              ("wall_right", (0.6, 0.02, 1.4), (0.0, -0.55, 0.7))]
    return boxes


def moveit_scene(name, objects):
    """objects: (id, pose (position, quaternion) or None, [(type, dims, position, quaternion)])."""
    out = [f"name: {name}", "robot_model_name: panda", "fixed_frame_transforms:",
           "  - child_frame_id: world", "    header: {frame_id: panda_link0}",
           "    transform: {translation: [0, 0, 0], rotation: [0, 0, 0, 1]}",
           "robot_state:", "  joint_state:", "    name: [" + ", ".join(JOINTS) + "]",
           "    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]",
           "allowed_collision_matrix:", "  entry_names: [panda_hand, panda_leftfinger]",
           "  entry_values:", "    - [false, true]", "    - [true, false]",
           "world:", "  collision_objects:"]
    for oid, pose, prims in objects:
        out += [f"    - id: {oid}", "      header: {frame_id: world}"]
        if pose is not None:
            out.append(f"      pose: {{position: {fmt(pose[0])}, orientation: {fmt(pose[1])}}}")
        out.append("      primitives:")
        for t, dims, _, _ in prims:
            out.append(f"        - {{type: {t}, dimensions: {fmt(dims)}}}")
        out.append("      primitive_poses:")
        for _, _, p, q in prims:
            # Both position forms appear in the field's files.
            out.append(f"        - position: {{x: {p[0]:.12g}, y: {p[1]:.12g}, z: {p[2]:.12g}}}")
            out.append(f"          orientation: {{x: {q[0]:.12g}, y: {q[1]:.12g}, "
                       f"z: {q[2]:.12g}, w: {q[3]:.12g}}}")
        out.append("      operation: 0")
    return "\n".join(out) + "\n"


def lesplan_obstacle(name, t, dims, position, q):
    rpy = rpy_from_quat(q)
    if t == "box":
        shape = f"type: box, size: {fmt(dims)}"
    elif t == "cylinder":
        shape = f"type: cylinder, length: {dims[0]:.12g}, radius: {dims[1]:.12g}"
    else:
        shape = f"type: sphere, radius: {dims[0]:.12g}"
    return f"  - {{name: {name}, {shape}, centre: {fmt(position)}, rpy: {fmt(rpy)}}}"


def equivalence(out_dir):
    identity = (0.0, 0.0, 0.0, 1.0)
    case_pose = ((0.62, 0.05, 0.0), quat_from_rpy(0.0, 0.0, 0.12))
    case = [("box", size, c, identity) for _, size, c in bookcase([0.2, 0.6, 1.0, 1.4])]
    loose = [("box", (0.1, 0.2, 0.15), (-0.35, 0.3, 0.4), quat_from_rpy(0.3, -0.2, 0.5)),
             ("cylinder", (0.4, 0.05), (-0.2, -0.45, 0.5), quat_from_rpy(1.2, 0.4, 0.0)),
             ("sphere", (0.08,), (0.1, 0.5, 0.9), identity)]
    objects = [("bookcase", case_pose, case), ("loose", None, loose)]
    os.makedirs(os.path.join(out_dir, "equivalence"), exist_ok=True)
    with open(os.path.join(out_dir, "equivalence", "scene_moveit.yaml"), "w") as f:
        f.write("# Written by tests/data/moveit/make_fixtures.py.\n")
        f.write(moveit_scene("equivalence", objects))
    lines = ["# Written by tests/data/moveit/make_fixtures.py: the obstacles of scene_moveit.yaml",
             "# in lesplan's scene format (world frame = panda_link0).", "obstacles:"]
    for i, (t, dims, p, q) in enumerate(case):
        world_p = tuple(a + b for a, b in zip(case_pose[0], rotate(case_pose[1], p)))
        lines.append(lesplan_obstacle(f"bookcase_{i}", t, dims, world_p, qmul(case_pose[1], q)))
    for i, (t, dims, p, q) in enumerate(loose):
        lines.append(lesplan_obstacle(f"loose_{i}", t, dims, p, q))
    with open(os.path.join(out_dir, "equivalence", "scene_lesplan.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")


def request(name):
    out = ["group_name: panda_arm", "allowed_planning_time: 10", "num_planning_attempts: 1",
           "planner_id: RRTConnect", "start_state:", "  joint_state:",
           "    name: [" + ", ".join(JOINTS) + "]", f"    position: {fmt(START)}",
           "goal_constraints:", "  - joint_constraints:"]
    for j, v in zip(JOINTS, GOAL):
        out.append(f"      - {{joint_name: {j}, position: {v:.12g}, tolerance_above: 0.001, "
                   f"tolerance_below: 0.001, weight: 1}}")
    out += ["    position_constraints: []", "    orientation_constraints: []",
            "    visibility_constraints: []",
            "workspace_parameters: {header: {frame_id: world}, min_corner: [-1, -1, -1], "
            "max_corner: [1, 1, 1]}"]
    return f"# {name}: written by tests/data/moveit/make_fixtures.py.\n" + "\n".join(out) + "\n"


def problem_set(out_dir, candidates, keep):
    rng = random.Random(11)
    d = os.path.join(out_dir, "problems")
    os.makedirs(d, exist_ok=True)
    identity = (0.0, 0.0, 0.0, 1.0)
    number = 0
    for k in range(1, candidates + 1):
        dx, dy = rng.uniform(0.0, 0.06), rng.uniform(-0.04, 0.04)
        heights = [0.2 + rng.uniform(0.0, 0.03)] + [z + rng.uniform(-0.05, 0.05)
                                                   for z in (0.6, 1.0, 1.4)]
        yaw = rng.uniform(-0.05, 0.05)
        if keep and k not in keep:
            continue
        number = k if not keep else number + 1
        pose = ((0.65 + dx, dy, 0.0), quat_from_rpy(0.0, 0.0, yaw))
        prims = [("box", size, c, identity) for _, size, c in bookcase(heights)]
        with open(os.path.join(d, f"scene{number:04d}.yaml"), "w") as f:
            f.write(f"# Candidate {k}: written by tests/data/moveit/make_fixtures.py.\n")
            f.write(moveit_scene(f"bookcase_{number:04d}", [("bookcase", pose, prims)]))
        with open(os.path.join(d, f"request{number:04d}.yaml"), "w") as f:
            f.write(request(f"request{number:04d}"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out_dir")
    ap.add_argument("--candidates", type=int, default=24)
    ap.add_argument("--keep", default="")
    a = ap.parse_args()
    keep = {int(x) for x in a.keep.split(",") if x}
    equivalence(a.out_dir)
    problem_set(a.out_dir, a.candidates, keep)


if __name__ == "__main__":
    main()
