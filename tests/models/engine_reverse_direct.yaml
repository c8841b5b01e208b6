# A state-space block with D != 0 and a proper transfer function, written
# before the source they read: their direct feedthrough must put the
# source first in the schedule.  u = 1 + sin 2t;
#   ss: x' = -x + u, y = x + 2 u;   tf: (3 s + 1)/(s + 1) = 3 - 2/(s + 1), y = 3 u - 2 x
# with x = 1 - e^-t + (sin 2t - 2 cos 2t + 2 e^-t)/5.  Used by
# test_engine_schedule_order.
simulation: {stop: 1, output_interval: 0.25, rtol: 1e-10, atol: 1e-12}
blocks:
  sc: {type: scope, inputs: 2}
  ss: {type: state_space, A: [[-1]], B: [[1]], C: [[1]], D: [[2]]}
  tf: {type: transfer_function, num: [3, 1], den: [1, 1]}
  u: {type: sine, amplitude: 1, frequency: 2, bias: 1}
connections:
  - {from: u, to: [ss, tf]}
  - {from: ss, to: sc.1}
  - {from: tf, to: sc.2}
