# Two scopes of one damped oscillator, for test_formats: `both` chooses
# its own formats (npy and mat, no CSV); `plain` follows the run (CSV, or
# what --format says).  Units make labels that are not MATLAB names;
# `quoted`'s labels are a quote and a backslash (escaped in .npy's dict;
# its header, 109 bytes unpadded, pads to 128).
simulation:
  stop: 2
  output_interval: 0.01
  rtol: 1e-9
  atol: 1e-12
blocks:
  accel: {type: sum, signs: "--"}
  spring: {type: gain, gain: 4}
  damper: {type: gain, gain: 0.4}
  v: {type: integrator}
  x: {type: integrator, x0: 1}
  both: {type: scope, inputs: 2, format: [npy, mat], scale: 1000, unit: mm}
  plain: {type: scope, inputs: 2, labels: [position, velocity]}
  quoted: {type: scope, inputs: 2, format: [npy], labels: ["'", "\\"]}
connections:
  - {from: accel, to: v}
  - {from: v, to: [x, damper, both.2, plain.2, quoted.2]}
  - {from: x, to: [spring, both.1, plain.1, quoted.1]}
  - {from: spring, to: accel.1}
  - {from: damper, to: accel.2}
