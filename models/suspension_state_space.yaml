# Figure 8 of models/suspension.yaml with ONE block swapped: the
# transfer function fig8_X_Y1 is replaced by an equivalent state_space
# block.  Everything else -- the road sines, the other three transfer
# functions, the sums and the scopes -- is Figure 8 as it is there, so
# fig8_bounce must come out the same (tests/test_suspension.c checks it
# to 1e-9 m at every output time).
#
#   blocksim run models/suspension_state_space.yaml
#
# X/Y1 multiplied out (c1 = c2 = 3000: 7.5e6 s^3 + 1.0875e8 s^2 + 6.75e8 s
# + 3.375e9 over 5e6 s^4 + 3.45e7 s^3 + 4.0125e8 s^2 + 1.125e9 s + 5.625e9)
#
#   X/Y1 = (b3 s^3 + b2 s^2 + b1 s + b0) / (a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0)
#
# is, divided through by a4, z'''' + (a3/a4) z''' + ... + (a0/a4) z = y1
# and x = (b3 z''' + b2 z'' + b1 z' + b0 z)/a4: controllable canonical
# form with the state (z, z', z'', z''').  The coefficients are written
# in the parameters, so -p c1=1000 -p c2=1000 still works.
title: "suspension Figure 8 with X/Y1 as a state_space block"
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
  A: 0.01
  lambda: 5
  w: 2*pi*(V/3.6)/lambda
  phi: 2*pi*(l1+l2)/lambda
  T_end: 60
  # den = M11 M22 - M12^2 (see models/suspension.yaml), by powers of s
  a4: m*J
  a3: m*(c2*l2^2+c1*l1^2) + J*(c1+c2)
  a2: m*(k2*l2^2+k1*l1^2) + (c1+c2)*(c2*l2^2+c1*l1^2) + J*(k1+k2) - (c2*l2-c1*l1)^2
  a1: (c1+c2)*(k2*l2^2+k1*l1^2) + (k1+k2)*(c2*l2^2+c1*l1^2) - 2*(c2*l2-c1*l1)*(k2*l2-k1*l1)
  a0: (k1+k2)*(k2*l2^2+k1*l1^2) - (k2*l2-k1*l1)^2
  # num of X/Y1 = (c1 s + k1) M22 + (c1 l1 s + k1 l1) M12, by powers of s
  b3: c1*J
  b2: c1*(c2*l2^2+c1*l1^2) + k1*J + c1*l1*(c2*l2-c1*l1)
  b1: c1*(k2*l2^2+k1*l1^2) + k1*(c2*l2^2+c1*l1^2) + c1*l1*(k2*l2-k1*l1) + k1*l1*(c2*l2-c1*l1)
  b0: k1*(k2*l2^2+k1*l1^2) + k1*l1*(k2*l2-k1*l1)
simulation:
  stop: T_end
  output_interval: 0.0005
  rtol: 1e-10
  atol: 1e-12
blocks:
  fig8_y1: {type: sine, amplitude: A, frequency: w}
  fig8_y2: {type: sine, amplitude: A, frequency: w, phase: -phi}

  # THE SWAPPED BLOCK: X/Y1 as dx/dt = A x + B y1, x_bounce = C x
  fig8_X_Y1:
    type: state_space
    A: [[0, 1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0, 1],
        [-a0/a4, -a1/a4, -a2/a4, -a3/a4]]
    B: [0, 0, 0, 1]
    C: [b0/a4, b1/a4, b2/a4, b3/a4]

  # the rest of Figure 8, unchanged
  fig8_Theta_Y1:
    type: transfer_function
    num: "-(c1*l1*s + k1*l1)*(m*s^2 + (c1+c2)*s + k1+k2)
          - (c1*s + k1)*((c2*l2-c1*l1)*s + k2*l2-k1*l1)"
    den: &den "(m*s^2 + (c1+c2)*s + k1+k2)*(J*s^2 + (c2*l2^2+c1*l1^2)*s + k2*l2^2+k1*l1^2)
               - ((c2*l2-c1*l1)*s + k2*l2-k1*l1)^2"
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
