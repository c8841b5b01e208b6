# expect: 15:49: aliases expand the model to more than 1000000 values (here '*r4'): write such a model out, or build it from C
parameters:
  k: 1
simulation:
  stop: 1
blocks:
  g:
    type: gain
    gain:
      - &r0 [k, k, k, k, k, k, k, k, k, k]
      - &r1 [*r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0, *r0]
      - &r2 [*r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1, *r1]
      - &r3 [*r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2, *r2]
      - &r4 [*r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3, *r3]
      - &r5 [*r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4, *r4]
      - [*r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5, *r5]
# schema: invalid
