# expect: [base] needs every mass held to the ground by a spring
system:
  mass: [[1.0, 0.0], [0.0, 1.0]]
  stiffness: [[10.0, -10.0], [-10.0, 10.0]]
base:
  acceleration: {type: harmonic, amplitude: 1.0, frequency: 2.0}
simulation: {duration: 1.0, step: 0.01}
