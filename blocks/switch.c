/*
 * switch.c -- y = in1 where the control (in2) passes the criterion, in3
 * where it does not; elementwise (1 wide inputs expand).
 *
 * Criteria: ">=" (u2 >= threshold, the default), ">" (u2 > threshold),
 * "!=0" (u2 nonzero).  The mode of each element (1: in1, 0: in3) decides
 * the output; u2 - threshold is the zero-crossing function that says
 * where it changes (for "!=0", +1 where u2 is nonzero and -1 where it is
 * zero, which the root finding brackets like any sign change).  The
 * criterion is exact at the threshold, so set_mode needs no tie rule:
 * where u2 sits exactly on it, the engine's look ahead decides.
 */
#include <string.h>

#include "blocksim/block.h"

enum { P_CRITERION, P_THRESHOLD };

static const bs_param_spec params[] = {
    {"criterion", BS_P_STRING, ">=", 0, "pass in1 where u2 >= threshold, > threshold, or "
     "!=0", ">=|>|!=0"},
    {"threshold", BS_P_NUMBER, "0", 0, "the control's threshold"},
    {0}
};

enum { GE, GT, NE };

static int criterion(const bs_value *v)
{
    static const char *const names[] = {">=", ">", "!=0"};
    for (int i = 0; i < 3; i++)
        if (strcmp(v->str, names[i]) == 0)
            return i;
    return -1;
}

static int setup(bs_setup *s)
{
    const bs_value *crit = bs_setup_param(s, P_CRITERION);
    if (criterion(crit) < 0)
        return bs_setup_error(s, crit, "criterion must be \">=\", \">\" or \"!=0\", not '%s'",
                              crit->str);
    if (bs_setup_ports(s, 3, 1) < 0)
        return -1;
    bs_setup_input_name(s, 0, "in1");
    bs_setup_input_name(s, 1, "control");
    bs_setup_input_name(s, 2, "in3");
    return 0;
}

static int widths(bs_setup *s)
{
    if (bs_setup_elementwise(s))
        return -1;
    if (bs_setup_is_final(s)) {
        bs_setup_modes(s, bs_output_width(s, 0));
        bs_setup_zero_crossings(s, bs_output_width(s, 0));
    }
    return 0;
}

static double control(const bs_ctx *c, int e)
{
    return c->u[1][c->uw[1] == 1 ? 0 : e];
}

static int passes(const bs_ctx *c, int e)
{
    double u = control(c, e), thr = c->p[P_THRESHOLD].num;
    switch (criterion(&c->p[P_CRITERION])) {
    case GE: return u >= thr;
    case GT: return u > thr;
    default: return u != 0;
    }
}

static void output(bs_ctx *c)
{
    for (int e = 0; e < c->nmode; e++) {
        int p = c->mode[e] ? 0 : 2;
        c->y[0][e] = c->u[p][c->uw[p] == 1 ? 0 : e];
    }
}

static void zero_crossings(bs_ctx *c)
{
    int ne = criterion(&c->p[P_CRITERION]) == NE;
    for (int e = 0; e < c->nzc; e++)
        c->zc[e] = ne ? (control(c, e) != 0 ? 1.0 : -1.0) : control(c, e) - c->p[P_THRESHOLD].num;
}

static int set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int e = 0; e < c->nmode; e++) {
        int m = passes(c, e);
        changed |= m != c->mode[e];
        c->mode[e] = m;
    }
    return changed;
}

static void crossing(bs_ctx *c, const int *dir)
{
    set_mode(c);
}

const bs_block_type bs_switch_block = {
    .name = "switch",
    .summary = "pass in1 or in3 by a criterion on the control input; switches located as "
               "zero crossings",
    .params = params,
    .setup = setup,
    .widths = widths,
    .output = output,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
