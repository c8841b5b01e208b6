# A run from t = 2 to t = 4 (simulation.start != 0), the output grid left
# to its default (stop - start)/1000 = 0.002 s.  Used by
# test_engine_start_time:
#   area  = 1 + integral from 2 to t of s ds = 1 + (t^2 - 4)/2
#   early = a step at t = 1, before the start: final (7) from the start
#   late  = a step at t = 3 into an integrator: max(0, t - 3)
#   wave  = sin(t), the sine's own time
#   spectrum: 10 Hz over [2, 4): 20 samples, bins 0.5 Hz apart
simulation:
  start: 2
  stop: 4
  rtol: 1e-10
  atol: 1e-12
blocks:
  clk: {type: clock}
  area: {type: integrator, x0: 1}
  early: {type: step, time: 1, initial: -7, final: 7}
  late_step: {type: step, time: 3}
  late: {type: integrator}
  wave: {type: sine}
  sc: {type: scope, inputs: 5}
  spectrum: {type: psd, sample_rate: 10}
connections:
  - {from: clk, to: [area, sc.1]}
  - {from: area, to: sc.2}
  - {from: early, to: sc.3}
  - {from: late_step, to: late}
  - {from: late, to: sc.4}
  - {from: wave, to: [sc.5, spectrum]}
