# The published 2-D demo: a point robot in [-5, 5]^2 from (0, 0) to (0, 4) with boxes between.
# Layout (defined for lesplan): two staggered walls that force an S-shaped path,
#   wall A: [-2.0, 1.0] x [1.0, 1.5]  (open on the right of the start)
#   wall B: [-1.0, 2.0] x [2.5, 3.0]  (open on the left of the goal)
# and a small box C: [2.5, 3.5] x [0.0, 1.0] that narrows the right-hand gap around wall A.
# The straight segment start-goal crosses both walls; the optimal path passes the right end of A
# (x = 1) and then the left end of B (x = -1).
type: point
name: boxes-2d
bounds: {lower: [-5, -5], upper: [5, 5]}
obstacles:
  - {type: box, lower: [-2.0, 1.0], upper: [1.0, 1.5]}
  - {type: box, lower: [-1.0, 2.5], upper: [2.0, 3.0]}
  - {type: box, lower: [2.5, 0.0], upper: [3.5, 1.0]}
resolution: 0.01
start: [0, 0]
goal: [0, 4]
eta: 0.5
collision: cgal
