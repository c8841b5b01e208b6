/*
 * step.c -- y = initial before `time`, final at and after it.
 *
 * The jump is a discontinuity the solver must not step across blindly, so
 * output() never compares t with `time`: the block keeps a mode flag in
 * c->data (0: initial, 1: final).  init sets it from the start time (a
 * step at or before t0 starts in the final mode), next_event() tells the
 * engine where the jump is, and event() -- called by the engine exactly
 * at that time, before outputs -- flips the flag.  The solver is
 * restarted there, so the corner is exact.
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_TIME, P_INITIAL, P_FINAL };

static const bs_param_spec params[] = {
    {"time", BS_P_NUMBER, "1", 0, "when the step happens (s)"},
    {"initial", BS_P_NUMBER, "0", 0, "output before the step"},
    {"final", BS_P_NUMBER, "1", 0, "output at and after the step"},
    {0}
};

static int setup(bs_setup *s)
{
    return bs_setup_ports(s, 0, 1);
}

static int init(bs_ctx *c)
{
    int *stepped = calloc(1, sizeof *stepped);
    if (!stepped)
        return bs_block_error(c, "out of memory");
    *stepped = bs_run_t0(c) >= c->p[P_TIME].num;
    c->data = stepped;
    return 0;
}

static void output(bs_ctx *c)
{
    const int *stepped = c->data;
    c->y[0][0] = *stepped ? c->p[P_FINAL].num : c->p[P_INITIAL].num;
}

static double next_event(const bs_ctx *c, double after)
{
    double time = c->p[P_TIME].num;
    return time > after ? time : INFINITY;
}

static void event(bs_ctx *c)
{
    int *stepped = c->data;
    *stepped = 1;   /* the only event is the step itself */
}

const bs_block_type bs_step_block = {
    .name = "step",
    .summary = "step source: initial before `time`, final at and after",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .linear = 1,
};
