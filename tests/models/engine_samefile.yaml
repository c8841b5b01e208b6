# Two scopes asked to write one file.
simulation: {stop: 1, output_interval: 0.1}
blocks:
  c: {type: clock}
  a: {type: scope, file: same.csv}
  b: {type: scope, file: same.csv}
connections:
  - {from: c, to: [a, b]}
