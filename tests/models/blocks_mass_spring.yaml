# Damped mass-spring m x'' + c x' + k x = 0, x(0) = 1, x'(0) = 0, built
# from two integrators, two gains and a sum.  Used by
# test_blocks_mass_spring.
parameters:
  m: 1
  c: 0.4
  k: 4
simulation:
  start: 0
  stop: 10
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  force:
    type: sum
    signs: "--"
  accel:
    type: gain
    gain: "1/m"
  v:
    type: integrator
    x0: 0
  x:
    type: integrator
    x0: 1
  damper:
    type: gain
    gain: c
  spring:
    type: gain
    gain: k
  sc:
    type: scope
    inputs: 2
connections:
  - from: force
    to: accel
  - from: accel
    to: v
  - from: v
    to: [x, damper, sc.2]
  - from: x
    to: [spring, sc.1]
  - from: damper
    to: force.in1
  - from: spring
    to: force.2
