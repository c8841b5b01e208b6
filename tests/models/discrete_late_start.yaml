# Holds of the clock started late: simulation.start 0.5, one hold every
# 0.1 s from 0 (its hit at 0.5 is the first), one every 0.1 s from 0.05
# (first hit 0.55).  test_discrete_late_start.
simulation:
  start: 0.5
  stop: 1
  output_interval: 0.01
blocks:
  time:
    type: clock
  even:
    type: zero_order_hold
    sample_time: 0.1
  odd:
    type: zero_order_hold
    sample_time: 0.1
    offset: 0.05
  sc:
    type: scope
    inputs: 2
connections:
  - from: time
    to: [even, odd]
  - from: even
    to: sc.1
  - from: odd
    to: sc.2
