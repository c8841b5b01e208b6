# Figure 8 of models/suspension.yaml driven over a kerb instead of the
# sinusoidal road: the two road sines are swapped for steps.  The front
# wheel climbs a 10 mm kerb at t = t_kerb; the rear wheel, l1 + l2 behind
# it, reaches the kerb (l1 + l2)/(V/3.6) = 0.18 s later.  The four
# transfer functions, the sums and the scopes are Figure 8's, unchanged.
#
#   blocksim run models/suspension_kerb.yaml
#
# With both wheels up by h the body settles at x = h, θ = 0 (the static
# equations K [x; θ] = [k1 + k2; k2 l2 - k1 l1] h are solved by x = h,
# θ = 0): the transient in between is what the dampers are for.
title: "suspension over a 10 mm kerb: Figure 8 with the road sines swapped for steps"
parameters:
  m: 2000
  J: 2500
  k1: 30000
  k2: 30000
  c1: 3000
  c2: 3000
  l1: 1
  l2: 1.5
  V: 50
  h: 0.01                     # kerb height (m)
  t_kerb: 1                   # when the front wheel reaches it (s)
  delay: (l1+l2)/(V/3.6)      # the rear wheel's lag (s): 0.18
simulation:
  stop: 10
  output_interval: 0.0005
  rtol: 1e-10
  atol: 1e-12
blocks:
  # THE SWAPPED BLOCKS: road heights as steps (a kerb), not sines
  fig8_y1: {type: step, time: t_kerb, final: h}
  fig8_y2: {type: step, time: t_kerb + delay, final: h}

  # the rest of Figure 8, unchanged
  fig8_X_Y1:
    type: transfer_function
    num: "(c1*s + k1)*(J*s^2 + (c2*l2^2+c1*l1^2)*s + k2*l2^2+k1*l1^2)
          + (c1*l1*s + k1*l1)*((c2*l2-c1*l1)*s + k2*l2-k1*l1)"
    den: &den "(m*s^2 + (c1+c2)*s + k1+k2)*(J*s^2 + (c2*l2^2+c1*l1^2)*s + k2*l2^2+k1*l1^2)
               - ((c2*l2-c1*l1)*s + k2*l2-k1*l1)^2"
  fig8_Theta_Y1:
    type: transfer_function
    num: "-(c1*l1*s + k1*l1)*(m*s^2 + (c1+c2)*s + k1+k2)
          - (c1*s + k1)*((c2*l2-c1*l1)*s + k2*l2-k1*l1)"
    den: *den
  fig8_X_Y2:
    type: transfer_function
    num: "(c2*s + k2)*(J*s^2 + (c2*l2^2+c1*l1^2)*s + k2*l2^2+k1*l1^2)
          - (c2*l2*s + k2*l2)*((c2*l2-c1*l1)*s + k2*l2-k1*l1)"
    den: *den
  fig8_Theta_Y2:
    type: transfer_function
    num: "(c2*l2*s + k2*l2)*(m*s^2 + (c1+c2)*s + k1+k2)
          - (c2*s + k2)*((c2*l2-c1*l1)*s + k2*l2-k1*l1)"
    den: *den
  fig8_x:      {type: sum, signs: "++"}
  fig8_theta:  {type: sum, signs: "++"}
  fig8_bounce: {type: scope, scale: 1000, unit: mm}
  fig8_pitch:  {type: scope, scale: 1000, unit: mrad}
connections:
  - {from: fig8_y1, to: [fig8_X_Y1, fig8_Theta_Y1]}
  - {from: fig8_y2, to: [fig8_X_Y2, fig8_Theta_Y2]}
  - {from: fig8_X_Y1, to: fig8_x.1}
  - {from: fig8_X_Y2, to: fig8_x.2}
  - {from: fig8_Theta_Y1, to: fig8_theta.1}
  - {from: fig8_Theta_Y2, to: fig8_theta.2}
  - {from: fig8_x, to: fig8_bounce}
  - {from: fig8_theta, to: fig8_pitch}
