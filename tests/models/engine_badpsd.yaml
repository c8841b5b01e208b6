# Loads, but its psd refuses to start: its record would begin after the
# run ends.  Nothing may be written, nor any earlier result removed.
simulation: {stop: 1, output_interval: 0.1}
blocks:
  c: {type: clock}
  scope: {type: scope}
  p: {type: psd, sample_rate: 10, start: 5}
connections:
  - {from: c, to: [scope, p]}
