/*
 * chirp.c -- a sine whose frequency sweeps linearly from f0 to f1 (Hz).
 *
 * With tau = t - start and T = duration, the instantaneous frequency is
 *   f(tau) = f0                            tau < 0
 *            f0 + (f1 - f0) tau / T        0 <= tau <= T
 *            f1                            tau > T
 * and the phase is its integral, so the signal is phase-continuous
 * (y and y' continuous everywhere, only y'' jumps at the two corners):
 *   y = bias + amplitude sin(phase + 2 pi P(tau)),
 *   P(tau) = f0 tau                                  tau < 0
 *            f0 tau + (f1 - f0) tau^2 / (2 T)        0 <= tau <= T
 *            (f0 + f1) T / 2 + f1 (tau - T)          tau > T.
 * The corners at start and start + T are time events (the solver
 * restarts there); output() follows the piece in c->data (0 before, 1
 * sweeping, 2 after), set by init from the start time and by event().
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_AMPLITUDE, P_F0, P_F1, P_DURATION, P_START, P_PHASE, P_BIAS };

static const bs_param_spec params[] = {
    {"amplitude", BS_P_NUMBER, "1", 0, "peak deviation from the bias"},
    {"f0", BS_P_NUMBER, "0.1", 0, "frequency at the start of the sweep (Hz)"},
    {"f1", BS_P_NUMBER, "10", 0, "frequency at its end, and after (Hz)"},
    {"duration", BS_P_NUMBER, "10", 0, "how long the sweep takes (s, > 0)"},
    {"start", BS_P_NUMBER, "0", 0, "when the sweep starts (s); before it, a sine at f0"},
    {"phase", BS_P_NUMBER, "0", 0, "phase at the start of the sweep (rad)"},
    {"bias", BS_P_NUMBER, "0", 0, "constant added to the sine"},
    {0}
};

static const double two_pi = 6.283185307179586476925286766559;

static int setup(bs_setup *s)
{
    const bs_value *duration = bs_setup_param(s, P_DURATION);
    const bs_value *start = bs_setup_param(s, P_START);
    if (!(duration->num > 0 && isfinite(duration->num)))
        return bs_setup_error(s, duration, "duration must be a positive number of seconds, "
                              "not %g", duration->num);
    if (!isfinite(start->num))
        return bs_setup_error(s, start, "start must be a finite time, not %g", start->num);
    return bs_setup_ports(s, 0, 1);
}

/* The piece at or just after t. */
static int piece(const bs_value *p, double t)
{
    double start = p[P_START].num;
    return t < start ? 0 : t < start + p[P_DURATION].num ? 1 : 2;
}

static int init(bs_ctx *c)
{
    int *part = calloc(1, sizeof *part);
    if (!part)
        return bs_block_error(c, "out of memory");
    *part = piece(c->p, bs_run_t0(c));
    c->data = part;
    return 0;
}

static void output(bs_ctx *c)
{
    const bs_value *p = c->p;
    const int *part = c->data;
    double f0 = p[P_F0].num, f1 = p[P_F1].num, T = p[P_DURATION].num;
    double tau = c->t - p[P_START].num, cycles;
    if (*part == 0)
        cycles = f0 * tau;
    else if (*part == 1)
        cycles = f0 * tau + (f1 - f0) * tau * tau / (2.0 * T);
    else
        cycles = 0.5 * (f0 + f1) * T + f1 * (tau - T);
    c->y[0][0] = p[P_BIAS].num + p[P_AMPLITUDE].num * sin(p[P_PHASE].num + two_pi * cycles);
}

static double next_event(const bs_ctx *c, double after)
{
    double start = c->p[P_START].num, end = start + c->p[P_DURATION].num;
    return start > after ? start : end > after ? end : INFINITY;
}

static void event(bs_ctx *c)
{
    int *part = c->data;
    if (*part < 2)
        (*part)++;   /* the events are the two corners, in order */
}

const bs_block_type bs_chirp_block = {
    .name = "chirp",
    .summary = "linear frequency sweep f0 -> f1 (Hz) over `duration`, phase-continuous",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .linear = 1,
};
