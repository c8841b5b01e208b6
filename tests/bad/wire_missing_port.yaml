# expect: 16:9: block 's' (sum) has no input port 'in3' (did you mean 'in1'?)
blocks:
  a:
    type: constant
  b:
    type: constant
  s:
    type: sum
    signs: "+-"
  sc:
    type: scope
connections:
  - from: a
    to: s.in1
  - from: b
    to: s.in3
  - from: s
    to: sc
