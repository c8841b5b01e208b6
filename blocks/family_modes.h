/*
 * family_modes.h -- the modes and zero crossings that elementwise
 * switching blocks share: sign, abs and coulomb_friction switch on the
 * sign of u; saturation and dead_zone on two limits; relay on two
 * thresholds, with hysteresis.
 *
 * Each element of the input has one mode (c->mode[i]) and a fixed number
 * of zero-crossing functions (element i's are i*k ... i*k + k-1); the
 * block computes its output from the mode only, and the functions here
 * declare, locate and settle the modes (see "Zero crossings and modes"
 * in blocksim/block.h).  A block names these functions in its ops
 * struct's slots, or calls them from its own.  Built on the public block
 * API only; not a block type itself (registry.c does not list it).
 */
#ifndef BLOCKS_FAMILY_MODES_H
#define BLOCKS_FAMILY_MODES_H

#include "blocksim/block.h"

/* ---- Any elementwise mode block ------------------------------------------ */

/* Setup: one input, one output. */
int modes_setup(bs_setup *s);
/* Widths: the output as wide as the input; on the final call one mode per
   element and per_element zero-crossing functions each, the j-th of
   every element with direction directions[j] (directions NULL: both). */
int modes_widths(bs_setup *s, int per_element, const int *directions);
/* Two functions per element, u - first and u - second. */
void modes_thresholds(bs_ctx *c, double first, double second);

/* ---- Sign modes: the mode is sign(u) -------------------------------------
 *
 * +1 or -1, switched where u crosses zero (the function is u itself); 0
 * only where u is zero and stays so (set_mode keeps the present mode on
 * a tie, and the engine starts a mode the way u is heading).  The slots
 * of a block whose output is a function of (mode, u). */

int modes_sign_widths(bs_setup *s);                        /* one function u */
void modes_sign_zero_crossings(bs_ctx *c);                 /* zc_i = u_i */
void modes_sign_crossing(bs_ctx *c, const int *direction); /* mode = direction */
int modes_sign_set_mode(bs_ctx *c);                        /* mode = sign(u) */

/* ---- Limit modes: below, inside, above [lower, upper] ---------------------
 *
 * -1 below lower, 0 inside, +1 above upper, located by the functions
 * u - upper and u - lower: rising through upper is "above", falling back
 * through it "inside", and likewise at lower.  set_mode reads the mode
 * off u and keeps it on a tie (u exactly at a limit) -- except that at
 * one limit in the other's mode the element is inside.  A limits block
 * lists lower and upper first in its parameter table, whatever it calls
 * them. */

enum { MODES_LOWER, MODES_UPPER };

/* One value v's limit mode, from its present mode (the rule above; a pid
   uses it on its unclipped output). */
int modes_limit_region(double v, double lower, double upper, int mode);
/* The limit mode after a crossing: to_upper and to_lower are the
   directions in which v - upper and v - lower crossed zero (0: not). */
int modes_limit_cross(int mode, int to_upper, int to_lower);

/* Setup: lower <= upper (the error at upper's mark, in the block's names
   for the two), then one input and one output.  0, or -1 with the error
   recorded. */
int modes_limits_setup(bs_setup *s, const char *lower, const char *upper);
int modes_limits_widths(bs_setup *s);                        /* two functions */
void modes_limits_zero_crossings(bs_ctx *c);
void modes_limits_crossing(bs_ctx *c, const int *direction);
int modes_limits_set_mode(bs_ctx *c);

#endif
