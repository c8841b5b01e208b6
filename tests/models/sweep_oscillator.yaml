# A damped oscillator driven by a sine, from rest:
#   m x'' + c x' + k x = A sin(w t)
# Its steady amplitude is |G(jw)| A = A / sqrt((k - m w^2)^2 + (c w)^2).
# With c >= 0.5 the transient ~ e^(-c t / (2 m)) is below 1e-8 by t = 80,
# the start of the steady window (the last fifth of 100 s); the grid of
# 0.005 s samples a peak of w = 3 rad/s within (w dt)^2/8 = 3e-5 of it.
# Used by test_sweep.c (swept over c, A and k).
parameters:
  m: 1
  c: 1
  k: 4
  A: 1
  w: 3
simulation:
  stop: 100
  output_interval: 0.005
  rtol: 1e-10
  atol: 1e-12
  steady_fraction: 0.2
blocks:
  force: {type: sine, amplitude: A, frequency: w}
  net: {type: sum, signs: "+--"}
  accel: {type: gain, gain: 1/m}
  v: {type: integrator, x0: 0}
  x: {type: integrator, x0: 0}
  damper: {type: gain, gain: c}
  spring: {type: gain, gain: k}
  position: {type: scope}
  both: {type: scope, inputs: 2}
connections:
  - {from: force, to: net.1}
  - {from: damper, to: net.2}
  - {from: spring, to: net.3}
  - {from: net, to: accel}
  - {from: accel, to: v}
  - {from: v, to: [x, damper, both.2]}
  - {from: x, to: [spring, position, both.1]}
