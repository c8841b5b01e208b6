/*
 * saturation.c -- y = u clipped to [lower, upper], elementwise.
 *
 * Each element has a mode: -1 below, 0 inside, +1 above, and the output
 * follows the mode only (inside: y = u, even where the solver tries a
 * point past a limit), so the solver never integrates across a corner.
 * Two zero-crossing functions per element, u - upper and u - lower, tell
 * the engine where the mode changes: rising through upper is "above",
 * falling back through it "inside", and likewise at lower.  set_mode
 * reads the mode off u (at the start, and after a jump elsewhere) and
 * keeps it on a tie, u exactly at a limit.  These are family_modes.h's
 * limit modes; the block's own part is its output.
 */
#include "blocksim/block.h"
#include "family_modes.h"

enum { P_LOWER = MODES_LOWER, P_UPPER = MODES_UPPER };

static const bs_param_spec params[] = {
    {"lower", BS_P_NUMBER, "-1", 0, "lower limit"},
    {"upper", BS_P_NUMBER, "1", 0, "upper limit (>= lower)"},
    {0}
};

static int setup(bs_setup *s)
{
    return modes_limits_setup(s, params[P_LOWER].name, params[P_UPPER].name);
}

static void output(bs_ctx *c)
{
    const double *u = c->u[0];
    double *y = c->y[0];
    for (int i = 0; i < c->nmode; i++)
        y[i] = c->mode[i] > 0 ? c->p[P_UPPER].num : c->mode[i] < 0 ? c->p[P_LOWER].num : u[i];
}

const bs_block_type bs_saturation_block = {
    .name = "saturation",
    .summary = "clip to [lower, upper]; the corners are located as zero crossings",
    .params = params,
    .setup = setup,
    .widths = modes_limits_widths,
    .output = output,
    .zero_crossings = modes_limits_zero_crossings,
    .crossing = modes_limits_crossing,
    .set_mode = modes_limits_set_mode,
};
