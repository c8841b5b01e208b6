# expect: 5:20: simulation: output_interval is so small that the run would have more than 1e12 output points
simulation:
  start: 0
  stop: 10
  output_interval: 1e-300
blocks:
  c: {type: clock}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
