# yaml-language-server: $schema=../schema/springmass.schema.json
title: "Footbridge with a tuned mass damper: a 2 Hz mode under a walker, peak cut about tenfold"
# One vertical bending mode of a footbridge, as a single modal mass (parameters chosen for
# this example, typical of light steel footbridges; not a particular bridge):
#   modal mass m = 40,000 kg, frequency f = 2.0 Hz (omega_n = 4 pi = 12.566 rad/s),
#   k = m omega_n^2 = 6,316,546.8 N/m, structural damping ratio zeta = 0.5%:
#   c = 2 zeta m omega_n = 5,026.5 N s/m.
# Walking load, first harmonic (Bachmann & Ammann 1987, "Vibrations of Structures Induced by
# Man and Machines", IABSE: dynamic load factor about 0.4 of a 700 N body weight at pacing
# rates near 2 Hz): F = 280 N at 2.0 Hz, in resonance with the bridge.
# Tuned mass damper (Den Hartog's optimum, as in tuned-mass-damper.yaml), mass ratio 2%:
#   m_a = 800 kg, omega_a = omega_n / (1 + mu): k_a = m_a omega_a^2 = 121,425.35 N/m,
#   zeta_a = sqrt(3 mu / (8 (1 + mu)^3)) = 0.08407: c_a = 2 m_a omega_n zeta_a = 1,690.29 N s/m.
# Without the damper the resonant peak is F / (2 zeta k) = 4.43 mm; with it both peaks sit near
# the fixed points' height sqrt(1 + 2 / mu) F / k = 0.45 mm: a factor 2 zeta sqrt(1 + 2/mu) = 0.10.
system:
  chain:
    masses: [40000.0, 800.0]
    springs: [6316546.816697189, 121425.35210875026]
    dampers: [5026.548245743669, 1690.2861025403904]
forcing:
  amplitude: [280.0, 0.0]          # N on the bridge
  frequency: 12.566370614359172    # rad/s (2.0 Hz): the walker in resonance with the bridge
initial:
  displacement: [0, 0]
  velocity: [0, 0]
simulation:
  duration: 60.0
  step: 0.005
  integrator: rk4
sweep:
  reference: 12.566370614359172    # ratio = omega / the bare bridge's omega_n
  ratio: {start: 0.8, stop: 1.2, points: 800, spacing: linear}
