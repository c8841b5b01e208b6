# expect: 6:5: block 'u' (sine): key 'amplitude' given twice
blocks:
  u:
    type: sine
    amplitude: 1
    amplitude: 2
  sc:
    type: scope
connections:
  - from: u
    to: sc
