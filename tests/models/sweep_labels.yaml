# Scopes whose signals are named every way a scope names them: the
# drivers' names, a wide input ("k[1]"), a block with two outputs
# ("d.out1"), the labels parameter, and a unit ("x [mm]").  Used by
# test_sweep_signal_labels: a sweep must accept exactly the labels the
# scopes write into their CSV headers.
parameters:
  a: 2
simulation:
  stop: 1
  output_interval: 0.1
blocks:
  src: {type: sine, amplitude: a, frequency: 1}
  k: {type: mux, inputs: 2}
  d: {type: demux, outputs: 2}
  plain: {type: scope, inputs: 2}
  wide: {type: scope}
  named: {type: scope, labels: [first, second]}
  scaled: {type: scope, scale: 1000, unit: mm}
  scaled_named: {type: scope, labels: [pos], unit: m}
connections:
  - {from: src, to: [k.1, k.2, plain.1, scaled, scaled_named]}
  - {from: k, to: [d, wide, named]}
  - {from: d.1, to: plain.2}
