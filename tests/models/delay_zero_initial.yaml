# A delay of 0 is a wire (it feeds its input through: listed before the
# gain that drives it, it still comes after it in the schedule), and a
# delay of 0.5 shows its initial 0.25 until the clock's first value comes
# out at 0.5.  test_delay_zero_initial.
simulation:
  stop: 2
  output_interval: 0.01
blocks:
  now:
    type: transport_delay
    delay: 0
  late:
    type: transport_delay
    delay: 0.5
    initial: 0.25
  time:
    type: clock
  twice:
    type: gain
    gain: 2
  sc:
    type: scope
    inputs: 2
connections:
  - from: time
    to: twice
  - from: twice
    to: [now, late]
  - from: now
    to: sc.1
  - from: late
    to: sc.2
