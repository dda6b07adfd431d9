# arm.urdf as a MoveIt robot without a problem: the robot of the problem set in set/ (each
# problem brings its scene and request).
type: moveit
name: arm
urdf: arm.urdf
srdf: arm.srdf
group: panda_arm
resolution: 0.01
collision: bullet
