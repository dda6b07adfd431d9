# Written by tests/data/moveit/make_fixtures.py: the obstacles of scene_moveit.yaml
# in lesplan's scene format (world frame = panda_link0).
obstacles:
  - {name: bookcase_0, type: box, size: [0.6, 1.1, 0.02], centre: [0.62, 0.05, 0.2], rpy: [0, 0, 0.12]}
  - {name: bookcase_1, type: box, size: [0.6, 1.1, 0.02], centre: [0.62, 0.05, 0.6], rpy: [0, 0, 0.12]}
  - {name: bookcase_2, type: box, size: [0.6, 1.1, 0.02], centre: [0.62, 0.05, 1], rpy: [0, 0, 0.12]}
  - {name: bookcase_3, type: box, size: [0.6, 1.1, 0.02], centre: [0.62, 0.05, 1.4], rpy: [0, 0, 0.12]}
  - {name: bookcase_4, type: box, size: [0.6, 0.02, 1.4], centre: [0.554158285991, 0.59604474972, 0.7], rpy: [0, 0, 0.12]}
  - {name: bookcase_5, type: box, size: [0.6, 0.02, 1.4], centre: [0.685841714009, -0.49604474972, 0.7], rpy: [0, 0, 0.12]}
  - {name: loose_0, type: box, size: [0.1, 0.2, 0.15], centre: [-0.35, 0.3, 0.4], rpy: [0.3, -0.2, 0.5]}
  - {name: loose_1, type: cylinder, length: 0.4, radius: 0.05, centre: [-0.2, -0.45, 0.5], rpy: [1.2, 0.4, 0]}
  - {name: loose_2, type: sphere, radius: 0.08, centre: [0.1, 0.5, 0.9], rpy: [0, 0, 0]}
