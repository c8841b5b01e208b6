# Sums and products with scalar expansion and the '|' spacer.  Used by
# test_blocks_sum_product.
#   s1 = [1 2 3] - 3          s2 = sn - t  (signs "-|+")
#   p1 = [1 2 3] / 2          p2 = t * sn / 2          p3 = 1 / [1 2 3]
#   sn = 1 + 2 sin(3t + 0.5)  ramp = integral of t = t^2/2
simulation:
  start: 0
  stop: 2
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  a:
    type: constant
    value: 3
  b:
    type: constant
    value: [1, 2, 3]
  two:
    type: constant
    value: 2
  clk:
    type: clock
  sn:
    type: sine
    amplitude: 2
    frequency: 3
    phase: 0.5
    bias: 1
  s1:
    type: sum
    signs: "+-"
  s2:
    type: sum
    signs: "-|+"
  p1:
    type: product
    ops: "*/"
  p2:
    type: product
    ops: "**/"
  p3:
    type: product
    ops: "/"
  ramp:
    type: integrator
  sc:
    type: scope
    inputs: 6
connections:
  - from: b
    to: [s1.in1, p1.in1, p3]
  - from: a
    to: s1.in2
  - from: clk
    to: [s2.in1, p2.in1, ramp]
  - from: sn
    to: [s2.in2, p2.in2]
  - from: two
    to: [p1.in2, p2.in3]
  - from: s1
    to: sc.1
  - from: s2
    to: sc.2
  - from: p1
    to: sc.3
  - from: p2
    to: sc.4
  - from: p3
    to: sc.5
  - from: ramp
    to: sc.6
