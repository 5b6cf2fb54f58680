# expect: expands to more than
a: &a {x: 1, y: 1, z: 1, w: 1, v: 1, u: 1, s: 1, r: 1, q: 1, p: 1}
b: &b {x: *a, y: *a, z: *a, w: *a, v: *a, u: *a, s: *a, r: *a, q: *a, p: *a}
c: &c {x: *b, y: *b, z: *b, w: *b, v: *b, u: *b, s: *b, r: *b, q: *b, p: *b}
d: &d {x: *c, y: *c, z: *c, w: *c, v: *c, u: *c, s: *c, r: *c, q: *c, p: *c}
e: &e {x: *d, y: *d, z: *d, w: *d, v: *d, u: *d, s: *d, r: *d, q: *d, p: *d}
f: &f {x: *e, y: *e, z: *e, w: *e, v: *e, u: *e, s: *e, r: *e, q: *e, p: *e}
g: &g {x: *f, y: *f, z: *f, w: *f, v: *f, u: *f, s: *f, r: *f, q: *f, p: *f}
system: {mass: 1.0, stiffness: 4.0}
simulation: {duration: 1.0, step: 0.01}
