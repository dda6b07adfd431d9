# table-pick problem 0004 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 8709371129873690709, scene draw 1).
# Goal region of panda_hand: box [-0.28975, -0.366, 0.2635] .. [0.28975, 0.366, 0.4035] in the frame at [0.5609900795, 0.2246522217, 0] turned 0.3809 rad about z
name: table-pick_0004
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.610896, -0.12938, -0.229806, -2.288952, 1.82366, 1.981172, -2.695187]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.5609900795, 0.2246522217, 0], orientation: [0, 0, 0.1893007777, 0.9819191492]}
      primitives:
        - {type: box, dimensions: [0.6795, 0.832, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
        - {type: box, dimensions: [0.04, 0.04, 0.1635]}
      primitive_poses:
        - {position: [0, 0, 0.1835], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, -0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [-0.31975, 0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, -0.396, 0.08175], orientation: [0, 0, 0, 1]}
        - {position: [0.31975, 0.396, 0.08175], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: clutter
      header: {frame_id: world}
      pose: {position: [0.5609900795, 0.2246522217, 0], orientation: [0, 0, 0.1893007777, 0.9819191492]}
      primitives:
        - {type: box, dimensions: [0.1176, 0.0574, 0.1047]}
        - {type: box, dimensions: [0.0614, 0.085, 0.1018]}
        - {type: box, dimensions: [0.0559, 0.0818, 0.0515]}
        - {type: sphere, dimensions: [0.0377]}
        - {type: cylinder, dimensions: [0.1825, 0.0308]}
        - {type: sphere, dimensions: [0.0416]}
        - {type: cylinder, dimensions: [0.067, 0.0357]}
        - {type: sphere, dimensions: [0.0548]}
      primitive_poses:
        - {position: [-0.2358, 0.2297, 0.25585], orientation: [0, 0, 0.2512776194, 0.9679150572]}
        - {position: [-0.2679, -0.2008, 0.2544], orientation: [0, 0, 0.999043282, 0.04373237494]}
        - {position: [-0.0889, 0.0687, 0.22925], orientation: [0, 0, 0.9872994602, 0.1588703117]}
        - {position: [-0.0143, -0.2595, 0.2412], orientation: [0, 0, 0, 1]}
        - {position: [0.2515, -0.1249, 0.29475], orientation: [0, 0, 0.06749863992, 0.9977193662]}
        - {position: [0.0458, 0.3541, 0.2451], orientation: [0, 0, 0, 1]}
        - {position: [0.0751, -0.1463, 0.237], orientation: [0, 0, 0.6750260429, 0.7377939017]}
        - {position: [-0.2777, -0.2782, 0.2583], orientation: [0, 0, 0, 1]}
      operation: 0
