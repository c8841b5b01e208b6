# expect: 5:4: YAML syntax error: did not find expected key while parsing a block mapping (is this line indented like the keys it belongs with?)
blocks:
  a:
    type: constant
   value: 2
# schema: invalid
