# expect: 4:1: YAML syntax error: found character that cannot start any token while scanning for the next token (YAML forbids tabs for indentation: indent with spaces)
blocks:
  g:
	type: gain
# schema: invalid
