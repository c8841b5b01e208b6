# A damped mass-spring driven by two sines at different frequencies:
# freqresp --steady must refuse it.  For test_analysis_cli.
simulation:
  stop: 1
  output_interval: 0.01
blocks:
  slow: {type: sine, amplitude: 1, frequency: 1}
  fast: {type: sine, amplitude: 1, frequency: 2}
  force: {type: sum, signs: "++--"}
  spring: {type: gain, gain: 4}
  damper: {type: gain, gain: 0.4}
  v: {type: integrator}
  x: {type: integrator}
connections:
  - {from: slow, to: force.1}
  - {from: fast, to: force.2}
  - {from: spring, to: force.3}
  - {from: damper, to: force.4}
  - {from: force, to: v}
  - {from: v, to: [x, damper]}
  - {from: x, to: spring}
