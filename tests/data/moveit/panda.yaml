# The project's Panda as a MoveIt robot (URDF + SRDF, group panda_arm), without a problem: the
# robot of the problem set in problems/ (each problem brings its scene and request).
type: moveit
name: panda
urdf: ../../../environments/robot/data/panda.urdf
srdf: panda.srdf
group: panda_arm
resolution: 0.01
eta: 1.2
collision: bullet
