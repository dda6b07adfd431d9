# A 3-D potential cost-map (LES paper, Section "Numerical experiments", the potential cost-map
# family): C(x) = 1 + amplitude * sum_i exp(-||x - c_i||^2 / width).
# Load with lesplan::loadEnvironmentFile(path).
name: potential-3d-example
type: potential
dimension: 3
bounds: {lower: [0, 0, 0], upper: [10, 10, 10]}
start: [1, 1, 1]
goal: {state: [9, 9, 9], tolerance: 0.0}   # or goal: {lower: [8.5, 8.5, 8.5], upper: [9.5, 9.5, 9.5]}
eta: 0.5                                    # range: the maximum edge length
cost:
  amplitude: 9
  width: 1
  closed_form: true                         # false: numerical Simpson rule, as the paper's code
  centres:
    - [2, 3, 5]
    - [5, 5, 5]
    - [8, 7, 5]
    - [3, 7, 2]
    - [7, 3, 8]
