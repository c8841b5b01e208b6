/*
 * coulomb_friction.c -- y = offset sign(u) + gain u: Coulomb friction of
 * level `offset` plus viscous friction `gain`, on a velocity u;
 * elementwise.
 *
 * The mode of an element is sign(u) (0 only where u is zero and stays
 * so: family_modes.h's sign modes), with u as the zero-crossing
 * function: the jump of the Coulomb term at u = 0 is an event, never
 * smeared over a step.  A mass whose applied force cannot overcome the
 * friction chatters at v = 0 with this model (each crossing turns the
 * force round); the engine stops such a run with a Zeno error instead of
 * hanging.
 */
#include "blocksim/block.h"
#include "family_modes.h"

enum { P_OFFSET, P_GAIN };

static const bs_param_spec params[] = {
    {"offset", BS_P_NUMBER, "1", 0, "Coulomb friction level (force at any nonzero speed)"},
    {"gain", BS_P_NUMBER, "0", 0, "viscous coefficient (force per unit speed)"},
    {0}
};

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++)
        c->y[0][i] = c->p[P_OFFSET].num * c->mode[i] + c->p[P_GAIN].num * c->u[0][i];
}

const bs_block_type bs_coulomb_friction_block = {
    .name = "coulomb_friction",
    .summary = "Coulomb and viscous friction: y = offset sign(u) + gain u (zero crossings)",
    .params = params,
    .setup = modes_setup,
    .widths = modes_sign_widths,
    .output = output,
    .zero_crossings = modes_sign_zero_crossings,
    .crossing = modes_sign_crossing,
    .set_mode = modes_sign_set_mode,
};
