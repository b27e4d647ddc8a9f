# DoublePendulum3D: OpenSim's double 3-D pendulum (opensim-core, testJointReactions), written
# by hand in girdle's model format from the numbers of DoublePendulum3D.osim in this folder
# (OpenSim 2.2 format, Version="20200"). "osim:N" is a line of that file.
#
# Frames. Both OpenSim body frames have their origin at the centre of mass (<mass_center>
# 0 0 0, osim:72 and osim:209), so they are also girdle's body frames. The reference pose
# below is the pose with both coordinates zero (r1_z = r2_x = 0; not OpenSim's
# <default_value>s, osim:94 and osim:231). Then each joint's parent and child frames
# coincide and no joint frame is rotated (<orientation_in_parent> and <orientation> are
# 0 0 0, osim:84, 86, 221, 223):
#   pin1: pivot at ground (0,0,0); rod1 origin = pivot - (0, 0.5, 0) = (0, -0.5, 0);
#   pin2: pivot at rod1's origin (<location_in_parent> 0 0 0, osim:220), i.e. (0, -0.5, 0)
#         in ground; rod2 origin = pivot - (0, 0.5, 0) = (0, -1.0, 0).
# A pose with coordinate θ turns the child by θ about the joint axis (fixed in the parent)
# through the pivot: OpenSim's CustomJoint map X_P_C = (Rot(θ, axis), 0).
format_version: 1
name: DoublePendulum3D
gravity: [0.0, -9.80665, 0.0]          # <gravity> osim:14 (m/s², ground frame)
bodies:
  - name: rod1
    mass_kg: 0.75                       # <mass> osim:71
    inertia:                            # <inertia_xx..inertia_yz> osim:73-78 (about the COM)
      principal: [0.025, 0.025, 0.025]
    position_m: [0.0, -0.5, 0.0]
    axes:
      x: [1.0, 0.0, 0.0]
      y: [0.0, 1.0, 0.0]
      z: [0.0, 0.0, 1.0]
    landmarks:
      pin1: [0.0, 0.5, 0.0]             # pin1 child frame origin (pin1/rod1_offset), <location> osim:85
      pin2: [0.0, 0.0, 0.0]             # pin2 parent frame origin, <location_in_parent> osim:220
  - name: rod2
    mass_kg: 1.25                       # <mass> osim:208
    inertia:                            # <inertia_xx..inertia_yz> osim:210-215 (about the COM)
      principal: [0.025, 0.025, 0.025]
    position_m: [0.0, -1.0, 0.0]
    axes:
      x: [1.0, 0.0, 0.0]
      y: [0.0, 1.0, 0.0]
      z: [0.0, 0.0, 1.0]
    landmarks:
      pin2: [0.0, 0.5, 0.0]             # pin2 child frame origin (pin2/rod2_offset), <location> osim:222
joints:
  # CustomJoint pin1 (osim:81), parent ground (osim:82): rotation1 = LinearFunction 1 0 of
  # r1_z (osim:108-115) about <axis> 0 0 1 (osim:115); the other axes are Constant 0.
  - name: pin1
    type: revolute
    parent: ground
    child: rod1
    parent_point: [0.0, 0.0, 0.0]       # <location_in_parent> osim:83, ground frame
    child_point: pin1
    parent_axis: [0.0, 0.0, 1.0]        # in ground axes
    child_axis: [0.0, 0.0, 1.0]         # in rod1 axes
  # CustomJoint pin2 (osim:218), parent rod1 (osim:219): rotation1 = LinearFunction 1 0 of
  # r2_x (osim:245-252) about <axis> 1 0 0 (osim:252) of rod1's joint frame; the other axes
  # (including rotation3's 0 0 -1, osim:270) are Constant 0.
  - name: pin2
    type: revolute
    parent: rod1
    child: rod2
    parent_point: pin2
    child_point: pin2
    parent_axis: [1.0, 0.0, 0.0]        # in rod1 axes
    child_axis: [1.0, 0.0, 0.0]         # in rod2 axes
