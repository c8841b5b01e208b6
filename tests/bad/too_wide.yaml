# expect: 29:3: block 'm25' (mux): a signal wider than 16777216 values
# Each mux doubles the width: the 25th would be 2^25 values wide.
blocks:
  m0: {type: constant, value: 1}
  m1: {type: mux, inputs: 2}
  m2: {type: mux, inputs: 2}
  m3: {type: mux, inputs: 2}
  m4: {type: mux, inputs: 2}
  m5: {type: mux, inputs: 2}
  m6: {type: mux, inputs: 2}
  m7: {type: mux, inputs: 2}
  m8: {type: mux, inputs: 2}
  m9: {type: mux, inputs: 2}
  m10: {type: mux, inputs: 2}
  m11: {type: mux, inputs: 2}
  m12: {type: mux, inputs: 2}
  m13: {type: mux, inputs: 2}
  m14: {type: mux, inputs: 2}
  m15: {type: mux, inputs: 2}
  m16: {type: mux, inputs: 2}
  m17: {type: mux, inputs: 2}
  m18: {type: mux, inputs: 2}
  m19: {type: mux, inputs: 2}
  m20: {type: mux, inputs: 2}
  m21: {type: mux, inputs: 2}
  m22: {type: mux, inputs: 2}
  m23: {type: mux, inputs: 2}
  m24: {type: mux, inputs: 2}
  m25: {type: mux, inputs: 2}
connections:
  - {from: m0, to: [m1.1, m1.2]}
  - {from: m1, to: [m2.1, m2.2]}
  - {from: m2, to: [m3.1, m3.2]}
  - {from: m3, to: [m4.1, m4.2]}
  - {from: m4, to: [m5.1, m5.2]}
  - {from: m5, to: [m6.1, m6.2]}
  - {from: m6, to: [m7.1, m7.2]}
  - {from: m7, to: [m8.1, m8.2]}
  - {from: m8, to: [m9.1, m9.2]}
  - {from: m9, to: [m10.1, m10.2]}
  - {from: m10, to: [m11.1, m11.2]}
  - {from: m11, to: [m12.1, m12.2]}
  - {from: m12, to: [m13.1, m13.2]}
  - {from: m13, to: [m14.1, m14.2]}
  - {from: m14, to: [m15.1, m15.2]}
  - {from: m15, to: [m16.1, m16.2]}
  - {from: m16, to: [m17.1, m17.2]}
  - {from: m17, to: [m18.1, m18.2]}
  - {from: m18, to: [m19.1, m19.2]}
  - {from: m19, to: [m20.1, m20.2]}
  - {from: m20, to: [m21.1, m21.2]}
  - {from: m21, to: [m22.1, m22.2]}
  - {from: m22, to: [m23.1, m23.2]}
  - {from: m23, to: [m24.1, m24.2]}
  - {from: m24, to: [m25.1, m25.2]}
