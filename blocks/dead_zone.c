/*
 * dead_zone.c -- y = 0 inside [start, end], u - end above it, u - start
 * below it, elementwise (a bump stop's free travel, a backlash).
 *
 * As saturation.c (family_modes.h's limit modes): a mode per element (-1 below, 0 inside, +1 above)
 * decides the output, so the solver never integrates across a corner;
 * the functions u - end and u - start locate where it changes, and
 * set_mode reads it off u, keeping it on a tie.
 */
#include "blocksim/block.h"
#include "family_modes.h"

enum { P_START = MODES_LOWER, P_END = MODES_UPPER };

static const bs_param_spec params[] = {
    {"start", BS_P_NUMBER, "-1", 0, "lower end of the dead zone"},
    {"end", BS_P_NUMBER, "1", 0, "upper end of the dead zone (>= start)"},
    {0}
};

static int setup(bs_setup *s)
{
    return modes_limits_setup(s, params[P_START].name, params[P_END].name);
}

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++) {
        double u = c->u[0][i];
        c->y[0][i] = c->mode[i] > 0 ? u - c->p[P_END].num
                     : c->mode[i] < 0 ? u - c->p[P_START].num : 0.0;
    }
}

const bs_block_type bs_dead_zone_block = {
    .name = "dead_zone",
    .summary = "zero inside [start, end], u - end above, u - start below (zero crossings)",
    .params = params,
    .setup = setup,
    .widths = modes_limits_widths,
    .output = output,
    .zero_crossings = modes_limits_zero_crossings,
    .crossing = modes_limits_crossing,
    .set_mode = modes_limits_set_mode,
};
