# A damped mass-spring m x'' + c x' + k x = 0 from x(0) = 1.
parameters:
  m: 1
  c: 0.4
  k: 4
simulation:
  stop: 10
  output_interval: 0.01
  rtol: 1e-8
  atol: 1e-10
blocks:
  accel:
    type: sum
    signs: "--"
  spring:
    type: gain
    gain: k/m
  damper:
    type: gain
    gain: c/m
  v:
    type: integrator
    x0: 0
  x:
    type: integrator
    x0: 1
  scope:
    type: scope
  spectrum:
    type: psd
    sample_rate: 100
connections:
  - from: accel
    to: v
  - from: v
    to: [x, damper]
  - from: x
    to: [spring, scope, spectrum]
  - from: spring
    to: accel.1
  - from: damper
    to: accel.2
