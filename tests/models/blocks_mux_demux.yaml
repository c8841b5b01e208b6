# mux [t; 5 6; sin t] (width 4), split again by widths [1, 2, 1] and into
# two equal halves.  Used by test_blocks_mux_demux.
simulation:
  start: 0
  stop: 2
  method: bdf
  rtol: 1e-10
  atol: 1e-12
  max_step: 0
  output_interval: 0.01
blocks:
  clk:
    type: clock
  k:
    type: constant
    value: [5, 6]
  sn:
    type: sine
  one:
    type: constant
  it:
    type: integrator
  mx:
    type: mux
    inputs: 3
  dm:
    type: demux
    widths: [1, 2, 1]
  de:
    type: demux
  sc:
    type: scope
    inputs: 7
connections:
  - from: clk
    to: mx.in1
  - from: k
    to: mx.in2
  - from: sn
    to: mx.3
  - from: one
    to: it
  - from: mx
    to: [dm, de, sc.1]
  - from: dm.out1
    to: sc.2
  - from: dm.out2
    to: sc.3
  - from: dm.3
    to: sc.4
  - from: de.out1
    to: sc.5
  - from: de.out2
    to: sc.6
  - from: it
    to: sc.7
