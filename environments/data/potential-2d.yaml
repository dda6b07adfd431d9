# The LES paper's potential-2d experiment as a file (identical to the registered "potential-2d").
name: potential-2d-file
type: potential
dimension: 2
bounds: {lower: [0, 0], upper: [10, 10]}
start: [1, 1]
goal: {state: [9, 9], tolerance: 0.0}
eta: 0.4
cost:
  amplitude: 9
  width: 1
  centres: [[2, 3], [2, 7], [5, 3], [5, 7], [8, 3], [8, 7]]
