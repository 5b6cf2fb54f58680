title: "Overdamped: x'' + 3x' + 2x = 0 creeps back as 2e^(-t) - e^(-2t), roots -1 and -2"
system:
  mass: 1.0
  damping: 3.0
  stiffness: 2.0
initial:
  displacement: 1.0
  velocity: 0.0
simulation:
  duration: 12.0
  step: 0.01
  integrator: rk4
