format_version: 1
name: tiny
gravity: [0.0, -9.80665, 0.0]
bodies:
  - name: Arm
    mass_kg: 1.5
    inertia: {principal: [0.01, 0.01, 0.002]}
    position_m: [0, -0.2, 0]
    axes:
      x: [1, 0, 0]
      y: [0, 1, 0]
      z: [0, 0, 1]
    landmarks:
      top: [0, 0.2, 0]
      bottom: [0, -0.2, 0]
joints:
  - name: shoulder
    type: spherical
    parent: ground
    parent_point: [0, 0, 0]
    child: Arm
    child_point: top
