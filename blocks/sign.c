/*
 * sign.c -- y = sign(u): +1, -1, or 0 where u stays exactly zero;
 * elementwise.
 *
 * The output is the element's mode; the function u locates where it
 * changes (family_modes.h's sign modes).  Mode 0 is where u is zero and
 * stays so (a constant 0): the engine looks ahead from an exact zero, so
 * sin t at t = 0 starts at +1.
 */
#include "blocksim/block.h"
#include "family_modes.h"

static const bs_param_spec params[] = {
    {0}
};

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++)
        c->y[0][i] = c->mode[i];
}

const bs_block_type bs_sign_block = {
    .name = "sign",
    .summary = "sign of the input (+1, -1; 0 where it stays zero), switching at zero crossings",
    .params = params,
    .setup = modes_setup,
    .widths = modes_sign_widths,
    .output = output,
    .zero_crossings = modes_sign_zero_crossings,
    .crossing = modes_sign_crossing,
    .set_mode = modes_sign_set_mode,
};
