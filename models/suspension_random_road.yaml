# The 2-DOF suspension of models/suspension.yaml (Figure 11's equations of
# motion) over a random road: ISO 8608 class C (Gd(n0) = 256e-6 m^3 at
# n0 = 0.1 cycles/m, Gd(n) = Gd(n0) (n/n0)^-2 over 0.011 .. 2.83
# cycles/m) at 50 km/h for 300 s, 4.2 km of road.  The front wheel's road
# is a road_iso8608 (height y1 and rate y1'); the rear wheel's is the
# same road (the same seed and length) l1 + l2 behind it (offset
# -(l1 + l2)): it meets what the front wheel met (l1 + l2)/V earlier, from
# the first instant, since the profile repeats after the distance the
# run covers.  Body bounce x and pitch theta: their rms (scopes, over the
# whole run) and their PSDs (Welch, psd blocks).
#
#   blocksim run models/suspension_random_road.yaml --plot
#
# A second method (test_suspension_random_road): the rms against the
# frequency-domain integral of |H(j 2 pi f)|^2 Gd(f/V)/V, H the bounce's
# (or pitch's) response to the road with the rear wheel tau = (l1 +
# l2)/V behind, H = H_1 + H_2 e^(-j 2 pi f tau).  docs/suspension.md,
# "Over a random road", has the run and the plots.
title: "2-DOF suspension over an ISO 8608 class C road at 50 km/h"
parameters:
  m: 2000             # body mass (kg)
  J: 2500             # pitch inertia about the centre of mass (kg m^2)
  k1: 30000           # front stiffness, tyre and suspension (N/m)
  k2: 30000           # rear stiffness (N/m)
  c1: 3000            # front damping (N s/m)
  c2: 3000            # rear damping (N s/m)
  l1: 1               # centre of mass to front axle (m)
  l2: 1.5             # centre of mass to rear axle (m)
  V: 50               # speed (km/h)
  seed: 1             # which road of that class
  # derived
  v: V/3.6                    # speed (m/s): 13.89
  T_end: 300                  # stop time (s): 4.2 km
simulation:
  stop: T_end
  output_interval: 0.01
  rtol: 1e-7
  atol: 1e-10
  steady_fraction: 1          # the rms over the whole run
blocks:
  # the road under the front wheel, and the same road l1 + l2 behind it
  y1: {type: road_iso8608, class: C, speed: v, seed: seed}
  y2: {type: road_iso8608, class: C, speed: v, seed: seed, offset: -(l1+l2)}

  # Figure 11 of models/suspension.yaml, block for block
  l1_theta:    {type: gain, gain: l1}      # l1 θ
  l2_theta:    {type: gain, gain: l2}      # l2 θ
  l1_thetadot: {type: gain, gain: l1}      # l1 θ'
  l2_thetadot: {type: gain, gain: l2}      # l2 θ'
  front_stretch:      {type: sum, signs: "+-+"}   # y1 - x + l1 θ
  front_stretch_rate: {type: sum, signs: "+-+"}   # y1' - x' + l1 θ'
  front_spring:       {type: gain, gain: k1}
  front_damper:       {type: gain, gain: c1}
  front_force:        {type: sum, signs: "++"}    # F1
  rear_stretch:      {type: sum, signs: "+--"}    # y2 - x - l2 θ
  rear_stretch_rate: {type: sum, signs: "+--"}    # y2' - x' - l2 θ'
  rear_spring:       {type: gain, gain: k2}
  rear_damper:       {type: gain, gain: c2}
  rear_force:        {type: sum, signs: "++"}     # F2
  front_on_x: {type: gain, gain: 1/m}
  rear_on_x:  {type: gain, gain: 1/m}
  xddot:      {type: sum, signs: "++"}            # x'' = (F1 + F2)/m
  xdot:       {type: integrator, x0: 0}
  x:          {type: integrator, x0: 0}
  front_on_theta: {type: gain, gain: -l1/J}
  rear_on_theta:  {type: gain, gain: l2/J}
  thetaddot:      {type: sum, signs: "++"}        # θ'' = (-l1 F1 + l2 F2)/J
  thetadot:       {type: integrator, x0: 0}
  theta:          {type: integrator, x0: 0}
  road:   {type: scope, inputs: 2, scale: 1000, unit: mm}
  bounce: {type: scope, scale: 1000, unit: mm}
  pitch:  {type: scope, scale: 1000, unit: mrad}
  bounce_psd: {type: psd, sample_rate: 50, method: welch, segment: 1024, window: hann, unit: m}
  pitch_psd:  {type: psd, sample_rate: 50, method: welch, segment: 1024, window: hann, unit: rad}

connections:
  - {from: y1.height, to: [front_stretch.1, road.1]}
  - {from: y1.rate, to: front_stretch_rate.1}
  - {from: y2.height, to: [rear_stretch.1, road.2]}
  - {from: y2.rate, to: rear_stretch_rate.1}
  - {from: x, to: [front_stretch.2, rear_stretch.2, bounce, bounce_psd]}
  - {from: l1_theta, to: front_stretch.3}
  - {from: l2_theta, to: rear_stretch.3}
  - {from: xdot, to: [x, front_stretch_rate.2, rear_stretch_rate.2]}
  - {from: l1_thetadot, to: front_stretch_rate.3}
  - {from: l2_thetadot, to: rear_stretch_rate.3}
  - {from: theta, to: [l1_theta, l2_theta, pitch, pitch_psd]}
  - {from: thetadot, to: [theta, l1_thetadot, l2_thetadot]}
  - {from: front_stretch, to: front_spring}
  - {from: front_stretch_rate, to: front_damper}
  - {from: front_spring, to: front_force.1}
  - {from: front_damper, to: front_force.2}
  - {from: rear_stretch, to: rear_spring}
  - {from: rear_stretch_rate, to: rear_damper}
  - {from: rear_spring, to: rear_force.1}
  - {from: rear_damper, to: rear_force.2}
  - {from: front_force, to: [front_on_x, front_on_theta]}
  - {from: rear_force, to: [rear_on_x, rear_on_theta]}
  - {from: front_on_x, to: xddot.1}
  - {from: rear_on_x, to: xddot.2}
  - {from: front_on_theta, to: thetaddot.1}
  - {from: rear_on_theta, to: thetaddot.2}
  - {from: xddot, to: xdot}
  - {from: thetaddot, to: thetadot}
