# m x'' + c x' + k x = 0, x(0) = 1, x'(0) = 0, integrated with Adams.
parameters:
  m: 1
  c: 0.4
  k: 4
simulation:
  stop: 10
  method: adams
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.5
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
  x:
    type: integrator
    x0: 1
  sc:
    type: scope
connections:
  - from: accel
    to: v
  - from: v
    to: [x, damper]
  - from: x
    to: [spring, sc]
  - from: spring
    to: accel.1
  - from: damper
    to: accel.2
