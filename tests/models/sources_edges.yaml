# The edge sources against their closed forms (test_sources_edges): a
# ramp and two pulse trains, each integrated, and a chirp.  Every corner
# is a time event, so the integrals are exact to the solver's tolerance.
simulation:
  stop: 3
  output_interval: 0.01
  rtol: 1e-10
  atol: 1e-12
blocks:
  r:  {type: ramp, slope: 2, start: 0.5, initial: 1}          # 1, then 1 + 2 (t - 0.5)
  p:  {type: pulse, amplitude: 3, period: 0.3, width: 0.25, delay: 0.1}
  q:  {type: pulse, amplitude: -1, period: 0.7, duration: 0.2, delay: 0, bias: 0.5}
  c:  {type: chirp, amplitude: 2, f0: 0.5, f1: 2, duration: 2, start: 0.5, phase: 0.3, bias: 0.1}
  ir: {type: integrator}
  ip: {type: integrator}
  iq: {type: integrator}
  sc: {type: scope, inputs: 7}
connections:
  - {from: r, to: [ir, sc.1]}
  - {from: p, to: [ip, sc.2]}
  - {from: q, to: [iq, sc.3]}
  - {from: c, to: sc.4}
  - {from: ir, to: sc.5}
  - {from: ip, to: sc.6}
  - {from: iq, to: sc.7}
