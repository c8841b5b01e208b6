# The quarter car of models/quarter_car.yaml with an active suspension: a
# skyhook controller sampled at 100 Hz pushes between body and wheel
# against the body's absolute velocity, within the actuator's limits
# (docs/quarter_car.md, "Active suspension").
#
#   blocksim run models/active_suspension.yaml --plot             # active
#   blocksim run models/active_suspension.yaml -p c_sky=0         # passive
#
# The controller reads the body's velocity zs' (an inertial sensor),
# holds it for 10 ms (zero_order_hold: a digital controller at 100 Hz),
# and asks for Fa = -c_sky zs', clipped to +-F_max (saturation: the
# actuator's limit, its corners located as zero crossings).  Fa pushes the
# body up and the wheel down:
#
#   ms zs'' =  Fs + Fa
#   mu zu'' =  Ft - Fs - Fa - (ms + mu) g
#   Fs = ks (zu - zs) + cs (zu' - zs'),  Ft = max(0, kt (zr - zu) + (ms + mu) g)
#
# The road is two sines, one at the body's resonance (about 7 rad/s, where
# a passive damper lets the body move most) and one nearer the wheel's
# (40 rad/s), an idealized rough road.  The summary's rms of body_z over
# the last half of the run is the figure to compare: with c_sky = 0 the car
# is the passive one.
title: "Quarter car with a 100 Hz skyhook controller and actuator limits"
parameters:
  ms: {value: 400, unit: kg, doc: sprung mass}
  mu: {value: 40, unit: kg, doc: unsprung mass}
  ks: {value: 20000, unit: N/m, doc: suspension spring}
  cs: {value: 1500, unit: N s/m, doc: suspension (passive) damper}
  kt: {value: 2e5, unit: N/m, doc: tyre stiffness}
  g: {value: 9.81, unit: m/s^2}
  c_sky: {value: 6000, min: 0, max: 20000, unit: N s/m, doc: "skyhook gain (0: passive)"}
  F_max: {value: 500, min: 0, max: 5000, unit: N, doc: actuator force limit}
  T_s: {value: 0.01, unit: s, doc: controller sample time (100 Hz)}
  A1: {value: 0.02, unit: m, doc: road amplitude at w1}
  w1: {value: 7, unit: rad/s, doc: near the body's resonance}
  A2: {value: 0.005, unit: m, doc: road amplitude at w2}
  w2: {value: 40, unit: rad/s}
simulation:
  stop: 20
  output_interval: 0.002
  rtol: 1e-8
  atol: 1e-10
  steady_fraction: 0.5
blocks:
  road:
    type: fcn
    inputs: 0
    expression: "A1*sin(w1*t) + A2*sin(w2*t)"
  tyre:
    type: fcn
    inputs: 2
    expression: "max(0, kt*(u1 - u2) + (ms + mu)*g)"     # u1 road, u2 zu
  # the passive suspension
  suspension:
    type: fcn
    inputs: 4
    expression: "ks*(u1 - u2) + cs*(u3 - u4)"           # zu, zs, zu', zs'
  # the controller: sensor sampled at 100 Hz, skyhook law, actuator limit
  sensor: {type: zero_order_hold, sample_time: T_s}
  skyhook: {type: gain, gain: -c_sky}
  actuator: {type: saturation, lower: -F_max, upper: F_max}
  body_force: {type: sum, signs: "++"}                  # Fs + Fa
  body_accel: {type: gain, gain: 1/ms}
  wheel_accel:
    type: fcn
    inputs: 2
    expression: "(u1 - u2 - (ms + mu)*g)/mu"            # u1 Ft, u2 Fs + Fa
  body_velocity: {type: integrator}
  body: {type: integrator}
  wheel_velocity: {type: integrator}
  wheel: {type: integrator}
  heights: {type: scope, inputs: 3, scale: 1000, unit: mm, labels: [road_height, wheel_z, body_z]}
  force: {type: scope, labels: [actuator_force], unit: N}
connections:
  - {from: road, to: [tyre.1, heights.1]}
  - {from: wheel, to: [tyre.2, suspension.1, heights.2]}
  - {from: body, to: [suspension.2, heights.3]}
  - {from: wheel_velocity, to: [suspension.3, wheel]}
  - {from: body_velocity, to: [suspension.4, body, sensor]}
  - {from: sensor, to: skyhook}
  - {from: skyhook, to: actuator}
  - {from: actuator, to: [body_force.2, force]}
  - {from: suspension, to: body_force.1}
  - {from: body_force, to: [body_accel, wheel_accel.2]}
  - {from: tyre, to: wheel_accel.1}
  - {from: body_accel, to: body_velocity}
  - {from: wheel_accel, to: wheel_velocity}
