# The fixture arm (lesplan_test_description, found through package_paths) swinging around a post
# from one side to the other; used by tests/robot (lesplan plan --env-file).
type: robot
name: lesplan-test-arm
package_paths: [.]
robot:
  urdf: package://lesplan_test_description/urdf/lesplan_test_arm.urdf
  joints: [joint1, joint2, joint3]
scene:
  obstacles:
    - {name: post, type: box, size: [0.1, 0.1, 1.0], centre: [0.38, 0, 0.5]}
padding: 0.01
resolution: 0.05
start: [-1.2, 0.9, 0.6]
goal: [1.2, 0.9, 0.6]
eta: 0.5
collision: bullet
