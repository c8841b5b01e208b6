# expect: 5:4: YAML syntax error: did not find expected key while parsing a block mapping
blocks:
  a:
    type: constant
   value: 2
