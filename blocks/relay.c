/*
 * relay.c -- on/off with hysteresis, elementwise: an element switches on
 * where u rises through on_threshold and off where it falls through
 * off_threshold (<= on_threshold); y is on_value or off_value.
 *
 * The mode (1 on, 0 off) decides the output.  Two functions per element,
 * u - on_threshold (counted rising only) and u - off_threshold (falling
 * only), locate the switches; between the thresholds the relay keeps what
 * it was, which is the hysteresis.  set_mode turns an element on only
 * above on_threshold and off only below off_threshold (at the start, from
 * `initial`; after a jump elsewhere).
 */
#include <string.h>

#include "blocksim/block.h"
#include "family_modes.h"

enum { P_ON_THRESHOLD, P_OFF_THRESHOLD, P_ON_VALUE, P_OFF_VALUE, P_INITIAL };

static const bs_param_spec params[] = {
    {"on_threshold", BS_P_NUMBER, "0.5", 0, "switch on where u rises through this"},
    {"off_threshold", BS_P_NUMBER, "-0.5", 0, "switch off where u falls through this "
     "(<= on_threshold)"},
    {"on_value", BS_P_NUMBER, "1", 0, "output when on"},
    {"off_value", BS_P_NUMBER, "0", 0, "output when off"},
    {"initial", BS_P_STRING, "off", 0, "off or on: the state between the thresholds at the "
     "start", "off|on"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *on = bs_setup_param(s, P_ON_THRESHOLD);
    const bs_value *off = bs_setup_param(s, P_OFF_THRESHOLD);
    const bs_value *initial = bs_setup_param(s, P_INITIAL);
    if (!(off->num <= on->num))
        return bs_setup_error(s, off, "off_threshold (%g) must not be above on_threshold (%g)",
                              off->num, on->num);
    if (strcmp(initial->str, "on") != 0 && strcmp(initial->str, "off") != 0)
        return bs_setup_error(s, initial, "initial must be on or off, not '%s'", initial->str);
    return bs_setup_ports(s, 1, 1);
}

/* u - on_threshold counts rising only, u - off_threshold falling only. */
static int widths(bs_setup *s)
{
    static const int directions[] = {1, -1};
    return modes_widths(s, 2, directions);
}

static int init(bs_ctx *c)
{
    int on = strcmp(c->p[P_INITIAL].str, "on") == 0;
    for (int i = 0; i < c->nmode; i++)
        c->mode[i] = on;
    return 0;
}

static void output(bs_ctx *c)
{
    for (int i = 0; i < c->nmode; i++)
        c->y[0][i] = c->mode[i] ? c->p[P_ON_VALUE].num : c->p[P_OFF_VALUE].num;
}

static void zero_crossings(bs_ctx *c)
{
    modes_thresholds(c, c->p[P_ON_THRESHOLD].num, c->p[P_OFF_THRESHOLD].num);
}

static void crossing(bs_ctx *c, const int *dir)
{
    for (int i = 0; i < c->nmode; i++) {
        if (dir[2 * i] > 0)
            c->mode[i] = 1;
        else if (dir[2 * i + 1] < 0)
            c->mode[i] = 0;
    }
}

static int set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int i = 0; i < c->nmode; i++) {
        double u = c->u[0][i];
        int m = u > c->p[P_ON_THRESHOLD].num ? 1 : u < c->p[P_OFF_THRESHOLD].num ? 0 : c->mode[i];
        changed |= m != c->mode[i];
        c->mode[i] = m;
    }
    return changed;
}

const bs_block_type bs_relay_block = {
    .name = "relay",
    .summary = "on/off with hysteresis: on above on_threshold, off below off_threshold",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
