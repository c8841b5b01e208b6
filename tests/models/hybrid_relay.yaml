# A relay with hysteresis around a first-order lag tau y' = u - y: the
# relay heats (u = 1) until y rises through 0.8, then cools (u = 0) until
# y falls through 0.3.  From y(0) = 0 the first switch is at tau ln 5;
# after it the limit cycle's period is tau (ln(0.8/0.3) + ln(0.7/0.2)).
# held_on starts on (initial: on) with its lag at 0.5, between the
# thresholds, and stays on until the lag falls to 0.3.  test_hybrid_relay.
parameters:
  tau: 0.5
simulation:
  stop: 10
  rtol: 1e-10
  atol: 1e-12
  output_interval: 0.01
blocks:
  thermostat:
    type: relay
    on_threshold: 0.8
    off_threshold: 0.3
    on_value: 0
    off_value: 1
  lag:
    type: transfer_function
    num: [1]
    den: [tau, 1]
  held_on:
    type: relay
    on_threshold: 0.8
    off_threshold: 0.3
    on_value: 0
    off_value: 1
    initial: "on"
  lag_on:
    type: transfer_function
    num: [1]
    den: [tau, 1]
    x0: [tau / 2]
  sc:
    type: scope
  sc_on:
    type: scope
connections:
  - from: thermostat
    to: lag
  - from: lag
    to: [thermostat, sc]
  - from: held_on
    to: lag_on
  - from: lag_on
    to: [held_on, sc_on]
