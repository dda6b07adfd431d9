# shelf problem 0001 of `lesplan generate-problems --scenario shelf --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [0.05, -0.35325, 0.5422] .. [0.237375, 0.35325, 0.6845] in the frame at [0.4636131434, -0.1333139649, 0] turned -0.28 rad about z
name: shelf_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.196315, 0.900614, 1.911005, -2.93353, 2.725724, 1.159695, -2.349995]
world:
  collision_objects:
    - id: shelf
      header: {frame_id: world}
      pose: {position: [0.4636131434, -0.1333139649, 0], orientation: [0, 0, -0.1395431146, 0.9902159962]}
      primitives:
        - {type: box, dimensions: [0.3165, 0.9065, 0.02]}
        - {type: box, dimensions: [0.3165, 0.9065, 0.02]}
        - {type: box, dimensions: [0.3165, 0.9065, 0.02]}
        - {type: box, dimensions: [0.3165, 0.02, 0.7845]}
        - {type: box, dimensions: [0.3165, 0.02, 0.7845]}
        - {type: box, dimensions: [0.02, 0.9465, 0.7845]}
      primitive_poses:
        - {position: [0.15825, 0, 0.1299], orientation: [0, 0, 0, 1]}
        - {position: [0.15825, 0, 0.4522], orientation: [0, 0, 0, 1]}
        - {position: [0.15825, 0, 0.7745], orientation: [0, 0, 0, 1]}
        - {position: [0.15825, -0.46325, 0.39225], orientation: [0, 0, 0, 1]}
        - {position: [0.15825, 0.46325, 0.39225], orientation: [0, 0, 0, 1]}
        - {position: [0.3265, 0, 0.39225], orientation: [0, 0, 0, 1]}
      operation: 0
