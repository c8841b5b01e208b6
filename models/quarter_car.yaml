# A quarter car over a speed bump, fast enough that the wheel leaves the
# road and the suspension hits its bump stop (docs/quarter_car.md).
#
#   blocksim run models/quarter_car.yaml --events --plot
#   blocksim run models/quarter_car.yaml -p V=3 --events   # slowly: neither
#
# The sprung mass ms (a quarter of the body) sits on the suspension spring
# ks and damper cs, over the unsprung mass mu (wheel, hub, brake), which
# sits on the tyre kt.  Heights zs, zu are measured up from where each
# mass rests on a flat road, so gravity shows only in the preloads:
#
#   ms zs'' =  Fs + Fb
#   mu zu'' =  Ft - Fs - Fb - (ms + mu) g
#   Fs = ks (zu - zs) + cs (zu' - zs')           the suspension's change
#   Fb = kb dead_zone(zu - zs)                   bump and rebound stops
#   Ft = max(0, kt (zr - zu) + (ms + mu) g)      the tyre only pushes
#
# The tyre force is an fcn: max(0, ...) is a switch of its own, so the
# instant the wheel lifts off (the tyre's compression reaches zero) is a
# located event and the solver never steps across it; the bump stop is a
# dead_zone on the suspension's compression zu - zs (it closes at
# bump_gap, opens below -rebound_gap) and a gain kb.  The road is an fcn
# of t alone: a half-sine bump of height h and length L met at speed V
# from t_bump, its two ends switches too.
title: "Quarter car over a speed bump: tyre lift-off and bump stop"
parameters:
  ms: {value: 400, unit: kg, doc: sprung mass (a quarter of the body)}
  mu: {value: 40, unit: kg, doc: unsprung mass (wheel and hub)}
  ks: {value: 20000, unit: N/m, doc: suspension spring}
  cs: {value: 1500, unit: N s/m, doc: suspension damper}
  kt: {value: 2e5, unit: N/m, doc: tyre stiffness}
  kb: {value: 2e5, unit: N/m, doc: bump stop stiffness}
  bump_gap: {value: 0.05, unit: m, doc: compression before the bump stop touches}
  rebound_gap: {value: 0.08, unit: m, doc: extension before the rebound stop touches}
  g: {value: 9.81, unit: m/s^2}
  h: {value: 0.08, min: 0, max: 0.2, unit: m, doc: bump height}
  L: {value: 0.5, min: 0.1, max: 5, unit: m, doc: bump length}
  V: {value: 10, min: 1, max: 30, unit: m/s, doc: speed}
  t_bump: {value: 0.2, unit: s, doc: when the wheel meets the bump}
simulation:
  stop: 2
  output_interval: 0.001
  rtol: 1e-10
  atol: 1e-12
blocks:
  road:
    type: fcn
    inputs: 0
    expression: "t > t_bump && t < t_bump + L/V ? h*sin(pi*V*(t - t_bump)/L) : 0"
  # the tyre pushes only while compressed: lift-off at the located zero
  tyre:
    type: fcn
    inputs: 2
    expression: "max(0, kt*(u1 - u2) + (ms + mu)*g)"     # u1 road, u2 zu
  compression: {type: sum, signs: "+-"}                 # zu - zs
  compression_rate: {type: sum, signs: "+-"}            # zu' - zs'
  suspension:
    type: fcn
    inputs: 2
    expression: "ks*u1 + cs*u2"                         # Fs
  stop_travel: {type: dead_zone, start: -rebound_gap, end: bump_gap}
  stop_force: {type: gain, gain: kb}                    # Fb
  body_force: {type: sum, signs: "++"}                  # Fs + Fb
  body_accel: {type: gain, gain: 1/ms}
  wheel_accel:
    type: fcn
    inputs: 2
    expression: "(u1 - u2 - (ms + mu)*g)/mu"            # u1 Ft, u2 Fs + Fb
  body_velocity: {type: integrator}
  body: {type: integrator}
  wheel_velocity: {type: integrator}
  wheel: {type: integrator}
  heights: {type: scope, inputs: 3, scale: 1000, unit: mm, labels: [road_height, wheel_z, body_z]}
  forces: {type: scope, inputs: 2, scale: 0.001, unit: kN, labels: [tyre_force, stop_force]}
connections:
  - {from: road, to: [tyre.1, heights.1]}
  - {from: wheel, to: [tyre.2, compression.1, heights.2]}
  - {from: body, to: [compression.2, heights.3]}
  - {from: wheel_velocity, to: compression_rate.1}
  - {from: body_velocity, to: compression_rate.2}
  - {from: compression, to: [suspension.1, stop_travel]}
  - {from: compression_rate, to: suspension.2}
  - {from: stop_travel, to: stop_force}
  - {from: suspension, to: body_force.1}
  - {from: stop_force, to: [body_force.2, forces.2]}
  - {from: body_force, to: [body_accel, wheel_accel.2]}
  - {from: tyre, to: [wheel_accel.1, forces.1]}
  - {from: body_accel, to: body_velocity}
  - {from: body_velocity, to: body}
  - {from: wheel_accel, to: wheel_velocity}
  - {from: wheel_velocity, to: wheel}
