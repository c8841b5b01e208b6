/*
 * state_space.c -- dx/dt = A x + B u, y = C x + D u, x(t0) = x0.
 *
 * A is n x n, B n x m, C p x n and D p x m, each a list of rows; the
 * input is m wide and the output p wide.  D defaults to zeros and x0 to
 * zeros.  A matrix written as a flat list is one row, which suits C for a
 * single output; for B with a single input, where a row would be wrong,
 * a flat list of n elements (n > 1) is taken as the column n x 1, so
 * `B: [0, 1]` means [[0], [1]].  The shapes are checked in setup, at the
 * offending parameter.  Direct feedthrough only when some element of D is
 * nonzero.  The states are x1 ... xn in the order of A's rows.
 */
#include <stdlib.h>

#include "blocksim/block.h"
#include "family_lti.h"

/* A, B, C, D, x0 first, as family_lti.h wants them */
enum { P_A = LTI_A, P_B = LTI_B, P_C = LTI_C, P_D = LTI_D, P_X0 = LTI_X0 };

static const bs_param_spec params[] = {
    {"A", BS_P_MATRIX, NULL, 1, "state matrix, n x n"},
    {"B", BS_P_MATRIX, NULL, 1, "input matrix, n x m (a flat list of n: one input)"},
    {"C", BS_P_MATRIX, NULL, 1, "output matrix, p x n"},
    {"D", BS_P_MATRIX, NULL, 0, "feedthrough matrix, p x m; default zeros"},
    {"x0", BS_P_VECTOR, NULL, 0, "initial state, n numbers; default zeros"},
    {0}
};

static int setup(bs_setup *s)
{
    if (lti_ss_check(s) < 0 || bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, lti_any_nonzero(bs_setup_param(s, P_D)));
    return 0;
}

static int widths(bs_setup *s)
{
    if (lti_ss_widths(s) < 0)
        return -1;
    if (bs_setup_is_final(s))
        bs_setup_states(s, bs_setup_param(s, P_A)->rows);
    return 0;
}

static int init(bs_ctx *c)
{
    const bs_value *x0 = &c->p[P_X0];
    lti_ss *ss = calloc(1, sizeof *ss);
    if (!ss)
        return bs_block_error(c, "out of memory");
    lti_ss_shape(ss, c->p);
    for (int i = 0; i < ss->n; i++)
        c->x[i] = x0->n ? x0->v[i] : 0.0;
    c->data = ss;
    return 0;
}

static void output(bs_ctx *c)
{
    lti_ss_output(c->data, c->p, c->x, c->u[0], c->y[0]);
}

static void derivatives(bs_ctx *c)
{
    lti_ss_state(c->data, c->p, c->x, c->u[0], c->dx);
}

/* The nonzero elements of A, B, C and D (when it feeds through) are the
   partials. */
static void dependencies(const bs_ctx *c, bs_deps *d)
{
    const bs_value *a = &c->p[P_A], *b = &c->p[P_B], *cm = &c->p[P_C], *dm = &c->p[P_D];
    int n = a->rows, m = lti_ss_input_width(a, b), p = cm->rows;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            if (a->v[i * n + j] != 0.0)
                bs_deps_derivative_state(d, i, j, a->v[i * n + j]);
        for (int j = 0; j < m; j++)
            if (b->v[i * m + j] != 0.0)
                bs_deps_derivative_input(d, i, 0, j, b->v[i * m + j]);
    }
    for (int r = 0; r < p; r++) {
        for (int j = 0; j < n; j++)
            if (cm->v[r * n + j] != 0.0)
                bs_deps_output_state(d, 0, r, j, cm->v[r * n + j]);
        for (int j = 0; lti_any_nonzero(dm) && j < m; j++)
            if (dm->v[r * m + j] != 0.0)
                bs_deps_output_input(d, 0, r, 0, j, dm->v[r * m + j]);
    }
}

const bs_block_type bs_state_space_block = {
    .name = "state_space",
    .summary = "linear state space: dx/dt = A x + B u, y = C x + D u",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .derivatives = derivatives,
    .linear = 1,
    .dependencies = dependencies,
};
