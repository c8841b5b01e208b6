/*
 * transfer_function.c -- y = N(s)/D(s) u for scalar u and y.
 *
 * num and den arrive highest power first: trimmed when written in s, as
 * written when given as lists.  Leading zeros of num are skipped; a zero
 * leading coefficient of den is an error (the order would be ambiguous).
 * Dividing through by den's leading coefficient gives
 *
 *   G(s) = (b0 s^n + b1 s^(n-1) + ... + bn) / (s^n + a1 s^(n-1) + ... + an)
 *
 * with n = deg den (the leading b's are zero when num is shorter).  The block
 * realises it in controllable canonical form.  Let z solve
 * z^(n) + a1 z^(n-1) + ... + an z = u; the states, in order, are
 *
 *   x1 = z, x2 = z', ..., xn = z^(n-1)
 *   dx_i/dt = x_(i+1)  (i < n),   dx_n/dt = u - (an x1 + ... + a1 xn)
 *   y = (bn - b0 an) x1 + ... + (b1 - b0 a1) xn + b0 u
 *
 * so x1 is the lowest-derivative state and xn the highest (for
 * k/(m s^2 + c s + k): y = (k/m) x1 and x2 = x1'); linearize, which
 * names states after their block, lists them in this order.  A strictly
 * proper G (deg num < deg den) has b0 = 0 and no direct feedthrough; a
 * proper one feeds u through with D = b0.  A degree-0 den is a pure
 * gain with no state.  x0, when given, is the initial (x1 ... xn);
 * otherwise zeros.  init precomputes the a's and the output row in
 * c->data, so output and derivatives are two short loops.
 */
#include "blocksim/block.h"
#include "family_lti.h"

enum { P_NUM, P_DEN, P_X0 };

static const bs_param_spec params[] = {
    {"num", BS_P_POLY, NULL, 1, "numerator: coefficients, highest power first, or in s"},
    {"den", BS_P_POLY, NULL, 1, "denominator: coefficients, or an expression in s"},
    {"x0", BS_P_VECTOR, NULL, 0, "initial canonical states x1 (= z) ... xn; default zeros"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *num = bs_setup_param(s, P_NUM);
    const bs_value *den = bs_setup_param(s, P_DEN);
    const bs_value *x0 = bs_setup_param(s, P_X0);
    if (lti_tf_check(s, num, den, "improper") < 0)
        return -1;
    if (num->n == 0)
        return bs_setup_error(s, num, "the numerator is empty");
    if (x0->n != 0 && x0->n != den->n - 1)
        return bs_setup_error(s, x0, "x0 has %d elements but the transfer function "
                              "has order %d", x0->n, den->n - 1);
    if (bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, lti_tf_direct(num, den) != 0.0);
    return 0;
}

static int widths(bs_setup *s)
{
    if (lti_tf_widths(s) < 0)
        return -1;
    if (bs_setup_is_final(s))
        bs_setup_states(s, bs_setup_param(s, P_DEN)->n - 1);
    return 0;
}

static int init(bs_ctx *c)
{
    const bs_value *x0 = &c->p[P_X0];
    lti_tf *tf = lti_tf_new(&c->p[P_NUM], &c->p[P_DEN]);
    if (!tf)
        return bs_block_error(c, "out of memory");
    for (int k = 0; k < tf->order; k++)
        c->x[k] = x0->n ? x0->v[k] : 0.0;
    c->data = tf;
    return 0;
}

static void output(bs_ctx *c)
{
    c->y[0][0] = lti_tf_output(c->data, c->x, c->u[0]);
}

static void derivatives(bs_ctx *c)
{
    lti_tf_state(c->data, c->x, c->u[0], c->dx);
}

/* The canonical form's coefficients, as init computes them. */
static void dependencies(const bs_ctx *c, bs_deps *d)
{
    const bs_value *num = &c->p[P_NUM], *den = &c->p[P_DEN];
    int n = den->n - 1;
    double direct = lti_tf_direct(num, den);
    if (direct != 0.0)
        bs_deps_output_input(d, 0, 0, 0, 0, direct);
    for (int k = 0; k < n; k++) {
        double a = lti_tf_a(den, k), row = lti_tf_row(num, den, k);
        if (row != 0.0)
            bs_deps_output_state(d, 0, 0, k, row);
        if (k + 1 < n)
            bs_deps_derivative_state(d, k, k + 1, 1.0);
        if (a != 0.0)
            bs_deps_derivative_state(d, n - 1, k, -a);
    }
    if (n > 0)
        bs_deps_derivative_input(d, n - 1, 0, 0, 1.0);
}

const bs_block_type bs_transfer_function_block = {
    .name = "transfer_function",
    .summary = "scalar transfer function N(s)/D(s), controllable canonical form",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .derivatives = derivatives,
    .linear = 1,
    .dependencies = dependencies,
};
