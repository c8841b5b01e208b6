# expect: 9:3: block 's' (sum): input 1 is 2 wide but the output is 3 wide (inputs must be 1 wide or all the same width)
blocks:
  a:
    type: constant
    value: [1, 2]
  b:
    type: constant
    value: [1, 2, 3]
  s:
    type: sum
    signs: "+-"
  sc:
    type: scope
connections:
  - from: a
    to: s.1
  - from: b
    to: s.in2
  - from: s
    to: sc
