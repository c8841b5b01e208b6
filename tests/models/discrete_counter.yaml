# A counter: a unit delay in a loop with a sum (x_(k+1) = x_k + 1, x_0 =
# 0, so it shows k at the k-th hit; a unit delay breaks the loop), and a
# hold of the vector [t, 3].  Both every 0.1 s, sampled every 0.05 s.
# test_discrete_counter.
simulation:
  stop: 1
  output_interval: 0.05
blocks:
  count:
    type: unit_delay
    sample_time: 0.1
  one:
    type: constant
    value: 1
  next:
    type: sum
    signs: "++"
  time:
    type: clock
  three:
    type: constant
    value: 3
  pair:
    type: mux
  hold:
    type: zero_order_hold
    sample_time: 0.1
  sc:
    type: scope
    inputs: 2
connections:
  - from: one
    to: next.1
  - from: count
    to: [next.2, sc.1]
  - from: next
    to: count
  - from: time
    to: pair.1
  - from: three
    to: pair.2
  - from: pair
    to: hold
  - from: hold
    to: sc.2
