/*
 * sine.c -- y = bias + amplitude sin(frequency t + phase).
 *
 * A scalar source, smooth in t, so it needs no events.  The frequency is
 * angular (rad/s): 2*pi*f for f in hertz.  phasor() describes the sinusoid
 * to `blocksim freqresp --steady`.
 */
#include <math.h>

#include "blocksim/block.h"

enum { P_AMPLITUDE, P_FREQUENCY, P_PHASE, P_BIAS };

static const bs_param_spec params[] = {
    {"amplitude", BS_P_NUMBER, "1", 0, "peak deviation from the bias"},
    {"frequency", BS_P_NUMBER, "1", 0, "angular frequency (rad/s)"},
    {"phase", BS_P_NUMBER, "0", 0, "phase at t = 0 (rad)"},
    {"bias", BS_P_NUMBER, "0", 0, "constant added to the sine"},
    {0}
};

static int setup(bs_setup *s)
{
    return bs_setup_ports(s, 0, 1);
}

static void output(bs_ctx *c)
{
    const bs_value *p = c->p;
    c->y[0][0] = p[P_BIAS].num
               + p[P_AMPLITUDE].num * sin(p[P_FREQUENCY].num * c->t + p[P_PHASE].num);
}

/* For steady-state analysis: the sinusoid without its bias. */
static int phasor(const bs_ctx *c, double *omega, double *amplitude, double *phase)
{
    const bs_value *p = c->p;
    *omega = p[P_FREQUENCY].num;
    *amplitude = p[P_AMPLITUDE].num;
    *phase = p[P_PHASE].num;
    return *amplitude != 0.0 && *omega != 0.0;
}

const bs_block_type bs_sine_block = {
    .name = "sine",
    .summary = "sine source: y = bias + amplitude sin(frequency t + phase)",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .output = output,
    .linear = 1,
    .phasor = phasor,
};
