# Discrete blocks on the samples u_k = sin(0.37 t_k), t_k = k T, T = 0.01,
# over 10^5 steps: three discrete integrators (forward Euler, backward
# Euler, trapezoidal, gain 2, x0 1) and the transfer function
# (0.5 z + 0.2) / (z^2 - 1.2 z + 0.5), once as coefficient lists and once
# in z, and the state space x_(k+1) = A x_k + B u_k, y_k = C x_k + D u_k
# with A = [0.9 0.1; -0.2 0.8], B = [1; 0.5], C = [1 -1], D = 0.3,
# x_0 = [1, 0], and a discrete PID (P 0.5, I 2, D 0.1, N 20, limits
# [-0.6, 0.6], x0 0.1).  The scope samples on the same grid.  test_discrete_difference
# runs the difference equations beside them.
parameters:
  T: 0.01
simulation:
  stop: 1000
  output_interval: T
blocks:
  u:
    type: sine
    frequency: 0.37
  fe:
    type: discrete_integrator
    sample_time: T
    method: forward_euler
    gain: 2
    x0: 1
  be:
    type: discrete_integrator
    sample_time: T
    method: backward_euler
    gain: 2
    x0: 1
  tr:
    type: discrete_integrator
    sample_time: T
    method: trapezoidal
    gain: 2
    x0: 1
  h:
    type: discrete_transfer_function
    sample_time: T
    num: [0.5, 0.2]
    den: [1, -1.2, 0.5]
  hz:
    type: discrete_transfer_function
    sample_time: T
    num: "0.5*z + 0.2"
    den: "(z - 0.6)^2 + 0.14"
  ss:
    type: discrete_state_space
    sample_time: T
    A: [[0.9, 0.1], [-0.2, 0.8]]
    B: [1, 0.5]
    C: [1, -1]
    D: 0.3
    x0: [1, 0]
  pid:
    type: discrete_pid
    sample_time: T
    P: 0.5
    I: 2
    D: 0.1
    N: 20
    limits: [-0.6, 0.6]
    x0: 0.1
  sc:
    type: scope
    inputs: 8
connections:
  - from: u
    to: [fe, be, tr, h, hz, ss, pid, sc.1]
  - from: fe
    to: sc.2
  - from: be
    to: sc.3
  - from: tr
    to: sc.4
  - from: h
    to: sc.5
  - from: hz
    to: sc.6
  - from: ss
    to: sc.7
  - from: pid
    to: sc.8
