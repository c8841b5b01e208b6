/*
 * switch.c -- y = in1 where the control (in2) passes the criterion, in3
 * where it does not; elementwise (1 wide inputs expand).
 *
 * Criteria: ">=" (u2 >= threshold, the default), ">" (u2 > threshold),
 * "!=0" (u2 nonzero).  The mode of each element (1: in1, 0: in3) decides
 * the output; u2 - threshold is the zero-crossing function that says
 * where it changes (for "!=0", +1 where u2 is nonzero and -1 where it is
 * zero, which the root finding brackets like any sign change).  On a tie
 * (u2 exactly on the threshold) set_mode keeps the mode: the crossing's
 * direction set it (rising: in1), and a root located exactly on the
 * threshold must not undo it; a control that starts on the threshold
 * and stays there (the mode not yet set) takes the criterion as written.
 * The criterion is read once, in setup, into what the model keeps.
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

#define NOT_SET (-1)        /* a mode before the first settling */

static int setup(bs_setup *s)
{
    const bs_value *crit = bs_setup_param(s, P_CRITERION);
    if (criterion(crit) < 0)
        return bs_setup_error(s, crit, "criterion must be \">=\", \">\" or \"!=0\", not '%s'",
                              crit->str);
    int *kept = bs_setup_keep(s, sizeof *kept, "its criterion");
    if (!kept)
        return -1;
    *kept = criterion(crit);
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

static int kind(const bs_ctx *c)
{
    return *(const int *)bs_block_kept(c);
}

static int init(bs_ctx *c)
{
    for (int e = 0; e < c->nmode; e++)
        c->mode[e] = NOT_SET;
    return 0;
}

/* The mode of element e from its control; mode is its present one */
static int passes(const bs_ctx *c, int e, int mode)
{
    double u = control(c, e), thr = c->p[P_THRESHOLD].num;
    int k = kind(c);
    if (k == NE)
        return u != 0;
    if (u != thr)
        return u > thr;
    return mode != NOT_SET ? mode : k == GE;     /* a tie */
}

static void output(bs_ctx *c)
{
    for (int e = 0; e < c->nmode; e++) {
        int on = c->mode[e] == NOT_SET ? passes(c, e, NOT_SET) : c->mode[e];
        int p = on ? 0 : 2;
        c->y[0][e] = c->u[p][c->uw[p] == 1 ? 0 : e];
    }
}

static void zero_crossings(bs_ctx *c)
{
    int ne = kind(c) == NE;
    for (int e = 0; e < c->nzc; e++)
        c->zc[e] = ne ? (control(c, e) != 0 ? 1.0 : -1.0) : control(c, e) - c->p[P_THRESHOLD].num;
}

static int set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int e = 0; e < c->nmode; e++) {
        int m = passes(c, e, c->mode[e]);
        changed |= m != c->mode[e];
        c->mode[e] = m;
    }
    return changed;
}

static void crossing(bs_ctx *c, const int *dir)
{
    int ne = kind(c) == NE;
    for (int e = 0; e < c->nmode; e++)
        if (dir[e])
            c->mode[e] = ne ? control(c, e) != 0 : dir[e] > 0;
}

const bs_block_type bs_switch_block = {
    .name = "switch",
    .summary = "pass in1 or in3 by a criterion on the control input; switches located as "
               "zero crossings",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
