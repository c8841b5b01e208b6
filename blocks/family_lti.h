/*
 * family_lti.h -- what the linear time-invariant blocks share: the
 * continuous and the discrete state space (state_space.c,
 * discrete_state_space.c) and the continuous and the discrete transfer
 * function (transfer_function.c, discrete_transfer_function.c).
 *
 * A continuous block and its discrete twin differ only in where their
 * states live (c->x or c->xd) and in what the state equation's right-hand
 * side becomes (dx/dt, or x_(k+1)); the shapes, the checks and their
 * messages, the normalisation of the coefficients and the arithmetic are
 * one, and are here.  Built on the public block API only; not a block
 * type itself (registry.c does not list it).
 */
#ifndef BLOCKS_FAMILY_LTI_H
#define BLOCKS_FAMILY_LTI_H

#include "blocksim/block.h"

/* ---- State space: A x + B u, y = C x + D u ------------------------------- */

/* A state-space block lists these five parameters first, in this order;
   its own (a sample time) follow. */
enum { LTI_A, LTI_B, LTI_C, LTI_D, LTI_X0 };

typedef struct {
    int n, m, p;       /* states, input width, output width                 */
    int direct;        /* 1: D has a nonzero element                        */
} lti_ss;

/* The input width m: B's columns, or 1 for a flat B of n > 1 elements,
   taken as the column n x 1 of a single input. */
int lti_ss_input_width(const bs_value *a, const bs_value *b);
/* 1 if some element of the matrix is nonzero (D: direct feedthrough). */
int lti_any_nonzero(const bs_value *matrix);
/* Setup: A square, B, C, D and x0 shaped to fit it, each error at the
   offending parameter.  0, or -1 with the error recorded. */
int lti_ss_check(bs_setup *s);
/* Widths: the output is C's rows; on the final call the input must be
   m wide.  0, or -1 with the error recorded (a whole widths() for a
   discrete block, whose states were declared in setup). */
int lti_ss_widths(bs_setup *s);
/* The shapes, from the block's parameters (c->p). */
void lti_ss_shape(lti_ss *ss, const bs_value *p);
/* y = C x + D u (u read only when D feeds through: without feedthrough
   u may not be computed yet in this pass). */
void lti_ss_output(const lti_ss *ss, const bs_value *p, const double *x, const double *u,
                   double *y);
/* next = A x + B u: dx/dt, or x_(k+1) (next must not be x). */
void lti_ss_state(const lti_ss *ss, const bs_value *p, const double *x, const double *u,
                  double *next);

/* ---- Transfer function: N/D in controllable canonical form ---------------
 *
 * num and den, highest power first, divided through by den's leading
 * coefficient:
 *
 *   (b0 v^n + b1 v^(n-1) + ... + bn) / (v^n + a1 v^(n-1) + ... + an)
 *
 * (v is s or z; n = deg den; the leading b's are zero when num is
 * shorter; leading zeros of num are skipped).  With the states x1 ... xn
 * (0-based k = 0 .. n-1):
 *
 *   next_k = x_(k+1)  (k < n-1),   next_(n-1) = u - (an x1 + ... + a1 xn)
 *   y = (bn - b0 an) x1 + ... + (b1 - b0 a1) xn + b0 u
 */

typedef struct {
    int order;         /* n = deg den = number of states                    */
    double direct;     /* b0: the feedthrough term                          */
    double coef[];     /* [0, n): a_(n-k) for state k; [n, 2n): output row  */
} lti_tf;

/* Setup: den not zero and with a nonzero leading coefficient, deg num <=
   deg den ("<improper> transfer function: numerator degree ..." with the
   block's word for it).  0, or -1 with the error recorded. */
int lti_tf_check(bs_setup *s, const bs_value *num, const bs_value *den, const char *improper);
/* Widths: a scalar in, a scalar out.  0, or -1 with the error recorded on
   the final call (a whole widths() for a discrete block). */
int lti_tf_widths(bs_setup *s);
/* b0, the feedthrough term. */
double lti_tf_direct(const bs_value *num, const bs_value *den);
/* a_(n-k), the weight of state k in next_(n-1). */
double lti_tf_a(const bs_value *den, int k);
/* (b_(n-k) - b0 a_(n-k)), the weight of state k in y. */
double lti_tf_row(const bs_value *num, const bs_value *den, int k);
/* The coefficients in one record (free() it); NULL: out of memory. */
lti_tf *lti_tf_new(const bs_value *num, const bs_value *den);
/* y from the states x and the input *u (read only when b0 != 0). */
double lti_tf_output(const lti_tf *tf, const double *x, const double *u);
/* next from x and *u: dx/dt, or x_(k+1); next may be x itself. */
void lti_tf_state(const lti_tf *tf, const double *x, const double *u, double *next);

#endif
