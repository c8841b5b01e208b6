/*
 * family_modes.c -- mode bookkeeping for elementwise switching blocks
 * (see family_modes.h).
 *
 * Everything here runs in the per-step path (zero_crossings whenever the
 * solver looks for roots, crossing and set_mode at events): loops over
 * the elements, no allocation.
 */
#include "family_modes.h"

/* ---- Any elementwise mode block ------------------------------------------ */

int modes_setup(bs_setup *s)
{
    return bs_setup_ports(s, 1, 1);
}

int modes_widths(bs_setup *s, int per_element, const int *directions)
{
    int w = bs_input_width(s, 0);
    bs_set_output_width(s, 0, w);
    if (bs_setup_is_final(s)) {
        bs_setup_modes(s, w);
        bs_setup_zero_crossings(s, per_element * w);
        for (int i = 0; directions && i < w; i++)
            for (int j = 0; j < per_element; j++)
                bs_setup_zero_crossing_direction(s, per_element * i + j, directions[j]);
    }
    return 0;
}

void modes_thresholds(bs_ctx *c, double first, double second)
{
    for (int i = 0; i < c->nmode; i++) {
        c->zc[2 * i] = c->u[0][i] - first;
        c->zc[2 * i + 1] = c->u[0][i] - second;
    }
}

/* ---- Sign modes ---------------------------------------------------------- */

int modes_sign_widths(bs_setup *s)
{
    return modes_widths(s, 1, NULL);
}

void modes_sign_zero_crossings(bs_ctx *c)
{
    for (int i = 0; i < c->nzc; i++)
        c->zc[i] = c->u[0][i];
}

void modes_sign_crossing(bs_ctx *c, const int *direction)
{
    for (int i = 0; i < c->nmode; i++)
        if (direction[i])
            c->mode[i] = direction[i];
}

int modes_sign_set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int i = 0; i < c->nmode; i++) {
        double u = c->u[0][i];
        int m = u > 0 ? 1 : u < 0 ? -1 : c->mode[i];
        changed |= m != c->mode[i];
        c->mode[i] = m;
    }
    return changed;
}

/* ---- Limit modes --------------------------------------------------------- */

int modes_limits_setup(bs_setup *s, const char *lower, const char *upper)
{
    const bs_value *lo = bs_setup_param(s, MODES_LOWER), *hi = bs_setup_param(s, MODES_UPPER);
    if (!(lo->num <= hi->num))
        return bs_setup_error(s, hi, "%s (%g) must not be below %s (%g)", upper, hi->num,
                              lower, lo->num);
    return bs_setup_ports(s, 1, 1);
}

int modes_limits_widths(bs_setup *s)
{
    return modes_widths(s, 2, NULL);
}

void modes_limits_zero_crossings(bs_ctx *c)
{
    modes_thresholds(c, c->p[MODES_UPPER].num, c->p[MODES_LOWER].num);
}

int modes_limit_region(double v, double lower, double upper, int mode)
{
    if (v > upper)
        return 1;
    if (v < lower)
        return -1;
    if (v < upper && v > lower)
        return 0;
    if ((mode > 0 && v < upper) || (mode < 0 && v > lower))
        return 0;                        /* at one limit, in the other's mode */
    return mode;
}

int modes_limit_cross(int mode, int to_upper, int to_lower)
{
    if (to_upper)
        mode = to_upper > 0 ? 1 : 0;
    if (to_lower)
        mode = to_lower < 0 ? -1 : 0;
    return mode;
}

void modes_limits_crossing(bs_ctx *c, const int *direction)
{
    for (int i = 0; i < c->nmode; i++)
        c->mode[i] = modes_limit_cross(c->mode[i], direction[2 * i], direction[2 * i + 1]);
}

int modes_limits_set_mode(bs_ctx *c)
{
    double lo = c->p[MODES_LOWER].num, hi = c->p[MODES_UPPER].num;
    int changed = 0;
    for (int i = 0; i < c->nmode; i++) {
        int m = modes_limit_region(c->u[0][i], lo, hi, c->mode[i]);
        changed |= m != c->mode[i];
        c->mode[i] = m;
    }
    return changed;
}
