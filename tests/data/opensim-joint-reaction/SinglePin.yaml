# SinglePin: OpenSim's single 3-D pendulum (opensim-core, testJointReactions), written by
# hand in girdle's model format from the numbers of SinglePin.osim in this folder (OpenSim
# 1.9.2 format, Version="10902"). "osim:N" is a line of that file.
#
# Frames. OpenSim's rod1 body frame has its origin at the centre of mass (<mass_center>
# 0 0 0, osim:45), so it is also girdle's rod1 body frame. The reference pose below is the
# pose with the coordinate r1_z = 0 (not OpenSim's <default_value>): then the joint's
# parent frame (ground at <location_in_parent> 0 0 0, osim:56, no rotation, osim:57) and
# its child frame (rod1 at <location> 0 0.5 0, osim:58, no rotation, osim:59) coincide, so
# rod1's origin is at (0, -0.5, 0) with axes parallel to ground's. A pose with r1_z = θ is
# rod1 turned by θ about the pin axis through the pivot: OpenSim's CustomJoint map
# X_P_C = (Rot(θ, axis), 0).
format_version: 1
name: SinglePin
gravity: [0.0, -9.80665, 0.0]          # <gravity> osim:13 (m/s², ground frame)
bodies:
  - name: rod1
    mass_kg: 0.75                       # <mass> osim:44
    inertia:                            # <inertia_xx..inertia_yz> osim:46-51 (about the COM)
      principal: [0.025, 0.025, 0.025]
    position_m: [0.0, -0.5, 0.0]        # pivot (0,0,0) minus the child <location>, at r1_z = 0
    axes:                               # <orientation> 0 0 0: rod1 axes = ground axes at r1_z = 0
      x: [1.0, 0.0, 0.0]
      y: [0.0, 1.0, 0.0]
      z: [0.0, 0.0, 1.0]
    landmarks:
      pin1: [0.0, 0.5, 0.0]             # origin of the child joint frame rod1_offset, osim:58
joints:
  # CustomJoint pin1 (osim:54), parent ground (osim:55). Its SpatialTransform has one
  # non-constant axis: rotation1, LinearFunction 1 0 of r1_z (osim:81-88) about <axis>
  # 0 0 1 (osim:88) of the parent frame; the other five axes are Constant 0. In girdle
  # terms a hinge about z through the common origin of the two joint frames.
  - name: pin1
    type: revolute
    parent: ground
    child: rod1
    parent_point: [0.0, 0.0, 0.0]       # <location_in_parent> osim:56, ground frame
    child_point: pin1
    parent_axis: [0.0, 0.0, 1.0]        # rotation1 <axis>, in ground axes
    child_axis: [0.0, 0.0, 1.0]         # the same axis in rod1 axes (the joint frames are not rotated)
