# The switches of fcn expressions located as events (test_fcn_events),
# each integrated over [0, 10 pi] from u = sin t:
#   a  abs(u)               20, a kink at every k pi (9 inside the span)
#   m  max(0, u)            2 n = 10 (n = 5 periods), the same 9
#   c  u > 0 ? 2*u : 0      20, the same 9
#   f  floor(t)             the staircase: 0 + 1 + ... + 30 + 31 (T - 31),
#                           31 steps, each a rising crossing
#   q  noevent(abs(u))      20 (the solver steps over the kinks), no event
simulation:
  stop: 10*pi
  rtol: 1e-13
  atol: 1e-15
  output_interval: pi/100
blocks:
  s: {type: sine, frequency: 1}
  a: {type: fcn, expression: "abs(u)"}
  m: {type: fcn, expression: "max(0, u)"}
  c: {type: fcn, expression: "u > 0 ? 2*u : 0"}
  f: {type: fcn, inputs: 0, expression: "floor(t)"}
  q: {type: fcn, expression: "noevent(abs(u))"}
  ia: {type: integrator}
  im: {type: integrator}
  ic: {type: integrator}
  if: {type: integrator}
  iq: {type: integrator}
  sc: {type: scope, inputs: 6}
connections:
  - {from: s, to: [a, m, c, q, sc.6]}
  - {from: a, to: ia}
  - {from: m, to: im}
  - {from: c, to: ic}
  - {from: f, to: if}
  - {from: q, to: iq}
  - {from: ia, to: sc.1}
  - {from: im, to: sc.2}
  - {from: ic, to: sc.3}
  - {from: if, to: sc.4}
  - {from: iq, to: sc.5}
