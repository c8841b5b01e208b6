/*
 * family_states.h -- what the elementwise blocks with one state per
 * element share: integrator, derivative, unit_delay, discrete_integrator,
 * and transport_delay (whose "state" is its history, started from
 * `initial`).
 *
 * Such a block is as wide as its input or its initial value, whichever
 * is longer; the initial value is one number (every element starts
 * there) or one per element.  Built on the public block API only; not a
 * block type itself (registry.c does not list it).
 */
#ifndef BLOCKS_FAMILY_STATES_H
#define BLOCKS_FAMILY_STATES_H

#include "blocksim/block.h"

/* Widths: the output as wide as the input or x0; on the final call the
   input must be that wide and x0 1 or that wide ("NAME has N elements but
   the input is M wide" at x0's mark, NAME the parameter's name), and then
   declare(s, width) -- bs_setup_states, bs_setup_discrete_states, or NULL
   for none.  0, or -1 with the error recorded. */
int states_widths(bs_setup *s, const bs_value *x0, const char *name,
                  void (*declare)(bs_setup *s, int n));
/* x[0 .. n-1] = x0, a single number expanded. */
void states_initial(double *x, int n, const bs_value *x0);
/* A discrete block's init: its states c->xd and its output before the
   first hit both x0. */
void states_start_discrete(bs_ctx *c, const bs_value *x0);

#endif
