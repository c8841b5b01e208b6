# expect: 4:11: YAML tags such as '!!int' are not used in models: write the value alone
blocks:
  g:
    type: !!int gain
# schema: invalid
