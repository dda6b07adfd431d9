# table-pick problem 0001 of `lesplan generate-problems --scenario table-pick --count 4 --seed 1`
# (problem seed 11400714819323198484, scene draw 1).
# Goal region of panda_hand: box [-0.21655, -0.42095, 0.1821] .. [0.21655, 0.42095, 0.3221] in the frame at [0.570098086, -0.1639341707, 0] turned -0.28 rad about z
name: table-pick_0001
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.022386, -1.326958, 2.255443, -0.151139, 2.888348, 0.972632, 2.456903]
world:
  collision_objects:
    - id: table
      header: {frame_id: world}
      pose: {position: [0.570098086, -0.1639341707, 0], orientation: [0, 0, -0.1395431146, 0.9902159962]}
      primitives:
        - {type: box, dimensions: [0.5331, 0.9419, 0.04]}
        - {type: box, dimensions: [0.04, 0.04, 0.0821]}
        - {type: box, dimensions: [0.04, 0.04, 0.0821]}
        - {type: box, dimensions: [0.04, 0.04, 0.0821]}
        - {type: box, dimensions: [0.04, 0.04, 0.0821]}
      primitive_poses:
        - {position: [0, 0, 0.1021], orientation: [0, 0, 0, 1]}
        - {position: [-0.24655, -0.45095, 0.04105], orientation: [0, 0, 0, 1]}
        - {position: [-0.24655, 0.45095, 0.04105], orientation: [0, 0, 0, 1]}
        - {position: [0.24655, -0.45095, 0.04105], orientation: [0, 0, 0, 1]}
        - {position: [0.24655, 0.45095, 0.04105], orientation: [0, 0, 0, 1]}
      operation: 0
    - id: clutter
      header: {frame_id: world}
      pose: {position: [0.570098086, -0.1639341707, 0], orientation: [0, 0, -0.1395431146, 0.9902159962]}
      primitives:
        - {type: sphere, dimensions: [0.056]}
        - {type: box, dimensions: [0.0497, 0.1004, 0.1064]}
        - {type: box, dimensions: [0.0737, 0.0497, 0.0509]}
        - {type: box, dimensions: [0.0407, 0.0502, 0.0621]}
      primitive_poses:
        - {position: [-0.1198, 0.4009, 0.1781], orientation: [0, 0, 0, 1]}
        - {position: [-0.1794, 0.201, 0.1753], orientation: [0, 0, 0.9835295486, 0.1807474122]}
        - {position: [-0.1966, 0.396, 0.14755], orientation: [0, 0, 0.4710669958, 0.8820974354]}
        - {position: [0.1025, 0.0758, 0.15315], orientation: [0, 0, 0.8522388368, 0.5231529079]}
      operation: 0
