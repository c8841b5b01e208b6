# One driver on two scope ports: both columns would be called 'c'.
simulation: {stop: 1, output_interval: 0.1}
blocks:
  c: {type: clock}
  sc: {type: scope, inputs: 2}
connections:
  - {from: c, to: [sc.1, sc.2]}
