/*
 * transport_delay.c -- y(t) = u(t - delay), `initial` until t0 + delay;
 * elementwise (a rear wheel meeting the road the front wheel met).
 *
 * The block keeps a history of its input (bs_history): accepted_step()
 * records u after every step the solver accepts, so output() interpolates
 * between the solver's own points (cubic, which follows its accuracy),
 * never between trial points of a step that was thrown away.  A jump in
 * u (at an event) is recorded as a new segment of the history, and its
 * time plus the delay goes into the block's queue of time events: the
 * solver stops exactly there, event() lets the next segment out, and the
 * output jumps -- never smeared over a step.  The first segment is let
 * out at t0 + delay, before which the output is `initial`.  Queries
 * interpolate only inside the segment let out last, so a value from
 * before a jump is never mixed with one after it.
 *
 * For delay > 0 the output depends on the past only: no direct
 * feedthrough (a delay may close a loop).  delay 0 passes u through.
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"
#include "family_states.h"

enum { P_DELAY, P_INITIAL };

static const bs_param_spec params[] = {
    {"delay", BS_P_NUMBER, NULL, 1, "how long the input takes to come out (s, >= 0)"},
    {"initial", BS_P_VECTOR, "0", 0, "output until the first input arrives: one number, or "
     "one per element"},
    {0}
};

typedef struct {
    bs_history *history;       /* the input, at the solver's accepted steps  */
    long out;                  /* segments let out (the output shows out - 1) */
    double *release;           /* queue: when the next segments come out     */
    long head, n_release, cap_release; /* its first entry, end, size         */
} delay;

static int setup(bs_setup *s)
{
    const bs_value *tau = bs_setup_param(s, P_DELAY);
    if (!(tau->num >= 0 && isfinite(tau->num)))
        return bs_setup_error(s, tau, "delay must be a finite time >= 0, not %g", tau->num);
    if (bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, tau->num == 0);
    return 0;
}

static int widths(bs_setup *s)
{
    return states_widths(s, bs_setup_param(s, P_INITIAL), params[P_INITIAL].name, NULL);
}

static int init(bs_ctx *c)
{
    delay *d = calloc(1, sizeof *d);
    if (!d)
        return bs_block_error(c, "out of memory");
    c->data = d;
    if (c->p[P_DELAY].num > 0 && !(d->history = bs_history_new(c, c->yw[0], c->p[P_DELAY].num)))
        return -1;
    return 0;
}

static void release(bs_ctx *c)
{
    delay *d = c->data;
    if (d) {
        bs_history_free(d->history);
        free(d->release);
    }
    free(d);
}

static void output(bs_ctx *c)
{
    const delay *d = c->data;
    double *y = c->y[0];
    if (!d->history) {
        for (int i = 0; i < c->yw[0]; i++)
            y[i] = c->u[0][i];
    } else if (d->out == 0) {
        states_initial(y, c->yw[0], &c->p[P_INITIAL]);
    } else {
        bs_history_at(d->history, c->t - c->p[P_DELAY].num, (int)d->out - 1, y);
    }
}

/* Record u; a new segment (the first record, or a jump) is let out a
   delay later. */
static void accepted_step(bs_ctx *c)
{
    delay *d = c->data;
    if (!d->history)
        return;
    int before = bs_history_segment(d->history);
    int segment = bs_history_record(d->history, c->t, c->u[0]);
    if (segment <= before)
        return;
    if (d->head == d->n_release)    /* everything let out: start the queue over */
        d->head = d->n_release = 0;
    if (d->n_release == d->cap_release) {
        long cap = d->cap_release ? 2 * d->cap_release : 8;
        double *grown = realloc(d->release, (size_t)cap * sizeof *grown);
        if (!grown) {
            bs_block_error(c, "out of memory");
            return;
        }
        d->release = grown;
        d->cap_release = cap;
    }
    d->release[d->n_release++] = c->t + c->p[P_DELAY].num;
}

static double next_event(const bs_ctx *c, double after)
{
    const delay *d = c->data;
    return d && d->head < d->n_release ? d->release[d->head] : INFINITY;
}

static void event(bs_ctx *c)
{
    delay *d = c->data;
    if (d->head < d->n_release) {
        d->head++;
        d->out++;
    }
}

const bs_block_type bs_transport_delay_block = {
    .name = "transport_delay",
    .summary = "y(t) = u(t - delay), initial before; jumps come out exactly a delay later",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .release = release,
    .linear = 1,
    .accepted_step = accepted_step,
};
