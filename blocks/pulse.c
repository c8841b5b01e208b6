/*
 * pulse.c -- a pulse train: bias + amplitude while on, bias while off.
 *
 * Pulse k (k = 0, 1, ...) rises at delay + k period and falls `width`
 * later, width = fraction of the period (`width`) or a time of its own
 * (`duration`).  Every edge is a time event: each edge time is computed
 * from its whole number k, as delay + k period (+ width), never by adding
 * periods up, so that the millionth edge is where it should be to the
 * last bits.  output() follows an on/off flag in c->data, set by init
 * from the start time and by event() at each edge, so the solver never
 * sees a pulse switch inside a step.  Before `delay` the output is off.
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_AMPLITUDE, P_PERIOD, P_WIDTH, P_DURATION, P_DELAY, P_BIAS };

static const bs_param_spec params[] = {
    {"amplitude", BS_P_NUMBER, "1", 0, "height of a pulse above the bias"},
    {"period", BS_P_NUMBER, "1", 0, "time from one rising edge to the next (s, > 0)"},
    {"width", BS_P_NUMBER, "0.5", 0, "time on as a fraction of the period, in (0, 1)"},
    {"duration", BS_P_NUMBER, NULL, 0, "time on in seconds, instead of width (0 < duration "
     "< period)"},
    {"delay", BS_P_NUMBER, "0", 0, "when the first pulse rises (s, >= 0)"},
    {"bias", BS_P_NUMBER, "0", 0, "output while off (and added while on)"},
    {0}
};

/* The time on (s), from width or duration. */
static double on_time(const bs_value *p)
{
    return p[P_DURATION].n ? p[P_DURATION].num : p[P_WIDTH].num * p[P_PERIOD].num;
}

static int setup(bs_setup *s)
{
    const bs_value *period = bs_setup_param(s, P_PERIOD), *width = bs_setup_param(s, P_WIDTH);
    const bs_value *duration = bs_setup_param(s, P_DURATION);
    const bs_value *delay = bs_setup_param(s, P_DELAY);
    if (!(period->num > 0 && isfinite(period->num)))
        return bs_setup_error(s, period, "period must be a positive number of seconds, not %g",
                              period->num);
    if (duration->n && width->given)
        return bs_setup_error(s, duration, "give width (a fraction of the period) or "
                              "duration (seconds), not both");
    if (duration->n && !(duration->num > 0 && duration->num < period->num))
        return bs_setup_error(s, duration, "duration must be more than 0 and less than the "
                              "period %g, not %g", period->num, duration->num);
    if (!duration->n && !(width->num > 0 && width->num < 1))
        return bs_setup_error(s, width, "width must be a fraction of the period in (0, 1), "
                              "not %g", width->num);
    if (!(delay->num >= 0 && isfinite(delay->num)))
        return bs_setup_error(s, delay, "delay must be a finite time >= 0, not %g", delay->num);
    return bs_setup_ports(s, 0, 1);
}

/* On or off just after time t: t's place in its period (k from the
   floor, and the neighbouring edges looked at so that t a rounding error
   before an edge counts as the edge). */
static int on_after(const bs_value *p, double t)
{
    double delay = p[P_DELAY].num, period = p[P_PERIOD].num, on = on_time(p);
    if (t < delay - 1e-12 * period)
        return 0;
    double k = floor((t - delay) / period);
    double r = t - (delay + k * period);   /* in about [0, period) */
    double eps = 1e-9 * period;
    return r < on - eps || r > period - eps;
}

static int init(bs_ctx *c)
{
    int *high = calloc(1, sizeof *high);
    if (!high)
        return bs_block_error(c, "out of memory");
    *high = on_after(c->p, bs_run_t0(c));
    c->data = high;
    return 0;
}

static void output(bs_ctx *c)
{
    const int *high = c->data;
    c->y[0][0] = c->p[P_BIAS].num + (*high ? c->p[P_AMPLITUDE].num : 0.0);
}

/* The first edge after `after`: delay + k period or that + on, for the
   whole numbers k around after's period. */
static double next_event(const bs_ctx *c, double after)
{
    const bs_value *p = c->p;
    double delay = p[P_DELAY].num, period = p[P_PERIOD].num, on = on_time(p);
    double k = floor((after - delay) / period);
    if (k < 0)
        k = 0;
    for (double j = k > 0 ? k - 1 : 0; j <= k + 2; j++) {
        double rise = delay + j * period, fall = rise + on;
        if (rise > after)
            return rise;
        if (fall > after)
            return fall;
    }
    return INFINITY;   /* past what a double can count in periods */
}

static void event(bs_ctx *c)
{
    int *high = c->data;
    *high = on_after(c->p, c->t);
}

const bs_block_type bs_pulse_block = {
    .name = "pulse",
    .summary = "pulse train: bias + amplitude for width of each period from delay; every edge a "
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
