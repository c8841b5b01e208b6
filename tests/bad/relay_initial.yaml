# expect: 8:14: block 'r' (relay): initial must be off or on, not 'high'
blocks:
  s: {type: sine}
  r:
    type: relay
    on_threshold: 0.5
    off_threshold: -0.5
    initial: high
  sc: {type: scope}
connections:
  - {from: s, to: r}
  - {from: r, to: sc}
# schema: invalid
