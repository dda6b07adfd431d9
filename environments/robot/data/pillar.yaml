# Scene "pillar" of the LES paper's Baxter experiment (Joshi, Hutchinson & Tsiotras, Section "Numerical experiments").
# One box 0.2 x 0.8 x 0.5 centred at (0.5, 0, 1.1) in the Baxter base frame (metres).
# Kept as published: a base-frame z of 0.17 (published centre read in a world frame with the base
# 0.93 m up) was tested and does not block the straight start-goal segment either (see
# baxter-pillar.yaml).
# Padding (0.04) is set in baxter-pillar.yaml. The torso, head and pedestal are links of the URDF.
obstacles:
  - {name: pillar, type: box, size: [0.2, 0.8, 0.5], centre: [0.5, 0.0, 1.1]}
