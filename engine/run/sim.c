/*
 * sim.c -- a run: its tables, block lifetimes, and the run loop (init,
 * outputs, derivatives, events, samples, finish).
 *
 * Between "major times" the solver integrates the continuous states; the
 * right-hand side runs every continuous block's output() in schedule
 * order, then the derivatives of the blocks with states.  The major times
 * are the union of the sample clocks (the output grid, a sink's own
 * period, a discrete block's hits; each kept as base + k*period so that
 * nothing drifts), the source events (a step's switching time) and the
 * zero crossings the solver locates (events.c).  Where something jumps --
 * a time event, a crossing that changes a mode or resets a state, a
 * discrete output that changes at its hit (discrete.c) -- the solver
 * stops exactly there and restarts: a discontinuity is never smeared over
 * a step.  Discrete hits and time events are solver stop times; the
 * output grid is not (the solver interpolates there), unless a block
 * keeps a history (a delay), which then records the input at every step
 * the solver accepts and needs every major time to be one.  At a major
 * time only the blocks a due sink needs are evaluated: each clock has its
 * "cone", the blocks upstream of its samplers along direct-feedthrough
 * inputs, in schedule order.
 *
 * Everything the per-step path touches is laid out by bs_sim_new as flat
 * arrays of {function, context} calls; a run allocates nothing per step
 * and looks up no names.  A model without zero crossings, discrete blocks
 * or histories registers no root function and runs exactly the loop it
 * always did.  The model is only read, so any number of sims of one model
 * may run at once.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "run/run.h"
#include "run/solver.h"

/* The blocks' x and dx point into the sim's own arrays (s->x and
   s->scratch_dx, from init on): the state CVODE hands over is copied in
   and the derivatives copied out.  Two sequential passes over n numbers
   cost far less than pointing every stateful block's context at CVODE's
   vector of the moment, which touches a cache line per block -- at 10^5
   blocks most of an evaluation's memory traffic.  At a major time the
   blocks may change s->x themselves (a crossing that resets a state):
   the solver restarts from it. */
static inline void state_in(bs_sim *s, const double *x)
{
    if (x != s->x)
        memcpy(s->x, x, (size_t)s->m->nx * sizeof *x);
}

static inline void call_all(const bs_call *calls, int n, double t)
{
    for (int i = 0; i < n; i++) {
        if (calls[i].ctx->t != t)   /* Newton iterations repeat t: keep lines clean */
            calls[i].ctx->t = t;
        calls[i].fn(calls[i].ctx);
    }
}

void bs_sim_state_in(bs_sim *s, const double *x) { state_in(s, x); }
void bs_sim_call_all(const bs_call *calls, int n, double t) { call_all(calls, n, t); }

/* Is any element of input p of block b NaN or infinite? */
static int input_nonfinite(const bs_sim *s, const bs_block *b, int p)
{
    const double *u = s->ctx[b - s->m->blocks].u[p];
    for (int e = 0; e < bs_in_width(b)[p]; e++)
        if (!isfinite(u[e]))
            return 1;
    return 0;
}

/* The derivative of state k is not finite: walk back from its block along
   inputs that are not finite to the first block whose inputs are all
   finite -- the one that made the bad value.  Rare path: the run is over. */
static const bs_block *blame(const bs_sim *s, int k)
{
    const bs_model *m = s->m;
    const bs_block *b = NULL;
    for (int i = 0; i < s->n_stateful && !b; i++)
        if (k >= s->stateful[i]->x_offset && k < s->stateful[i]->x_offset + s->stateful[i]->nx)
            b = s->stateful[i];
    for (int hops = 0; b && hops < m->n_blocks; hops++) {
        int p = 0;
        while (p < b->n_in && !input_nonfinite(s, b, p))
            p++;
        if (p == b->n_in)
            return b;
        b = &m->blocks[bs_drivers(b)[p].block];
    }
    return b;
}

static int rhs_blocks(double t, const double *x, double *dx, void *user)
{
    bs_sim *s = user;
    state_in(s, x);
    call_all(s->out, s->n_out, t);
    call_all(s->deriv, s->n_deriv, t);
    memcpy(dx, s->scratch_dx, (size_t)s->m->nx * sizeof *dx);
    if (s->m->nx == 0)
        dx[0] = 0.0; /* the stand-in state of a model with crossings but no states */
    double sum = 0; /* one pass: NaN or infinity anywhere makes it non-finite */
    for (int i = 0; i < s->m->nx; i++)
        sum += dx[i] * 0.0;
    if (sum == 0.0)
        return 0;
    for (int i = 0; i < s->m->nx && !s->culprit; i++)
        if (!isfinite(dx[i]))
            s->culprit = blame(s, i);
    return 1; /* > 0: CVODE retries with a smaller step, then gives up */
}

/* An affine diagram (jacobian.h) evaluated as f = J x + G s(t) + c0: the
   sources' outputs, then one pass over J's and G's rows -- a few numbers
   a state where the blocks touch a few hundred bytes each, so a large
   linear diagram costs about what the same equations written by hand
   do.  The sums round in another order than the blocks' do (the results
   agree within the tolerances, not bit for bit), so only the band, KLU
   and GMRES solvers use it: dense runs keep their counts exactly.  A
   value that is not finite is traced by the blocks themselves. */
static int rhs_affine(double t, const double *x, double *dx, void *user)
{
    bs_sim *s = user;
    const bs_jacobian *j = s->jacobian;
    call_all(s->sources, s->n_sources, t);
    double *sv = s->source_values;
    for (int k = 0; k < j->n_sources; k++)
        sv[k] = s->signals[j->source_signal[k]];
    double sum = 0;
    for (int i = 0; i < j->n; i++) {
        double v = s->offset[i];
        for (long e = j->row_start[i]; e < j->row_start[i + 1]; e++)
            v += j->row_value[e] * x[j->row_col[e]];
        for (long e = j->g_start[i]; e < j->g_start[i + 1]; e++)
            v += j->g_value[e] * sv[j->g_source[e]];
        dx[i] = v;
        sum += v * 0.0;
    }
    return sum == 0.0 ? 0 : rhs_blocks(t, x, dx, user);
}

static int rhs(double t, const double *x, double *dx, void *user)
{
    bs_sim *s = user;
    return s->offset ? rhs_affine(t, x, dx, user) : rhs_blocks(t, x, dx, user);
}

/* Ready the affine evaluation: the sources' calls, and c0 = f(t0, 0) -
   G s(t0) from one evaluation by the blocks (0 for the blocks there are
   now, which have no constant terms).  -1: out of memory; a value that is
   not finite there leaves the blocks to evaluate f (s->offset NULL). */
static int prepare_affine(bs_sim *s)
{
    const bs_model *m = s->m;
    const bs_jacobian *j = s->jacobian;
    int n = m->nx;
    free(s->source_values);    /* an earlier try that fell back */
    free(s->sources);
    s->offset = malloc(((size_t)n + 1) * sizeof *s->offset);
    s->source_values = malloc(((size_t)j->n_sources + 1) * sizeof *s->source_values);
    s->sources = malloc(((size_t)m->n_blocks + 1) * sizeof *s->sources);
    double *keep = malloc(((size_t)n + 1) * sizeof *keep);
    double *zero = calloc((size_t)n + 1, sizeof *zero);
    int rc = s->offset && s->source_values && s->sources && keep && zero ? 0 : -1;
    int finite = 0;
    if (rc == 0) {
        s->n_sources = 0;
        for (int i = 0; i < s->n_out; i++) {
            const bs_block *b = s->out[i].ctx->block;
            if (b->n_in == 0 && b->nx == 0)
                s->sources[s->n_sources++] = s->out[i];
        }
        memcpy(keep, s->x, (size_t)n * sizeof *keep);
        double *f0 = s->offset;
        finite = rhs_blocks(s->t0, zero, f0, s) == 0;
        s->culprit = NULL;
        for (int k = 0; finite && k < j->n_sources; k++)
            s->source_values[k] = s->signals[j->source_signal[k]];
        for (int i = 0; finite && i < n; i++)
            for (long e = j->g_start[i]; e < j->g_start[i + 1]; e++)
                f0[i] -= j->g_value[e] * s->source_values[j->g_source[e]];
        memcpy(s->x, keep, (size_t)n * sizeof *keep);
    }
    free(keep);
    free(zero);
    if (rc || !finite) {
        free(s->offset);
        s->offset = NULL;
    }
    return rc;
}

/* ---- The tables -------------------------------------------------------------- */

/* The clock of hits at base + k period (a new one, or one with the same
   hits).  Discrete blocks' clocks are solver stop times. */
static int clock_for(bs_sim *s, double period, double base, int discrete)
{
    for (int i = 0; i < s->n_clocks; i++) {
        bs_clock *c = &s->clocks[i];
        if (fabs(c->period - period) <= 1e-12 * period && fabs(c->base - base) <= 1e-12 * period) {
            c->discrete |= discrete;
            return i;
        }
    }
    bs_clock *c = &s->clocks[s->n_clocks];
    memset(c, 0, sizeof *c);
    c->period = period;
    c->base = base;
    c->discrete = discrete;
    return s->n_clocks++;
}

/* The cone of some readers (a clock's samplers, the blocks with
   zero-crossing functions, those that keep a history): every continuous
   block whose output they read, found by walking back from them along
   direct-feedthrough inputs (a block without feedthrough needs only its
   state), kept in schedule order.  mark and stack are scratch of the
   model's size. */
int bs_sim_cone(bs_sim *s, const int *readers, int n_readers, bs_call **cone, int *n_cone,
                char *mark, int *stack)
{
    const bs_model *m = s->m;
    memset(mark, 0, (size_t)m->n_blocks);
    int top = 0;
    for (int i = 0; i < n_readers; i++) {
        const bs_block *b = &m->blocks[readers[i]];
        for (int p = 0; p < b->n_in; p++)
            stack[top++] = bs_drivers(b)[p].block;
        while (top > 0) {
            int k = stack[--top];
            if (mark[k])
                continue;
            mark[k] = 1;
            const bs_block *d = &m->blocks[k];
            for (int p = 0; p < d->n_in; p++)
                if (bs_feedthrough(d)[p] && !mark[bs_drivers(d)[p].block])
                    stack[top++] = bs_drivers(d)[p].block;
        }
    }
    int size = 1;
    for (int i = 0; i < s->n_out; i++)
        size += mark[s->out[i].ctx->block - m->blocks];
    *cone = bs_arena_array(&s->arena, (size_t)size, sizeof **cone);
    *n_cone = 0;
    if (!*cone)
        return -1;
    for (int i = 0; i < s->n_out; i++)
        if (mark[s->out[i].ctx->block - m->blocks])
            (*cone)[(*n_cone)++] = s->out[i];
    return 0;
}

/* A clock's cone: the blocks its samplers read. */
static int build_cone(bs_sim *s, int clock, char *mark, int *stack, int *readers)
{
    int n = 0;
    for (int i = 0; i < s->n_samplers; i++)
        if (s->sampler_clock[i] == clock)
            readers[n++] = s->samplers[i];
    bs_clock *c = &s->clocks[clock];
    return bs_sim_cone(s, readers, n, &c->cone, &c->n_cone, mark, stack);
}

static int is_discrete(const bs_block *b)
{
    return b->hybrid && b->hybrid->discrete;
}

/* Contexts: each block sees its parameters, widths, pointers into the
   sim's signal buffer for its ports, and its slices of the run's modes,
   discrete states and zero-crossing values. */
static int lay_out_contexts(bs_sim *s)
{
    const bs_model *m = s->m;
    bs_arena *a = &s->arena;
    size_t n_xd = 0, n_modes = 0, n_zc = 0;
    for (int i = 0; i < m->n_blocks; i++) {
        const bs_block_hybrid *h = m->blocks[i].hybrid;
        if (h) {
            n_xd += (size_t)h->n_discrete;
            n_modes += (size_t)h->n_modes;
            n_zc += (size_t)h->n_zc;
        }
    }
    s->ctx = bs_arena_array(a, (size_t)m->n_blocks + 1, sizeof *s->ctx);
    s->inited = bs_arena_array(a, (size_t)m->n_blocks + 1, 1);
    s->signals = bs_arena_array(a, (size_t)m->n_signals + 1, sizeof *s->signals);
    s->xd = bs_arena_array(a, n_xd + 1, sizeof *s->xd);
    s->modes = bs_arena_array(a, n_modes + 1, sizeof *s->modes);
    s->zc = bs_arena_array(a, n_zc + 1, sizeof *s->zc);
    if (!s->ctx || !s->inited || !s->signals || !s->xd || !s->modes || !s->zc)
        return -1;
    s->n_modes = (int)n_modes;
    s->n_zc = (int)n_zc;
    n_xd = n_modes = n_zc = 0;
    for (int i = 0; i < m->n_blocks; i++) {
        const bs_block *b = &m->blocks[i];
        bs_ctx *c = &s->ctx[i];
        *c = bs_block_static_ctx(b);
        c->sim = s;
        const double **u = bs_arena_array(a, (size_t)b->n_in + 1, sizeof *u);
        double **y = bs_arena_array(a, (size_t)b->n_out + 1, sizeof *y);
        if (!u || !y)
            return -1;
        for (int p = 0; p < b->n_out; p++)
            y[p] = s->signals + bs_out_offset(b)[p];
        for (int p = 0; p < b->n_in; p++) {
            const bs_block *d = &m->blocks[bs_drivers(b)[p].block];
            u[p] = s->signals + bs_out_offset(d)[bs_drivers(b)[p].port];
        }
        c->u = u;
        c->y = y;
        c->xd = s->xd + n_xd;
        c->mode = s->modes + n_modes;
        c->zc = s->zc + n_zc;
        n_xd += (size_t)c->nxd;
        n_modes += (size_t)c->nmode;
        n_zc += (size_t)c->nzc;
    }
    return 0;
}

/* How many blocks have each slot, so that the lists are sized exactly. */
static void count_slots(const bs_model *m, size_t *eventful, size_t *samplers,
                        size_t *recorders, size_t *discrete)
{
    *eventful = *samplers = *recorders = *discrete = 1;
    for (int i = 0; i < m->n_blocks; i++) {
        const bs_block_type *t = m->blocks[i].type;
        *eventful += t->next_event != NULL;
        *samplers += t->sample != NULL && m->blocks[i].sample_period >= 0;
        *recorders += t->accepted_step != NULL;
        *discrete += (size_t)is_discrete(&m->blocks[i]);
    }
}

static int lay_out_calls(bs_sim *s)
{
    const bs_model *m = s->m;
    bs_arena *a = &s->arena;
    size_t n = (size_t)m->n_blocks + 1, n_eventful, n_samplers, n_recorders, n_discrete;
    count_slots(m, &n_eventful, &n_samplers, &n_recorders, &n_discrete);
    s->out = bs_arena_array(a, n, sizeof *s->out);
    s->deriv = bs_arena_array(a, n, sizeof *s->deriv);
    s->stateful = bs_arena_array(a, n, sizeof *s->stateful);
    s->eventful = bs_arena_array(a, n_eventful, sizeof *s->eventful);
    s->event_next = bs_arena_array(a, n_eventful, sizeof *s->event_next);
    s->samplers = bs_arena_array(a, n_samplers, sizeof *s->samplers);
    s->sampler_clock = bs_arena_array(a, n_samplers, sizeof *s->sampler_clock);
    s->recorders = bs_arena_array(a, n_recorders, sizeof *s->recorders);
    s->recorder_event = bs_arena_array(a, n_recorders, sizeof *s->recorder_event);
    s->discrete = bs_arena_array(a, n_discrete, sizeof *s->discrete);
    s->discrete_clock = bs_arena_array(a, n_discrete, sizeof *s->discrete_clock);
    s->clocks = bs_arena_array(a, n + 1, sizeof *s->clocks);
    s->x = bs_arena_array(a, (size_t)m->nx + 1, sizeof *s->x);
    s->scratch_dx = bs_arena_array(a, (size_t)m->nx + 1, sizeof *s->scratch_dx);
    if (!s->out || !s->deriv || !s->stateful || !s->eventful || !s->event_next ||
        !s->samplers || !s->sampler_clock || !s->recorders || !s->recorder_event ||
        !s->discrete || !s->discrete_clock || !s->clocks || !s->x || !s->scratch_dx)
        return -1;
    clock_for(s, m->sim.dt, m->sim.t0, 0); /* clock 0: the output grid */
    for (int k = 0; k < m->n_blocks; k++) {
        int i = m->order[k];
        const bs_block *b = &m->blocks[i];
        if (b->type->output && !is_discrete(b)) /* discrete outputs: at hits only */
            s->out[s->n_out++] = (bs_call){b->type->output, &s->ctx[i]};
        if (b->type->derivatives && b->nx > 0)
            s->deriv[s->n_deriv++] = (bs_call){b->type->derivatives, &s->ctx[i]};
        if (b->nx > 0)
            s->stateful[s->n_stateful++] = b;
        if (b->type->accepted_step) {
            s->recorder_event[s->n_recorders] = b->type->next_event ? s->n_eventful : -1;
            s->recorders[s->n_recorders++] = i;
        }
        if (b->type->next_event)
            s->eventful[s->n_eventful++] = i;
        if (is_discrete(b)) {
            s->discrete_clock[s->n_discrete] =
                clock_for(s, b->sample_period, b->hybrid->sample_offset, 1);
            s->discrete[s->n_discrete++] = i;
        }
        if (b->type->sample && b->sample_period >= 0) {
            s->sampler_clock[s->n_samplers] =
                is_discrete(b) ? clock_for(s, b->sample_period, b->hybrid->sample_offset, 1)
                : clock_for(s, b->sample_period > 0 ? b->sample_period : m->sim.dt, m->sim.t0, 0);
            s->samplers[s->n_samplers++] = i;
        }
    }
    char *mark = malloc(n);
    int *stack = malloc((n + (size_t)m->n_inputs + 1) * sizeof *stack);
    int *readers = malloc(n * sizeof *readers);
    int rc = mark && stack && readers ? 0 : -1;
    if (rc == 0)
        rc = bs_discrete_layout(s);
    for (int c = 0; rc == 0 && c < s->n_clocks; c++)
        rc = build_cone(s, c, mark, stack, readers);
    if (rc == 0)
        rc = bs_events_layout(s, mark, stack);
    if (rc == 0)
        rc = bs_sim_cone(s, s->recorders, s->n_recorders, &s->record_cone, &s->n_record_cone,
                         mark, stack);
    free(mark);
    free(stack);
    free(readers);
    return rc;
}

bs_sim *bs_sim_new(const bs_model *m, bs_error *err)
{
    bs_error_clear(err);
    if (m->inspected) {
        bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "this model was built to be shown "
                     "(bs_model_inspect), not run: build it with bs_model_build");
        return NULL;
    }
    bs_sim *s = calloc(1, sizeof *s);
    if (s) {
        s->m = m;
        if (lay_out_contexts(s) || lay_out_calls(s)) {
            bs_sim_free(s);
            s = NULL;
        }
    }
    if (!s)
        bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
    return s;
}

void bs_sim_free(bs_sim *s)
{
    if (!s)
        return;
    bs_sim_release_blocks(s);
    bs_file_claims_clear(s);
    bs_jacobian_free(s->jacobian);
    free(s->offset);
    free(s->source_values);
    free(s->sources);
    bs_arena_free(&s->arena);
    free(s);
}

/* ---- Block lifetimes ------------------------------------------------------------ */

void bs_sim_begin(bs_sim *s, double t1, const char *out_dir, bs_results *r, bs_error *err)
{
    s->t0 = s->m->sim.t0;
    s->t1 = t1;
    s->out_dir = out_dir;
    s->formats = BS_TABLE_CSV;
    s->results = r;
    s->run_error = err;
    s->partial = 0;
    s->refused = 0;
    /* what the model and this sim's tables already hold counts */
    s->reserved = (double)s->m->arena.total + (double)s->arena.total;
    s->memory_limit = s->m->sim.memory_limit;
    s->culprit = NULL;
    s->solver = NULL;
    s->n_events = 0;
    s->log_full = 0;
    s->consecutive = 0;
    s->last_event_t = -INFINITY;
    s->stop_block = NULL;
}

int bs_sim_init_blocks(bs_sim *s, double *x, double *dx, double t, int sinks_too, bs_error *err)
{
    const bs_model *m = s->m;
    memset(s->signals, 0, ((size_t)m->n_signals + 1) * sizeof *s->signals);
    memset(s->modes, 0, ((size_t)s->n_modes + 1) * sizeof *s->modes);
    memset(s->zc, 0, ((size_t)s->n_zc + 1) * sizeof *s->zc);
    for (int i = 0; i < m->n_blocks; i++)   /* discrete states: zero unless init says */
        memset(s->ctx[i].xd, 0, (size_t)s->ctx[i].nxd * sizeof *s->ctx[i].xd);
    for (int i = 0; i < m->n_blocks; i++) {
        const bs_block *b = &m->blocks[i];
        bs_ctx *c = &s->ctx[i];
        c->x = x + b->x_offset;
        c->dx = dx + b->x_offset;
        c->t = t;
        c->data = NULL;
        int sink = !b->type->output && !b->type->derivatives && b->nx == 0 &&
                   !b->type->set_mode && !b->type->update;
        if (sink && !sinks_too)
            continue;
        s->inited[i] = 1; /* release is owed even if init fails half way */
        if (b->type->init && b->type->init(c) != 0) {
            if (!err->code) /* every failure says something, even a block's slip */
                bs_error_set(err, BS_E_MODEL, bs_block_file(b), b->mark.line, b->mark.column,
                             "block '%s' (%s) failed to start, without a reason given",
                             b->name, b->type->name);
            return err->code;
        }
    }
    return 0;
}

void bs_sim_release_blocks(bs_sim *s)
{
    for (int i = 0; s->ctx && i < s->m->n_blocks; i++) {
        const bs_block *b = &s->m->blocks[i];
        if (s->inited[i] && b->type->release)
            b->type->release(&s->ctx[i]);
        else if (s->inited[i])
            free(s->ctx[i].data); /* the default release: one malloc'd record */
        s->inited[i] = 0;
        s->ctx[i].data = NULL;
    }
}

long bs_run_max_samples(const bs_ctx *c)
{
    const bs_sim *s = c->sim;
    const bs_model *m = s->m;
    int grid = !(c->block->sample_period > 0);
    double p = grid ? m->sim.dt : c->block->sample_period;
    double n = floor((s->t1 - m->sim.t0) / p * (1 + 1e-12) + 1e-9) + 1;
    n += grid; /* the output grid also samples the stop time when it is off the grid */
    n += c->block->hybrid && c->block->hybrid->discrete; /* hits from an offset */
    return n < BS_MAX_SAMPLES ? (long)n : (long)BS_MAX_SAMPLES;
}

/* ---- Progress on a terminal ------------------------------------------------------ */

typedef struct {
    FILE *f;
    double started, drawn;     /* wall-clock seconds                          */
    int shown;
} bs_progress;

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(bs_progress *p, double t, double t0, double t1)
{
    if (!p->f)
        return;
    double now = wall();
    if (now - p->started < 1.0 || now - p->drawn < 0.1)
        return;
    p->drawn = now;
    p->shown = 1;
    fprintf(p->f, "\r  t = %-12.6g of %g  [%3.0f%%]  ", t, t1, 100.0 * (t - t0) / (t1 - t0));
    fflush(p->f);
}

/* ---- The loop ------------------------------------------------------------------------ */

/* BDF's Jacobian and CVODE's saved copy of it, held against the memory
   budget before they are allocated: n^2 numbers each when dense, the band
   or the nonzeros (with KLU's factors, about as many again) otherwise. */
static int reserve_jacobian(bs_sim *s, const bs_solver_config *cfg, bs_error *err)
{
    const bs_model *m = s->m;
    const bs_jacobian *j = cfg->jacobian;
    const bs_block *most = NULL;    /* named in the message: the block with most states */
    for (int i = 0; i < s->n_stateful; i++)
        if (!most || s->stateful[i]->nx > most->nx)
            most = s->stateful[i];
    double n = m->nx, bytes = 0;
    if (cfg->linear_solver == BS_LINEAR_DENSE) {
        bytes = 2.0 * n * n * sizeof(double);
    } else if (cfg->linear_solver == BS_LINEAR_BAND) {
        int lower = cfg->reordered ? j->order_lower : j->lower;
        int upper = cfg->reordered ? j->order_upper : j->upper;
        bytes = 2.0 * n * (2.0 * lower + upper + 1) * sizeof(double);
    } else if (cfg->linear_solver == BS_LINEAR_KLU) {
        bytes = 4.0 * (double)j->nnz * (sizeof(double) + sizeof(long));
    }
    char what[160], hint[200] = "";
    snprintf(what, sizeof what, "the %s Jacobian of the model's %d states (%d of them its own)",
             bs_linear_solver_name(cfg->linear_solver), m->nx, most->nx);
    if (cfg->linear_solver == BS_LINEAR_DENSE && j && (double)j->nnz < n * n / 4)
        snprintf(hint, sizeof hint, "set simulation.linear_solver: klu (its Jacobian has %ld "
                 "nonzeros, not %.0f), or ", j->nnz, n * n);
    snprintf(hint + strlen(hint), sizeof hint - strlen(hint),
             "integrate with simulation.method: adams, which needs no Jacobian");
    if (bs_sim_reserve(s, most, bytes, what, hint, err))
        return err->code;
    /* SUNDIALS does not survive a failed allocation of its matrices (it
       writes through the NULL): ask the C library first for as much as
       it will take (and a margin, for CVODE's vectors and what it
       allocates on the way), so that a process limit (ulimit -v) is a
       message */
    void *probe = bytes >= (1 << 20) ? malloc((size_t)(bytes * 1.05) + (8 << 20)) : NULL;
    if (bytes >= (1 << 20) && !probe) {
        char needs[32];
        bs_format_bytes(bytes, needs, sizeof needs);
        return bs_error_set(err, BS_E_NOMEM, bs_block_file(most), most->mark.line,
                            most->mark.column, "block '%s' (%s): out of memory: %s needs %s; %s",
                            most->name, most->type->name, what, needs, hint);
    }
    free(probe);
    return 0;
}

/* Newton's linear solver: the model's choice, `auto` resolved by size and
   by the Jacobian's structure (built once per sim, from the model). */
static int choose_linear_solver(bs_sim *s, bs_solver_config *cfg, bs_error *err)
{
    if (!s->jacobian && bs_jacobian_build(s->m, &s->jacobian, err))
        return err->code;
    cfg->jacobian = s->jacobian;
    cfg->linear_solver = s->m->sim.linear_solver;
    if (cfg->linear_solver == BS_LINEAR_AUTO)
        cfg->linear_solver = bs_jacobian_choose(s->m->nx, s->jacobian, &cfg->reordered);
    else if (cfg->linear_solver == BS_LINEAR_BAND) /* asked for: reorder if it narrows */
        cfg->reordered = s->jacobian->order &&
                         s->jacobian->order_lower + s->jacobian->order_upper <
                             s->jacobian->lower + s->jacobian->upper;
    if (cfg->linear_solver != BS_LINEAR_DENSE && s->jacobian->affine && !s->offset &&
        prepare_affine(s))
        return bs_error_set(err, BS_E_NOMEM, s->m->path, 0, 0, "out of memory");
    return 0;
}

/* The blocks that keep a history record their input at (t, x): after
   every step the solver accepts, and again after an event (a second
   record at one time with another value is a jump).  A record may put
   a new time event in the block's queue (the jump, a delay later).  A
   block that could not record (its memory budget) stops the run. */
static int record(bs_sim *s, double t)
{
    call_all(s->record_cone, s->n_record_cone, t);
    for (int i = 0; i < s->n_recorders; i++) {
        bs_ctx *c = &s->ctx[s->recorders[i]];
        c->t = t;
        c->block->type->accepted_step(c);
        int e = s->recorder_event[i];
        if (e >= 0)
            s->event_next[e] = c->block->type->next_event(c, t);
    }
    return s->run_error && s->run_error->code ? s->run_error->code : 0;
}

/* The time events due at t (a step's switching time, a delay letting a
   jump out): event(), logged.  Returns how many. */
static int time_events(bs_sim *s, double t, double eps, const bs_block **who)
{
    int n = 0;
    for (int i = 0; i < s->n_eventful; i++) {
        const bs_block *b = &s->m->blocks[s->eventful[i]];
        bs_ctx *c = &s->ctx[s->eventful[i]];
        if (s->event_next[i] > t + eps)
            continue;
        c->t = t;
        if (b->type->event)
            b->type->event(c);
        s->event_next[i] = b->type->next_event(c, t + eps);
        bs_events_log(s, b, t, -1, 0);
        *who = b;
        n++;
    }
    return n;
}

/* The sinks due at t sample; the due clocks move on.  The output grid
   (clock 0) also samples the end when it falls between grid points, so
   that the last row is the end. */
static void sample(bs_sim *s, double t, int at_end, double eps)
{
    const bs_model *m = s->m;
    for (int c = 0; c < s->n_clocks; c++) {
        bs_clock *ck = &s->clocks[c];
        if (!ck->due && !(c == 0 && at_end && ck->last < t - eps))
            continue;
        ck->last = t;
        /* blocks in two due cones run twice: harmless, outputs are pure */
        call_all(ck->cone, ck->n_cone, t);
        for (int i = 0; i < s->n_samplers; i++)
            if (s->sampler_clock[i] == c) {
                bs_ctx *sc = &s->ctx[s->samplers[i]];
                sc->t = t;
                m->blocks[s->samplers[i]].type->sample(sc);
            }
        if (!ck->due)
            continue;
        ck->k++;
        ck->next = ck->base + (double)ck->k * ck->period;
        ck->due = 0;
    }
}

/* Everything that happens at a major time t, in order: the history
   records the step that ended here; the blocks whose functions crossed
   (root) switch; time events fire; modes settle; discrete blocks due
   compute their outputs and updates (and modes settle again if those
   moved); a stop is noted; sinks sample; and where anything jumped the
   histories record the new values and the solver restarts from (t, s->x):
   the blocks see the solver's state copied into s->x, and may change it. */
static int major(bs_sim *s, double t, int root, int first, double eps, bs_error *err)
{
    if (s->solver)
        state_in(s, bs_solver_state(s->solver));
    int changed = 0, events = 0, rc = 0;
    if (s->n_recorders && !first && (rc = record(s, t)) != 0) /* at the start: once settled */
        return rc;
    const bs_block *who = NULL;
    if (root)
        events += bs_events_crossings(s, t, &changed, &who);
    if (s->n_eventful) {
        int n = time_events(s, t, eps, &who);
        events += n;
        changed |= n > 0;
    }
    if ((first || changed) && (rc = bs_events_settle(s, t, err)) != 0)
        return rc;
    int hits = 0;
    for (int c = 0; c < s->n_clocks; c++) {
        bs_clock *ck = &s->clocks[c];
        ck->due = ck->next <= t + eps;
        hits |= ck->due && ck->discrete;
    }
    if (hits && bs_discrete_hit(s, t)) {
        changed = 1;
        if ((rc = bs_events_settle(s, t, err)) != 0)
            return rc;
    }
    if (events && (rc = bs_events_progress(s, t, who, err)) != 0)
        return rc;
    if (s->stop_block)
        bs_results_set_stop(s->results, s->stop_block, t);
    sample(s, t, t >= s->t1 - eps || s->stop_block, eps);
    if ((changed || first) && s->n_recorders && (rc = record(s, t)) != 0)
        return rc;
    int over = t >= s->t1 - eps || s->stop_block; /* nothing left to integrate */
    if (changed && s->solver && !over && (rc = bs_solver_restart(s->solver, t, s->x, err)) != 0)
        return rc;
    return 0;
}

/* The first hit of each clock at or after the start. */
static void start_clocks(bs_sim *s)
{
    for (int c = 0; c < s->n_clocks; c++) {
        bs_clock *ck = &s->clocks[c];
        double k = ceil((s->t0 - ck->base) / ck->period - 1e-9);
        ck->k = k > 0 ? (long)k : 0;
        ck->next = ck->base + (double)ck->k * ck->period;
        ck->last = -INFINITY;
        ck->due = 0;
    }
}

/* From t towards target, not past hard (a stop time): *t is where the
   solver got to, *root whether a crossing stopped it there.  A model that
   keeps histories steps one accepted step at a time and records each. */
static int advance(bs_sim *s, double *t, double target, double hard, int *root, bs_error *err)
{
    int rc;
    *root = 0;
    if (!s->n_recorders) {
        rc = bs_solver_advance(s->solver, target, hard, err);
        *root = rc == BS_SOLVER_ROOT;
        *t = *root ? bs_solver_time(s->solver) : target;
        return rc < 0 ? rc : 0;
    }
    for (;;) {
        rc = bs_solver_step(s->solver, target, err);
        if (rc < 0)
            return rc;
        *t = bs_solver_time(s->solver);
        if (rc == BS_SOLVER_ROOT) {
            *root = 1;
            return 0;
        }
        if (rc == BS_SOLVER_STOP || *t >= target) {
            *t = target;
            return 0;
        }
        state_in(s, bs_solver_state(s->solver));
        if ((rc = record(s, *t)) != 0)
            return rc;
    }
}

static int integrate(bs_sim *s, const bs_run_options *opt, double *t_end, bs_error *err)
{
    const bs_model *m = s->m;
    const double eps = 1e-9 * fmin(m->sim.dt, s->t1 - s->t0);
    double t = s->t0;
    bs_progress prog = {.f = opt->progress, .started = wall()};

    start_clocks(s);
    for (int i = 0; i < s->n_eventful; i++) {
        const bs_block *b = &m->blocks[s->eventful[i]];
        s->event_next[i] = b->type->next_event(&s->ctx[s->eventful[i]], t);
    }
    int rc = major(s, t, 0, 1, eps, err);
    *t_end = t;
    /* zero crossings are located by the solver: a model that has some but
       no states gets one state that stays 0, so that there is a solver
       (dense: there is no structure to exploit) */
    if (rc == 0 && (m->nx > 0 || s->n_zc > 0)) {
        bs_solver_config cfg = {.adams = m->sim.adams, .rtol = m->sim.rtol,
                                .atol = m->sim.atol, .max_step = m->sim.max_step,
                                .max_steps = m->sim.max_steps,
                                .linear_solver = BS_LINEAR_DENSE};
        if (m->nx > 0 && !m->sim.adams && choose_linear_solver(s, &cfg, err))
            return err->code;
        if (m->nx > 0 && !m->sim.adams && reserve_jacobian(s, &cfg, err)) {
            s->refused = 1;
            return err->code;
        }
        s->solver = bs_solver_new(m->nx ? m->nx : 1, t, s->x, &cfg, rhs, s, err);
        if (!s->solver)
            rc = BS_E_SOLVER;
        else if (s->n_zc > 0)
            rc = bs_solver_roots(s->solver, s->n_zc, s->zc_direction, bs_events_roots, err);
    }
    while (rc == 0 && t < s->t1 - eps && !s->stop_block) {
        if (opt->stop_flag && *opt->stop_flag) {
            rc = bs_error_set(err, BS_E_INTERRUPTED, m->path, 0, 0, "interrupted at t = %.10g",
                              t);
            break;
        }
        if (opt->time_limit > 0 && wall() - prog.started > opt->time_limit) {
            rc = bs_error_set(err, BS_E_INTERRUPTED, m->path, 0, 0, "stopped at t = %.10g: the "
                              "run took longer than its time limit of %g s", t, opt->time_limit);
            break;
        }
        progress(&prog, t, s->t0, s->t1);

        /* the next major time: the nearest clock, time event or the end;
           discrete hits and time events are stop times */
        double target = s->t1, hard = s->t1;
        for (int c = 0; c < s->n_clocks; c++) {
            target = fmin(target, s->clocks[c].next);
            if (s->clocks[c].discrete)
                hard = fmin(hard, s->clocks[c].next);
        }
        for (int i = 0; i < s->n_eventful; i++)
            hard = fmin(hard, s->event_next[i]);
        if (hard <= target + eps)
            target = hard;
        int root = 0;
        if (s->solver) {
            if ((rc = advance(s, &t, target, hard, &root, err)) != 0) {
                size_t len = strlen(err->message);
                if (s->culprit && len < sizeof err->message)
                    snprintf(err->message + len, sizeof err->message - len,
                             "; block '%s' gives a value that is not a finite number",
                             s->culprit->name);
                break;
            }
        } else {
            t = target;
        }
        rc = major(s, t, root, 0, eps, err);
        *t_end = t;
    }
    if (prog.shown) {
        fprintf(prog.f, "\r%60s\r", "");
        fflush(prog.f);
    }
    return rc;
}

/* What must hold before anything runs: a stop time, an output directory. */
static int run_checks(const bs_sim *s, bs_error *err)
{
    const bs_model *m = s->m;
    if (!(s->t1 > m->sim.t0) || !isfinite(s->t1 - m->sim.t0))
        return bs_error_set(err, BS_E_MODEL, m->path, 0, 0,
                            "the stop time %g is not a finite time after the start time %g",
                            s->t1, m->sim.t0);
    for (int c = 0; c < s->n_clocks; c++)
        if ((s->t1 - m->sim.t0) / s->clocks[c].period > BS_MAX_SAMPLES)
            return bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "a stop time of %g would make "
                                "more than 1e12 %s", s->t1, c ? "sample hits" : "output points");
    if (s->out_dir && !s->out_dir[0])
        return bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "the output directory is empty");
    if (s->out_dir && bs_mkdir_p(s->out_dir))
        return bs_error_set(err, BS_E_IO, m->path, 0, 0, "cannot create output directory '%s'",
                            s->out_dir);
    return 0;
}

int bs_sim_run(bs_sim *s, const bs_run_options *opt, bs_results **results, bs_error *err)
{
    const bs_model *m = s->m;
    bs_error_clear(err);
    *results = bs_results_new(m->n_blocks);
    if (!*results)
        return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
    bs_solver_stats none = {0};
    bs_results_set_status(*results, 1, m->sim.t0, &none); /* until it has run */
    bs_sim_begin(s, isnan(opt->stop_time) ? m->sim.t1 : opt->stop_time, opt->out_dir,
                 *results, err);
    if (opt->formats)
        s->formats = opt->formats;
    if (opt->memory_limit > 0 && opt->memory_limit < s->memory_limit)
        s->memory_limit = opt->memory_limit;
    int rc = run_checks(s, err);
    if (rc) {
        bs_results_seal(*results);
        return rc;
    }
    double t_end = s->t0;
    memset(s->x, 0, ((size_t)m->nx + 1) * sizeof *s->x);
    rc = bs_sim_init_blocks(s, s->x, s->scratch_dx, s->t0, 1, err);
    int started = rc == 0; /* a block refused to start: nothing ran, touch no file */
    if (started)
        rc = integrate(s, opt, &t_end, err);
    if (s->refused)
        started = 0;

    /* finish even after a failure: sinks keep what was computed, marked partial */
    s->partial = rc != 0;
    bs_error finish_err;
    bs_error_clear(&finish_err);
    s->run_error = rc ? &finish_err : err;
    for (int i = 0; started && i < m->n_blocks; i++) {
        const bs_block *b = &m->blocks[i];
        if (s->inited[i] && b->type->finish && b->type->finish(&s->ctx[i]) && rc == 0)
            rc = err->code ? err->code : BS_E_IO;
    }
    bs_solver_stats st = {0};
    if (s->solver)
        bs_solver_get_stats(s->solver, &st);
    st.t_reached = t_end;
    st.events = s->n_events;
    bs_results_set_status(*results, s->partial, t_end, &st);
    if (started && s->out_dir) {
        /* a file that could not be written (a full disk) makes the run's
           output incomplete: it is no longer "complete", and files.c has
           removed any older file of that name */
        int wrc = bs_write_tables(s, rc ? &finish_err : err);
        if (wrc) {
            bs_results_set_status(*results, 1, t_end, &st);
            if (rc == 0)
                rc = wrc;
        }
    }
    bs_sim_release_blocks(s);
    bs_file_claims_clear(s);
    bs_solver_free(s->solver);
    s->solver = NULL;
    bs_results_seal(*results);
    s->run_error = NULL;
    s->results = NULL;
    return rc;
}

int bs_model_run(const bs_model *m, const bs_run_options *opt, bs_results **results,
                 bs_error *err)
{
    *results = NULL;
    bs_sim *s = bs_sim_new(m, err);
    if (!s)
        return err->code;
    int rc = bs_sim_run(s, opt, results, err);
    bs_sim_free(s);
    return rc;
}

bs_run_options bs_run_defaults(void)
{
    bs_run_options o = {.stop_time = NAN, .out_dir = "out"};
    return o;
}
