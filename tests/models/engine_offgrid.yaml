# The stop time falls between output points: the last row is the stop time.
simulation: {stop: 1, output_interval: 0.3}
blocks:
  c: {type: clock}
  sc: {type: scope}
connections:
  - {from: c, to: sc}
