# shelf problem 0002 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.3222, 0.6193] .. [0.2589, 0.3222, 0.8181] in the frame at [0.5262883124, 0.01084307307, 0] turned 0.0206 rad about z
name: shelf_0002
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.21338, 0.199972, 0.196583, -1.262728, 2.115553, 2.231672, 2.607432]
world:
  collision_objects:
    - id: shelf
      header: {frame_id: world}
      pose: {position: [0.5262883124, 0.01084307307, 0], orientation: [0, 0, 0.01029981788, 0.9999469555]}
      primitives:
        - {type: box, dimensions: [0.3452, 0.8444, 0.02]}
        - {type: box, dimensions: [0.3452, 0.8444, 0.02]}
        - {type: box, dimensions: [0.3452, 0.8444, 0.02]}
        - {type: box, dimensions: [0.3452, 0.02, 0.9181]}
        - {type: box, dimensions: [0.3452, 0.02, 0.9181]}
        - {type: box, dimensions: [0.02, 0.8844, 0.9181]}
      primitive_poses:
        - {position: [0.1726, 0, 0.1505], orientation: [0, 0, 0, 1]}
        - {position: [0.1726, 0, 0.5293], orientation: [0, 0, 0, 1]}
        - {position: [0.1726, 0, 0.9081], orientation: [0, 0, 0, 1]}
        - {position: [0.1726, -0.4322, 0.45905], orientation: [0, 0, 0, 1]}
        - {position: [0.1726, 0.4322, 0.45905], orientation: [0, 0, 0, 1]}
        - {position: [0.3552, 0, 0.45905], orientation: [0, 0, 0, 1]}
      operation: 0
