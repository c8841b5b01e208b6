# The mass-spring as k/(m s^2 + c s + k) driven by a unit step at t = 0:
# y = 1 - (free response from x(0) = 1).  Used by test_blocks_mass_spring_tf.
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
  u:
    type: step
    time: 0
  plant:
    type: transfer_function
    num: "k"
    den: "m*s^2 + c*s + k"
  sc:
    type: scope
connections:
  - from: u
    to: plant
  - from: plant
    to: sc
