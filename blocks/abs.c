/*
 * abs.c -- y = |u|, elementwise.
 *
 * The mode of an element is the sign the output takes from u (+1: y = u,
 * -1: y = -u: family_modes.h's sign modes); the function u locates where
 * it changes, so the kink at u = 0 is an event and the solver integrates
 * a smooth y on each side.
 * Starting at u = 0 exactly (sin t at t = 0), the engine looks a little
 * ahead to pick the mode u is heading for.
 */
#include "blocksim/block.h"
#include "family_modes.h"

static const bs_param_spec params[] = {
    {0}
};

static int init(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++)
        c->mode[i] = 1;
    return 0;
}

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++)
        c->y[0][i] = c->mode[i] * c->u[0][i];
}

const bs_block_type bs_abs_block = {
    .name = "abs",
    .summary = "absolute value, the kink at zero located as a zero crossing",
    .params = params,
    .setup = modes_setup,
    .widths = modes_sign_widths,
    .init = init,
    .output = output,
    .zero_crossings = modes_sign_zero_crossings,
    .crossing = modes_sign_crossing,
    .set_mode = modes_sign_set_mode,
};
