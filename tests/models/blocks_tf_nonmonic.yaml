# Transfer functions whose denominators are not monic, and initial
# states.  Used by test_blocks_tf_nonmonic.  With u a unit step at 0:
#   g1 = (2 s + 3)/(4 s + 2) = 1/2 + (1/2)/(s + 1/2): proper, D = b0/a0 = 1/2,
#        y = 1/2 + (1 - e^(-t/2))            (y(0) = 1/2, y(inf) = 3/2)
#   g2 = (s + 2)/(2 s^2 + 3 s + 1), num written with a leading zero:
#        y = 2 - 3 e^(-t/2) + e^(-t)          (partial fractions)
# and with the input held at 0, from x0 (the canonical states z, z' of
# the normalised form):
#   g3 = 4/(2 s^2 + 6 s + 4) = 2/(s^2 + 3 s + 2), x0 = [1, 0]:
#        z = 2 e^(-t) - e^(-2t), y = 2 z
#   g4 = (s + 2)/(s + 1), x0 = [3]: y = (b1 - b0 a1) x1 = 3 e^(-t)
simulation:
  stop: 4
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  u: {type: step, time: 0}
  zero: {type: constant, value: 0}
  g1: {type: transfer_function, num: [2, 3], den: [4, 2]}
  g2: {type: transfer_function, num: [0, 1, 2], den: "2*s^2 + 3*s + 1"}
  g3: {type: transfer_function, num: [4], den: [2, 6, 4], x0: [1, 0]}
  g4: {type: transfer_function, num: "s + 2", den: "s + 1", x0: [3]}
  sc: {type: scope, inputs: 4}
connections:
  - {from: u, to: [g1, g2]}
  - {from: zero, to: [g3, g4]}
  - {from: g1, to: sc.1}
  - {from: g2, to: sc.2}
  - {from: g3, to: sc.3}
  - {from: g4, to: sc.4}
