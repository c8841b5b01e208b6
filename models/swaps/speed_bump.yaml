# The sine road of models/suspension.yaml replaced by a speed bump, met
# at 20 km/h: a half sine h = 50 mm high and L = 1 m long, d = 1 m ahead
# of the front wheel at t = 0, under the rear wheel l1 + l2 later.
#   blocksim run models/suspension.yaml --with models/swaps/speed_bump.yaml
# Figure 11 takes the bump's height and its rate (road_bump's two
# outputs, into the springs and the dampers); Figure 8, through its
# transfer functions, the height only.  Both are the same car, so their
# bounce and pitch agree (test_swap_speed_bump), and agree with
# models/suspension_bump.yaml, where the rear road is the front road
# through a transport delay.
swap: "the road sines replaced by a speed bump (road_bump) met at 20 km/h"
parameters:
  V: 20                       # speed (km/h)
  h: 0.05                     # bump height (m)
  L: 1                        # bump length (m)
  d: 1                        # where it starts, ahead of the front wheel (m)
  T_end: 8                    # stop time (s)
  T_psd: 8                    # the spectra's record (s)
remove: [fig8_y1, fig8_y2, fig11_y1, fig11_y2, fig11_y1dot, fig11_y2dot]
blocks:
  front_bump: {type: road_bump, height: h, length: L, speed: V/3.6, distance: d}
  rear_bump:  {type: road_bump, height: h, length: L, speed: V/3.6, distance: d + l1 + l2}
connections:
  - {from: front_bump.height, to: [fig8_X_Y1, fig8_Theta_Y1, fig11_front_stretch.1]}
  - {from: rear_bump.height, to: [fig8_X_Y2, fig8_Theta_Y2, fig11_rear_stretch.1]}
  - {from: front_bump.rate, to: fig11_front_stretch_rate.1}
  - {from: rear_bump.rate, to: fig11_rear_stretch_rate.1}
