# 10^4 periods of a pulse of period 0.1 s (not a binary fraction): every
# edge must fall on delay + k period exactly, with no drift
# (test_sources_pulse_no_drift).  No states: the run jumps from event to
# event.
simulation:
  stop: 1000.05
  output_interval: 100
blocks:
  p: {type: pulse, period: 0.1, width: 0.3, delay: 0.05}
  sc: {type: scope}
connections:
  - {from: p, to: sc}
