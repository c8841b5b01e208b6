# Vector inputs through the switching blocks (test_hybrid_vectors): v =
# [sin t, 2 cos t] clipped; switched by >= and by !=0 under the control
# [sin t, 0.5], whose second element sits on the threshold 0.5, and by >
# under the scalar control 0.5 (on the threshold: in3 everywhere), in3 a
# scalar 0; by > again (gt2) under [sin t, 0.5], whose first element's
# crossings the root finding may land exactly on the threshold; and the
# max of v and 0.5; each integrated element by element.
simulation:
  stop: 6
  rtol: 1e-12
  atol: 1e-14
  output_interval: 0.01
blocks:
  s:
    type: sine
    frequency: 1
  c2:
    type: sine
    amplitude: 2
    frequency: 1
    phase: pi/2
  v:
    type: mux
  half:
    type: constant
    value: 0.5
  control:
    type: mux
  zero:
    type: constant
    value: 0
  clip:
    type: saturation
    lower: -1
    upper: 1
  gt:
    type: switch
    criterion: ">"
    threshold: 0.5
  ge:
    type: switch
    threshold: 0.5
  gt2:
    type: switch
    criterion: ">"
    threshold: 0.5
  ne:
    type: switch
    criterion: "!=0"
  top:
    type: min_max
    function: max
  clip_area:
    type: integrator
  gt_area:
    type: integrator
  ge_area:
    type: integrator
  top_area:
    type: integrator
  ne_area:
    type: integrator
  gt2_area:
    type: integrator
  sc:
    type: scope
    inputs: 6
connections:
  - from: s
    to: [v.1, control.1]
  - from: c2
    to: v.2
  - from: half
    to: [control.2, gt.control]
  - from: v
    to: [clip, gt.in1, ge.in1, ne.in1, top.1, gt2.in1]
  - from: control
    to: [ge.control, ne.control, gt2.control]
  - from: zero
    to: [gt.in3, ge.in3, ne.in3, gt2.in3]
  - from: gt2
    to: gt2_area
  - from: gt2_area
    to: sc.6
  - from: half
    to: top.2
  - from: clip
    to: clip_area
  - from: gt
    to: gt_area
  - from: ge
    to: ge_area
  - from: top
    to: top_area
  - from: clip_area
    to: sc.1
  - from: gt_area
    to: sc.2
  - from: ge_area
    to: sc.3
  - from: top_area
    to: sc.4
  - from: ne
    to: ne_area
  - from: ne_area
    to: sc.5
