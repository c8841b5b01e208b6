# x'' + 0.5 x' + 4 x = f, f = 0.3 + 1.2 sin(3 t + 0.4) + 0.5 sin(-3 t + 0.2),
# from rest, for test_analysis_steady_phase.  With H = 1/(4 - 9 + 1.5 j)
# the steady x is the sine of phasor H (1.2 e^(0.4 j) + 0.5 e^((pi - 0.2) j))
# (sin(-3t + 0.2) = sin(3t + pi - 0.2)), plus the static 0.3/4 that
# freqresp --steady leaves out (biases ignored); v = x' has 3j times it.
simulation:
  stop: 60
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  backwards: {type: sine, amplitude: 0.5, frequency: -3, phase: 0.2}   # first on purpose
  drive: {type: sine, amplitude: 1.2, frequency: 3, phase: 0.4, bias: 0.3}
  force: {type: sum, signs: "++--"}
  damper: {type: gain, gain: 0.5}
  spring: {type: gain, gain: 4}
  v: {type: integrator}
  x: {type: integrator}
  sc: {type: scope, inputs: 2}
connections:
  - {from: drive, to: force.1}
  - {from: backwards, to: force.2}
  - {from: damper, to: force.3}
  - {from: spring, to: force.4}
  - {from: force, to: v}
  - {from: v, to: [x, damper, sc.2]}
  - {from: x, to: [spring, sc.1]}
