# The proper transfer function (s + 2)/(s + 1) driven by a unit step at
# t = 0: y = 2 - exp(-t), with y(0) = 1 through the feedthrough D = 1.
# Used by test_blocks_proper_tf.
simulation:
  start: 0
  stop: 4
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  u:
    type: step
    time: 0
  g:
    type: transfer_function
    num: "s + 2"
    den: [1, 1]
  sc:
    type: scope
connections:
  - from: u
    to: g
  - from: g
    to: sc
