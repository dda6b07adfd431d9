# box problem 0001 of `lesplan generate-problems --scenario box --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 2).
# Goal region of panda_hand: box [-0.11615, -0.1426, 0.03] .. [0.11615, 0.1426, 0.2067] in the frame at [0.5526815069, -0.3273468679, 0.1869] turned -0.7382 rad about z
name: box_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.262775, -1.458368, 1.653915, -0.834281, 1.388068, 1.613603, 0.363389]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5375511252, -0.3389676058, 0], orientation: [0, 0, -0.2776047868, 0.960695364]}
      primitives:
        - {type: box, dimensions: [0.6763, 1.0842, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.1469]}
        - {type: box, dimensions: [0.04, 0.04, 0.1469]}
        - {type: box, dimensions: [0.04, 0.04, 0.1469]}
        - {type: box, dimensions: [0.04, 0.04, 0.1469]}
      primitive_poses:
        - {position: [0, 0, 0.1669], orientation: [0, 0, 0, 1]}
        - {position: [-0.31815, -0.5221, 0.07345], orientation: [0, 0, 0, 1]}
        - {position: [-0.31815, 0.5221, 0.07345], orientation: [0, 0, 0, 1]}
        - {position: [0.31815, -0.5221, 0.07345], orientation: [0, 0, 0, 1]}
        - {position: [0.31815, 0.5221, 0.07345], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: box
      header: {frame_id: world}
      pose: {position: [0.5526815069, -0.3273468679, 0.1869], orientation: [0, 0, -0.360776191, 0.9326524219]}
      primitives:
        - {type: box, dimensions: [0.3123, 0.3652, 0.01]}
        - {type: box, dimensions: [0.3123, 0.01, 0.2067]}
        - {type: box, dimensions: [0.01, 0.3452, 0.2067]}
        - {type: box, dimensions: [0.3123, 0.01, 0.2067]}
        - {type: box, dimensions: [0.01, 0.3452, 0.2067]}
      primitive_poses:
        - {position: [0, 0, 0.005], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.1776, 0.10335], orientation: [0, 0, 0, 1]}
        - {position: [-0.15115, 0, 0.10335], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.1776, 0.10335], orientation: [0, 0, 0, 1]}
        - {position: [0.15115, 0, 0.10335], orientation: [0, 0, 0, 1]}
      operation: 0
