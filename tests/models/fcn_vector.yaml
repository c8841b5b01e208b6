# fcn switches element by element, over several texts
# (test_fcn_vector_events), integrated over [0, 10 pi] from u = [sin t,
# cos t]: the texts' modes and functions lie side by side, text by text,
# element by element, and each element's kinks are its own:
#   f[1..2]  max(0, u)      10, 10
#   f[3..4]  abs(u)         20, 20
#   f[5..6]  u > 0 && 2     1 while u > 0 (a constant condition is 1): 5 pi, 5 pi
#   g        floor(-t)      -ceil(t): -(1 + 2 + ... + 31) - 32 (T - 31), falling steps
#   h        ceil(t)        1 + 2 + ... + 31 + 32 (T - 31)
simulation:
  stop: 10*pi
  rtol: 1e-13
  atol: 1e-15
  output_interval: pi/100
blocks:
  s:  {type: sine}
  cs: {type: sine, phase: pi/2}
  mx: {type: mux}
  f:  {type: fcn, expression: ["max(0, u)", "abs(u)", "u > 0 && 2"]}
  g:  {type: fcn, inputs: 0, expression: "floor(-t)"}
  h:  {type: fcn, inputs: 0, expression: "ceil(t)"}
  i:  {type: integrator}
  ig: {type: integrator}
  ih: {type: integrator}
  sc: {type: scope, inputs: 3}
connections:
  - {from: s, to: mx.1}
  - {from: cs, to: mx.2}
  - {from: mx, to: f}
  - {from: f, to: i}
  - {from: g, to: ig}
  - {from: h, to: ih}
  - {from: i, to: sc.1}
  - {from: ig, to: sc.2}
  - {from: ih, to: sc.3}
