/*
 * derivative.c -- y = s/(tau s + 1) u: the derivative of u seen through a
 * first-order filter of time constant tau; elementwise.
 *
 * One state per element, the filtered input x (x' = (u - x)/tau), and
 * y = (u - x)/tau = x'.  tau > 0 is required: a pure derivative is not a
 * causal block, and the smaller tau is the closer y comes to du/dt and
 * the stiffer the model (tau sets a pole at -1/tau).  x0 is the filter's
 * initial state: give u(t0) to start from y = 0 when u does not start at
 * zero.  Direct feedthrough.
 */
#include <math.h>

#include "blocksim/block.h"
#include "family_states.h"

enum { P_TAU, P_X0 };

static const bs_param_spec params[] = {
    {"time_constant", BS_P_NUMBER, NULL, 1, "filter time constant tau (s, > 0)"},
    {"x0", BS_P_VECTOR, "0", 0, "initial filtered input: one number, or one per element"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *tau = bs_setup_param(s, P_TAU);
    if (!(tau->num > 0 && isfinite(tau->num)))
        return bs_setup_error(s, tau, "time_constant must be a positive time, not %g", tau->num);
    return bs_setup_ports(s, 1, 1);
}

static int widths(bs_setup *s)
{
    return states_widths(s, bs_setup_param(s, P_X0), params[P_X0].name, bs_setup_states);
}

static int init(bs_ctx *c)
{
    states_initial(c->x, c->nx, &c->p[P_X0]);
    return 0;
}

static void output(bs_ctx *c)
{
    double tau = c->p[P_TAU].num;
    for (int i = 0; i < c->nx; i++)
        c->y[0][i] = (c->u[0][i] - c->x[i]) / tau;
}

static void derivatives(bs_ctx *c)
{
    double tau = c->p[P_TAU].num;
    for (int i = 0; i < c->nx; i++)
        c->dx[i] = (c->u[0][i] - c->x[i]) / tau;
}

const bs_block_type bs_derivative_block = {
    .name = "derivative",
    .summary = "filtered derivative s/(tau s + 1)",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .derivatives = derivatives,
    .linear = 1,
};
