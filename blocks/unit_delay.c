/*
 * unit_delay.c -- y_k = u_(k-1): the input at the previous sample hit,
 * x0 before; elementwise (z^-1).
 *
 * One discrete state per element: output() shows it, update() (after
 * every output at the hit) stores the input for the next hit.  No direct
 * feedthrough, so a unit delay breaks a discrete feedback loop as an
 * integrator breaks a continuous one.  init writes x0 to the output too,
 * which is what it shows before its first hit.
 */
#include "blocksim/block.h"
#include "family_states.h"

enum { P_SAMPLE_TIME, P_OFFSET, P_X0 };

static const bs_param_spec params[] = {
    {"sample_time", BS_P_NUMBER, NULL, 1, "seconds between hits (> 0)"},
    {"offset", BS_P_NUMBER, "0", 0, "hits at offset + k sample_time (0 <= offset < sample_time)"},
    {"x0", BS_P_VECTOR, "0", 0, "output until the first update: one number, or one per element"},
    {0}
};

static int setup(bs_setup *s)
{
    if (bs_setup_sample_params(s, bs_setup_param(s, P_SAMPLE_TIME),
                               bs_setup_param(s, P_OFFSET)) ||
        bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, 0);
    return 0;
}

static int widths(bs_setup *s)
{
    return states_widths(s, bs_setup_param(s, P_X0), params[P_X0].name, bs_setup_discrete_states);
}

static int init(bs_ctx *c)
{
    states_start_discrete(c, &c->p[P_X0]);
    return 0;
}

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nxd; i++)
        c->y[0][i] = c->xd[i];
}

static void update(bs_ctx *c)
{
    for (int i = 0; i < c->nxd; i++)
        c->xd[i] = c->u[0][i];
}

const bs_block_type bs_unit_delay_block = {
    .name = "unit_delay",
    .summary = "discrete delay by one sample: y_k = u_(k-1) (z^-1)",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .update = update,
    .linear = 1,
};
