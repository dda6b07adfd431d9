# cage problem 0002 of `lesplan generate-problems --scenario cage --count 4 --seed 1`
# (problem seed 4354685564936845355, scene draw 1).
# Goal region of panda_hand: box [-0.5903, -0.5903, 0.05] .. [0.5903, 0.5903, 0.9937] in the frame at [0, 0, 0] turned 0.7108 rad about z
# Start region of panda_hand: box [-0.5903, -0.5903, 0.05] .. [0.5903, 0.5903, 0.9937] in the frame at [0, 0, 0] turned 0.7108 rad about z
name: cage_0002
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.976056, -1.529059, 2.047112, -2.69488, -1.011216, 1.059287, -1.507264]
world:
  collision_objects:
    - id: cage
      header: {frame_id: world}
      pose: {position: [0, 0, 0], orientation: [0, 0, 0.347965396, 0.9375073777]}
      primitives:
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [0.023, 0.023, 1.0552]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [1.3036, 0.023, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
        - {type: box, dimensions: [0.023, 1.3036, 0.023]}
      primitive_poses:
        - {position: [0.6518, -0.2729, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0.6518, -0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0.6518, 0, 0.6539], orientation: [0, 0, 0, 1]}
        - {position: [0.6518, 0, 0.3661], orientation: [0, 0, 0, 1]}
        - {position: [0.6518, 0, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, -0.0833, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, 0.3751, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, 0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, 0, 0.3333], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, 0, 0.6423], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, 0, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [0.3107, 0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0.6518, 0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6518, 0.3317], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6518, 0.556], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.6518, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [-0.0426, -0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0.1359, -0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [-0.6518, -0.6518, 0.5276], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6518, 0.6142], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.6518, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.2963, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [0, -0.3714, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [0.0406, 0, 1.0552], orientation: [0, 0, 0, 1]}
        - {position: [0.0626, 0, 1.0552], orientation: [0, 0, 0, 1]}
      operation: 0
