# expect: 2:7: this is a swap file, not a model: it edits a model, applied to the model when that is loaded
swap: a swap file given as the model
replace:
  g: {type: gain}
