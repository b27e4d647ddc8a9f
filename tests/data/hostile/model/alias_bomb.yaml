a: &a [x, x, x, x, x, x, x, x, x]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
j: &j [*i, *i, *i, *i, *i, *i, *i, *i, *i]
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
