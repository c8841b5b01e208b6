/*
 * lookup_table.c -- y = f(u), f piecewise linear through (breakpoints,
 * values), elementwise.
 *
 * Between breakpoints b_i < b_(i+1) the output is the straight line
 * through (b_i, v_i) and (b_(i+1), v_(i+1)); outside them it is the end
 * value (extrapolation: clip) or the end segment's line continued
 * (linear).  Each element's mode is the segment its input is in: i for
 * b_i <= u < b_(i+1) (i = 0 .. n-2), -1 below b_0 and n-1 from b_(n-1)
 * on; the output follows the mode only (the segment's line, even where
 * the solver tries a point past its ends), so the solver never
 * integrates across a kink.  Two zero-crossing functions per element say
 * where the mode changes: u - (the segment's upper end), rising, into
 * the next segment, and u - (its lower end), falling, into the one
 * before; an end the segment does not have (below b_0, above b_(n-1)) is
 * a constant that never crosses.  Right after a switch the new
 * segment's function at the breakpoint just crossed is exactly 0, going
 * the other way than its direction counts: it cannot fire at once.
 * Breakpoints must be strictly increasing (checked at load, at the
 * parameter).
 */
#include <math.h>

#include "blocksim/block.h"

enum { P_BREAKPOINTS, P_VALUES, P_EXTRAPOLATION };

static const bs_param_spec params[] = {
    {"breakpoints", BS_P_VECTOR, NULL, 1, "input values, strictly increasing (at least 2)"},
    {"values", BS_P_VECTOR, NULL, 1, "output at each breakpoint (as many)"},
    {"extrapolation", BS_P_STRING, "clip", 0, "outside the breakpoints: clip (the end value) "
     "or linear (the end segment continued)", "clip|linear"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *b = bs_setup_param(s, P_BREAKPOINTS), *v = bs_setup_param(s, P_VALUES);
    if (b->n < 2)
        return bs_setup_error(s, b, "breakpoints must have at least 2 values, not %d", b->n);
    for (int i = 0; i < b->n; i++)
        if (!isfinite(b->v[i]))
            return bs_setup_error(s, b, "breakpoint %d is not a finite number (%g)", i + 1,
                                  b->v[i]);
    for (int i = 1; i < b->n; i++)
        if (!(b->v[i] > b->v[i - 1]))
            return bs_setup_error(s, b, "breakpoints must be strictly increasing: breakpoint "
                                  "%d (%g) is not above breakpoint %d (%g)", i + 1, b->v[i], i,
                                  b->v[i - 1]);
    if (v->n != b->n)
        return bs_setup_error(s, v, "values has %d elements but breakpoints has %d: one value "
                              "per breakpoint", v->n, b->n);
    return bs_setup_ports(s, 1, 1);
}

static int widths(bs_setup *s)
{
    int w = bs_input_width(s, 0);
    bs_set_output_width(s, 0, w);
    if (bs_setup_is_final(s)) {
        bs_setup_modes(s, w);
        bs_setup_zero_crossings(s, 2 * w);
        for (int i = 0; i < w; i++) {
            bs_setup_zero_crossing_direction(s, 2 * i, +1);      /* past the upper end */
            bs_setup_zero_crossing_direction(s, 2 * i + 1, -1);  /* below the lower end */
        }
    }
    return 0;
}

/* The line of segment `mode` at u (the end segment's, continued, or the
   end value outside the breakpoints). */
static double line(const bs_value *p, int mode, double u)
{
    const double *b = p[P_BREAKPOINTS].v, *v = p[P_VALUES].v;
    int n = p[P_BREAKPOINTS].n;
    int outside = mode < 0 || mode >= n - 1;
    if (outside && p[P_EXTRAPOLATION].str[0] == 'c')
        return mode < 0 ? v[0] : v[n - 1];
    int i = mode < 0 ? 0 : mode > n - 2 ? n - 2 : mode;
    return v[i] + (v[i + 1] - v[i]) * (u - b[i]) / (b[i + 1] - b[i]);
}

static void output(bs_ctx *c)
{
    for (int e = 0; e < c->nmode; e++)
        c->y[0][e] = line(c->p, c->mode[e], c->u[0][e]);
}

static void zero_crossings(bs_ctx *c)
{
    const double *b = c->p[P_BREAKPOINTS].v;
    int n = c->p[P_BREAKPOINTS].n;
    for (int e = 0; e < c->nmode; e++) {
        int m = c->mode[e];
        double u = c->u[0][e];
        c->zc[2 * e] = m < n - 1 ? u - b[m + 1] : -1.0;
        c->zc[2 * e + 1] = m >= 0 ? u - b[m] : 1.0;
    }
}

static void crossing(bs_ctx *c, const int *dir)
{
    int n = c->p[P_BREAKPOINTS].n;
    for (int e = 0; e < c->nmode; e++) {
        if (dir[2 * e] > 0 && c->mode[e] < n - 1)
            c->mode[e]++;
        else if (dir[2 * e + 1] < 0 && c->mode[e] >= 0)
            c->mode[e]--;
    }
}

/* The segment u is in; on a breakpoint (a tie) the present mode is kept
   when it is one of the two segments that meet there. */
static int segment(const bs_value *p, int mode, double u)
{
    const double *b = p[P_BREAKPOINTS].v;
    int n = p[P_BREAKPOINTS].n;
    int lo = 0, hi = n;                        /* the first b_i > u is b_lo */
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (b[mid] > u)
            hi = mid;
        else
            lo = mid + 1;
    }
    int m = lo - 1;                            /* b_m <= u < b_(m+1) */
    if (m >= 0 && u == b[m] && mode == m - 1)
        return mode;                           /* at b_m, coming from below */
    return m;
}

static int set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int e = 0; e < c->nmode; e++) {
        int m = segment(c->p, c->mode[e], c->u[0][e]);
        changed |= m != c->mode[e];
        c->mode[e] = m;
    }
    return changed;
}

const bs_block_type bs_lookup_table_block = {
    .name = "lookup_table",
    .summary = "1-D table, linear between breakpoints (clip or linear outside); each "
               "breakpoint a zero crossing",
    .params = params,
    .setup = setup,
    .widths = widths,
    .output = output,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
