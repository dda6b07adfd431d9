# Scene "shelf" of the LES paper's Panda experiment (Joshi, Hutchinson & Tsiotras, Section "Numerical experiments").
# World frame = Panda base frame, metres; boxes given by full size and centre.
# Four shelves 0.6 x 1.1 x 0.02 at (0.65, 0, z), z = 0.2, 0.6, 1.0, 1.4, and two side walls
# 0.6 x 0.02 x 1.4 at (0.65, +-0.55, 0.7). Padding (0.004) is set in panda-shelf.yaml.
obstacles:
  - {name: shelf_0.2, type: box, size: [0.6, 1.1, 0.02], centre: [0.65, 0.0, 0.2]}
  - {name: shelf_0.6, type: box, size: [0.6, 1.1, 0.02], centre: [0.65, 0.0, 0.6]}
  - {name: shelf_1.0, type: box, size: [0.6, 1.1, 0.02], centre: [0.65, 0.0, 1.0]}
  - {name: shelf_1.4, type: box, size: [0.6, 1.1, 0.02], centre: [0.65, 0.0, 1.4]}
  - {name: wall_left, type: box, size: [0.6, 0.02, 1.4], centre: [0.65, 0.55, 0.7]}
  - {name: wall_right, type: box, size: [0.6, 0.02, 1.4], centre: [0.65, -0.55, 0.7]}
