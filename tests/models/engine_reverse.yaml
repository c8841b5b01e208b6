# Blocks written against the signal flow: the schedule must still compute
# u -> g1 -> g2 -> sum before the scope reads it, already at t = 0.
simulation:
  stop: 1
  output_interval: 0.5
blocks:
  sc:
    type: scope
  total:
    type: sum
    signs: "+-"
  g2:
    type: gain
    gain: 3
  g1:
    type: gain
    gain: 2
  u:
    type: constant
    value: 5
  lonely:
    type: constant
connections:
  - from: total
    to: sc
  - from: g2
    to: total.1
  - from: u
    to: [g1, total.2]
  - from: g1
    to: g2
