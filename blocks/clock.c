/*
 * clock.c -- y = t.
 *
 * The simulation time as a scalar signal: a source with no parameters.
 */
#include "blocksim/block.h"

static const bs_param_spec params[] = {
    {0}
};

static int setup(bs_setup *s)
{
    return bs_setup_ports(s, 0, 1);
}

static void output(bs_ctx *c)
{
    c->y[0][0] = c->t;
}

const bs_block_type bs_clock_block = {
    .name = "clock",
    .summary = "the simulation time: y = t",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .output = output,
    .linear = 1,
};
