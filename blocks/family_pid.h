/*
 * family_pid.h -- what the continuous and the discrete PID controllers
 * (pid.c, discrete_pid.c) share: the parallel form's unclipped output
 *
 *   v = P e + I xi + D N (e - xf)
 *
 * on the states xi (the integral) and xf (the filtered error), the check
 * of `limits` and the feedthrough rule.  Where the states live (c->x or
 * c->xd), how they advance and how the output is clipped differ, and
 * stay in each block.  Built on the public block API only; not a block
 * type itself (registry.c does not list it).
 */
#ifndef BLOCKS_FAMILY_PID_H
#define BLOCKS_FAMILY_PID_H

#include "blocksim/block.h"

/* A pid block lists these six parameters first, in this order; its own
   (a sample time) follow. */
enum { PID_P, PID_I, PID_D, PID_N, PID_LIMITS, PID_X0 };
/* The states, in this order. */
enum { PID_XI, PID_XF };

/* Setup: limits absent, or [lower, upper] with lower < upper.  0, or -1
   with the error recorded. */
int pid_check_limits(bs_setup *s);
/* Direct feedthrough unless P = D = 0. */
int pid_feedthrough(bs_setup *s);
/* v from the states x (xi, xf) and the error c->u[0][0], read only with
   feedthrough (without it u may not be computed yet in this pass). */
double pid_unclipped(const bs_ctx *c, const double *x);

#endif
