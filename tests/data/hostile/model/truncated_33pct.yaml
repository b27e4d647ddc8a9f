format_version: 1
name: tiny
gravity: [0.0, -9.80665, 0.0]
bodies:
  - name: Arm
    mass_kg: 1.5
    inertia: {principal: [0.01, 0.01, 0.002]}