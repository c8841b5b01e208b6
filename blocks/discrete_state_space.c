/*
 * discrete_state_space.c -- x_(k+1) = A x_k + B u_k, y_k = C x_k + D u_k,
 * x_0 = x0, sampled every T.
 *
 * The shapes are state_space's (A n x n, B n x m -- a flat list of n is
 * the column of a single input --, C p x n, D p x m, default zeros),
 * checked in setup at the offending parameter.  The n states are
 * discrete (c->xd); update() computes all of x_(k+1) from x_k before
 * storing it.  Direct feedthrough only when D has a nonzero element.
 */
#include <stdlib.h>
#include <string.h>

#include "blocksim/block.h"
#include "family_lti.h"

/* A, B, C, D, x0 first, as family_lti.h wants them */
enum { P_A = LTI_A, P_B = LTI_B, P_C = LTI_C, P_D = LTI_D, P_X0 = LTI_X0, P_SAMPLE_TIME,
       P_OFFSET };

static const bs_param_spec params[] = {
    {"A", BS_P_MATRIX, NULL, 1, "state matrix, n x n"},
    {"B", BS_P_MATRIX, NULL, 1, "input matrix, n x m (a flat list of n: one input)"},
    {"C", BS_P_MATRIX, NULL, 1, "output matrix, p x n"},
    {"D", BS_P_MATRIX, NULL, 0, "feedthrough matrix, p x m; default zeros"},
    {"x0", BS_P_VECTOR, NULL, 0, "initial state, n numbers; default zeros"},
    {"sample_time", BS_P_NUMBER, NULL, 1, "seconds between hits (> 0)"},
    {"offset", BS_P_NUMBER, "0", 0, "hits at offset + k sample_time (0 <= offset < sample_time)"},
    {0}
};

typedef struct {
    lti_ss ss;         /* the shapes                                        */
    double next[];     /* x_(k+1) while it is computed                      */
} dss_data;

static int setup(bs_setup *s)
{
    if (lti_ss_check(s) < 0 ||
        bs_setup_sample_params(s, bs_setup_param(s, P_SAMPLE_TIME),
                               bs_setup_param(s, P_OFFSET)) ||
        bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, lti_any_nonzero(bs_setup_param(s, P_D)));
    bs_setup_discrete_states(s, bs_setup_param(s, P_A)->rows);
    return 0;
}

static int init(bs_ctx *c)
{
    const bs_value *x0 = &c->p[P_X0];
    int n = c->p[P_A].rows;
    dss_data *ss = calloc(1, sizeof *ss + (size_t)n * sizeof(double));
    if (!ss)
        return bs_block_error(c, "out of memory");
    lti_ss_shape(&ss->ss, c->p);
    for (int i = 0; i < n; i++)
        c->xd[i] = x0->n ? x0->v[i] : 0.0;
    c->data = ss;
    return 0;
}

static void output(bs_ctx *c)
{
    const dss_data *ss = c->data;
    lti_ss_output(&ss->ss, c->p, c->xd, c->u[0], c->y[0]);
}

static void update(bs_ctx *c)
{
    dss_data *ss = c->data;
    lti_ss_state(&ss->ss, c->p, c->xd, c->u[0], ss->next);
    memcpy(c->xd, ss->next, (size_t)ss->ss.n * sizeof *c->xd);
}

const bs_block_type bs_discrete_state_space_block = {
    .name = "discrete_state_space",
    .summary = "discrete linear state space: x_(k+1) = A x_k + B u_k, y_k = C x_k + D u_k",
    .params = params,
    .setup = setup,
    .widths = lti_ss_widths,
    .init = init,
    .output = output,
    .update = update,
    .linear = 1,
};
