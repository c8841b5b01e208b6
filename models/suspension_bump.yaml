# The 2-DOF suspension of models/suspension.yaml (Figure 11's equations of
# motion) driven over a speed bump at 20 km/h: a half-sine bump h = 50 mm
# high and L = 1 m long, d = 1 m ahead of the front wheel at t = 0.  The
# front wheel's road is a road_bump (height y1 and rate y1'); the rear
# wheel meets the same bump (l1 + l2)/V later, so its road is the front
# road through two transport delays of tau = (l1 + l2)/V = 0.45 s.  The
# half sine's rate jumps where a wheel meets and leaves the bump: the
# bump's two jumps are time events at d/V = 0.18 s and (d + L)/V =
# 0.36 s, and the delays let them out again exactly tau later.
#
#   blocksim run models/suspension_bump.yaml --events --plot
#
# A second method (test_suspension_bump, tests/models/suspension_bump_rear.yaml):
# the rear wheel with a road_bump of its own at d + l1 + l2 gives the same
# motion to the solver's tolerance.  docs/suspension.md, "Over a speed
# bump", has the run and the plot.
title: "2-DOF suspension over a speed bump at 20 km/h (rear road through a transport delay)"
parameters:
  m: 2000             # body mass (kg)
  J: 2500             # pitch inertia about the centre of mass (kg m^2)
  k1: 30000           # front stiffness, tyre and suspension (N/m)
  k2: 30000           # rear stiffness (N/m)
  c1: 3000            # front damping (N s/m)
  c2: 3000            # rear damping (N s/m)
  l1: 1               # centre of mass to front axle (m)
  l2: 1.5             # centre of mass to rear axle (m)
  V: 20               # speed (km/h)
  h: 0.05             # bump height (m)
  L: 1                # bump length along the road (m)
  d: 1                # where the bump starts, ahead of the front wheel at t = 0 (m)
  # derived
  v: V/3.6                    # speed (m/s): 5.556
  tau: (l1+l2)/v              # front wheel to rear wheel (s): 0.45
  T_end: 8                    # stop time (s): mode 1 decays as e^(-1.3 t)
simulation:
  stop: T_end
  output_interval: 0.001
  rtol: 1e-10
  atol: 1e-12
blocks:
  # the road under the front wheel, and under the rear one tau later
  y1:        {type: road_bump, height: h, length: L, speed: v, distance: d}  # y1, y1'
  y2:        {type: transport_delay, delay: tau}                             # y1(t - tau)
  y2dot:     {type: transport_delay, delay: tau}                             # y1'(t - tau)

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

connections:
  - {from: y1.height, to: [front_stretch.1, y2, road.1]}
  - {from: y1.rate, to: [front_stretch_rate.1, y2dot]}
  - {from: y2, to: [rear_stretch.1, road.2]}
  - {from: y2dot, to: rear_stretch_rate.1}
  - {from: x, to: [front_stretch.2, rear_stretch.2, bounce]}
  - {from: l1_theta, to: front_stretch.3}
  - {from: l2_theta, to: rear_stretch.3}
  - {from: xdot, to: [x, front_stretch_rate.2, rear_stretch_rate.2]}
  - {from: l1_thetadot, to: front_stretch_rate.3}
  - {from: l2_thetadot, to: rear_stretch_rate.3}
  - {from: theta, to: [l1_theta, l2_theta, pitch]}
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
