/*
 * ramp.c -- y = initial before `start`, initial + slope (t - start) from it.
 *
 * The corner at `start` is a time event, as a step's jump is: output()
 * never compares t with start but follows a mode flag in c->data (0:
 * before, 1: ramping), which init sets from the start time (a ramp that
 * starts at or before t0 is ramping from the first instant) and event()
 * sets where the engine stops the solver at exactly `start`.  The solver
 * restarts there, so the kink is never stepped across.
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_SLOPE, P_START, P_INITIAL };

static const bs_param_spec params[] = {
    {"slope", BS_P_NUMBER, "1", 0, "rate of rise from the start (units/s)"},
    {"start", BS_P_NUMBER, "0", 0, "when the ramp starts (s)"},
    {"initial", BS_P_NUMBER, "0", 0, "output before the start, and the ramp's value there"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *start = bs_setup_param(s, P_START), *slope = bs_setup_param(s, P_SLOPE);
    if (!isfinite(start->num))
        return bs_setup_error(s, start, "start must be a finite time, not %g", start->num);
    if (!isfinite(slope->num))
        return bs_setup_error(s, slope, "slope must be a finite number, not %g", slope->num);
    return bs_setup_ports(s, 0, 1);
}

static int init(bs_ctx *c)
{
    int *ramping = calloc(1, sizeof *ramping);
    if (!ramping)
        return bs_block_error(c, "out of memory");
    *ramping = bs_run_t0(c) >= c->p[P_START].num;
    c->data = ramping;
    return 0;
}

static void output(bs_ctx *c)
{
    const int *ramping = c->data;
    const bs_value *p = c->p;
    c->y[0][0] = p[P_INITIAL].num + (*ramping ? p[P_SLOPE].num * (c->t - p[P_START].num) : 0.0);
}

static double next_event(const bs_ctx *c, double after)
{
    double start = c->p[P_START].num;
    return start > after ? start : INFINITY;
}

static void event(bs_ctx *c)
{
    int *ramping = c->data;
    *ramping = 1;   /* the only event is the corner */
}

const bs_block_type bs_ramp_block = {
    .name = "ramp",
    .summary = "ramp source: initial before `start`, then rising at `slope`; the corner a "
               "time event",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .linear = 1,
};
