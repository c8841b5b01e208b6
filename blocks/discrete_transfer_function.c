/*
 * discrete_transfer_function.c -- y = N(z)/D(z) u, sampled every T, for
 * scalar u and y.
 *
 * num and den are in z, highest power first: coefficient lists, or
 * expressions in z such as "(z - 0.5)^2" (trimmed).  As for the
 * continuous transfer_function, leading zeros of num are skipped, a zero
 * leading coefficient of den is an error and deg num <= deg den.
 * Dividing by den's leading coefficient,
 *
 *   H(z) = (b0 z^n + ... + bn) / (z^n + a1 z^(n-1) + ... + an),
 *
 * realised in controllable canonical form with discrete states
 * x1 ... xn (the difference equation's memory):
 *
 *   x_i(k+1) = x_(i+1)(k)  (i < n),  x_n(k+1) = u_k - (an x1 + ... + a1 xn)
 *   y_k = (bn - b0 an) x1 + ... + (b1 - b0 a1) xn + b0 u_k,
 *
 * which is y_k = b0 u_k + ... + bn u_(k-n) - a1 y_(k-1) - ... - an y_(k-n)
 * from rest.  Direct feedthrough only when b0 != 0.
 */
#include "blocksim/block.h"
#include "family_lti.h"

enum { P_NUM, P_DEN, P_SAMPLE_TIME, P_OFFSET };

static const bs_param_spec params[] = {
    {"num", BS_P_POLY_Z, NULL, 1, "numerator: coefficients, highest power first, or in z"},
    {"den", BS_P_POLY_Z, NULL, 1, "denominator: coefficients, or an expression in z"},
    {"sample_time", BS_P_NUMBER, NULL, 1, "seconds between hits (> 0)"},
    {"offset", BS_P_NUMBER, "0", 0, "hits at offset + k sample_time (0 <= offset < sample_time)"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *num = bs_setup_param(s, P_NUM), *den = bs_setup_param(s, P_DEN);
    if (lti_tf_check(s, num, den, "improper (non-causal)") < 0 ||
        bs_setup_sample_params(s, bs_setup_param(s, P_SAMPLE_TIME),
                               bs_setup_param(s, P_OFFSET)) ||
        bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, lti_tf_direct(num, den) != 0.0);
    bs_setup_discrete_states(s, den->n - 1);
    return 0;
}

static int init(bs_ctx *c)
{
    if (!(c->data = lti_tf_new(&c->p[P_NUM], &c->p[P_DEN])))
        return bs_block_error(c, "out of memory");
    return 0;
}

static void output(bs_ctx *c)
{
    c->y[0][0] = lti_tf_output(c->data, c->xd, c->u[0]);
}

/* x_(k+1) in place: lti_tf_state reads each state before it overwrites it. */
static void update(bs_ctx *c)
{
    lti_tf_state(c->data, c->xd, c->u[0], c->xd);
}

const bs_block_type bs_discrete_transfer_function_block = {
    .name = "discrete_transfer_function",
    .summary = "scalar discrete transfer function N(z)/D(z) sampled every sample_time",
    .params = params,
    .setup = setup,
    .widths = lti_tf_widths,
    .init = init,
    .output = output,
    .update = update,
    .linear = 1,
};
