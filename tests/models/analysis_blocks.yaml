# Linear blocks whose transfer functions are known in closed form, for
# test_analysis_tf_blocks: tf must give back exactly what they realise.
#   u  -> g:  (2 s + 3) / (s^2 + 0.5 s + 4)       strictly proper
#   u2 -> p:  (s + 1) / (s + 2)                   proper: D = 1
#   st -> ss: 0.5 + 1 / (s^2 + 0.4 s + 4)        state space with D
# and a clock into a scope, which linearize must freeze at t0.
simulation:
  stop: 1
  output_interval: 0.01
blocks:
  u:   {type: sine, amplitude: 2, frequency: 3}
  u2:  {type: constant, value: 1}
  st:  {type: step, time: 0.5}
  clk: {type: clock}
  g:   {type: transfer_function, num: "2*s + 3", den: "s^2 + 0.5*s + 4"}
  p:   {type: transfer_function, num: [1, 1], den: [1, 2]}
  ss:
    type: state_space
    A: [[0, 1], [-4, -0.4]]
    B: [0, 1]
    C: [1, 0]
    D: 0.5
  both: {type: sum, signs: "++"}
  sc: {type: scope, inputs: 3}
connections:
  - {from: u, to: g}
  - {from: u2, to: p}
  - {from: st, to: ss}
  - {from: g, to: both.1}
  - {from: p, to: both.2}
  - {from: ss, to: sc.1}
  - {from: both, to: sc.2}
  - {from: clk, to: sc.3}
