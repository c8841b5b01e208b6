/*
 * road_bump.c -- the road height under a wheel that meets one bump: a
 * speed bump of height h and length L, met at speed V, its start d ahead
 * of the wheel when the run starts.
 *
 * With s = V (t - t0) - d the distance the wheel is past the bump's
 * start, the road height is 0 outside 0 <= s <= L and on the bump
 *   half_sine:  y = h sin(pi s / L)              y' = (pi h V / L) cos(pi s / L)
 *   cosine:     y = (h / 2)(1 - cos(2 pi s / L))  y' = (pi h V / L) sin(2 pi s / L)
 * (the cosine bump is the rounded one: its rate starts and ends at 0).
 * Output 1 (`height`) is y, output 2 (`rate`) is dy/dt: Figure 11 of the
 * suspension drives its springs with the height and its dampers with
 * the rate.  A half-sine's rate jumps where the wheel meets and leaves
 * the bump, so both are time events (t0 + d/V and t0 + (d + L)/V): the
 * solver stops there, event() moves the block on (before, on, after; in
 * c->data) and output() follows that piece only.  A negative h is a dip.
 *
 * The rear wheel of a car meets the same bump (l1 + l2)/V later: either a
 * second road_bump with distance d + l1 + l2, or this block's outputs
 * through two transport_delay blocks of (l1 + l2)/V (the delays let the
 * rate's jumps out exactly a delay later, as time events of their own).
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_HEIGHT, P_LENGTH, P_SPEED, P_DISTANCE, P_SHAPE };

static const bs_param_spec params[] = {
    {"height", BS_P_NUMBER, "0.05", 0, "height h of the bump (m; negative: a dip)"},
    {"length", BS_P_NUMBER, "0.5", 0, "length L of the bump along the road (m, > 0)"},
    {"speed", BS_P_NUMBER, NULL, 1, "the wheel's speed V (m/s, > 0)"},
    {"distance", BS_P_NUMBER, "0", 0, "how far ahead of the wheel the bump starts at the start "
     "of the run (m)"},
    {"shape", BS_P_STRING, "half_sine", 0, "half_sine (h sin(pi s/L)) or cosine "
     "((h/2)(1 - cos(2 pi s/L)), rounded)", "half_sine|cosine"},
    {0}
};

static const double pi = 3.14159265358979323846264338327950288;

typedef struct {
    double on, off;            /* when the wheel meets and leaves the bump   */
    int piece;                 /* 0 before, 1 on the bump, 2 after           */
} bump;

static int setup(bs_setup *s)
{
    const bs_value *h = bs_setup_param(s, P_HEIGHT), *L = bs_setup_param(s, P_LENGTH);
    const bs_value *V = bs_setup_param(s, P_SPEED), *d = bs_setup_param(s, P_DISTANCE);
    if (!isfinite(h->num))
        return bs_setup_error(s, h, "height must be a finite number (m), not %g", h->num);
    if (!(L->num > 0 && isfinite(L->num)))
        return bs_setup_error(s, L, "length must be positive (m), not %g", L->num);
    if (!(V->num > 0 && isfinite(V->num)))
        return bs_setup_error(s, V, "speed must be positive (m/s), not %g", V->num);
    if (!isfinite(d->num))
        return bs_setup_error(s, d, "distance must be a finite number (m), not %g", d->num);
    if (bs_setup_ports(s, 0, 2) < 0)
        return -1;
    bs_setup_output_name(s, 0, "height");
    bs_setup_output_name(s, 1, "rate");
    return 0;
}

static int init(bs_ctx *c)
{
    bump *b = calloc(1, sizeof *b);
    if (!b)
        return bs_block_error(c, "out of memory");
    double t0 = bs_run_t0(c), V = c->p[P_SPEED].num, d = c->p[P_DISTANCE].num;
    b->on = t0 + d / V;
    b->off = t0 + (d + c->p[P_LENGTH].num) / V;
    b->piece = t0 >= b->off ? 2 : t0 >= b->on ? 1 : 0;
    c->data = b;
    return 0;
}

static void output(bs_ctx *c)
{
    const bump *b = c->data;
    const bs_value *p = c->p;
    double height = 0.0, rate = 0.0;
    if (b->piece == 1) {
        double h = p[P_HEIGHT].num, L = p[P_LENGTH].num, V = p[P_SPEED].num;
        double a = pi * (V * (c->t - bs_run_t0(c)) - p[P_DISTANCE].num) / L; /* pi s / L */
        if (p[P_SHAPE].str[0] == 'h') {
            height = h * sin(a);
            rate = pi * h * V / L * cos(a);
        } else {
            height = 0.5 * h * (1.0 - cos(2.0 * a));
            rate = pi * h * V / L * sin(2.0 * a);
        }
    }
    c->y[0][0] = height;
    c->y[1][0] = rate;
}

static double next_event(const bs_ctx *c, double after)
{
    const bump *b = c->data;
    return b->on > after ? b->on : b->off > after ? b->off : INFINITY;
}

static void event(bs_ctx *c)
{
    bump *b = c->data;   /* meeting the bump, or leaving it */
    b->piece = c->t >= b->off ? 2 : c->t >= b->on ? 1 : 0;
}

const bs_block_type bs_road_bump_block = {
    .name = "road_bump",
    .summary = "road height and rate under a wheel meeting a half-sine or cosine bump of "
               "height h, length L at speed V",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .linear = 1,
};
