/*
 * context.c -- the run-time half of the block API (block.h): what a block
 * may ask of its run (times, labels), and what it may hand to it (errors,
 * warnings, results, tables).  Everything goes through the context's
 * sim: the model is only read.
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "base/arena.h"
#include "run/run.h"

double bs_run_t0(const bs_ctx *c) { return c->block->model->sim.t0; }
double bs_run_t1(const bs_ctx *c) { return c->sim ? c->sim->t1 : c->block->model->sim.t1; }
double bs_run_dt(const bs_ctx *c) { return c->block->model->sim.dt; }
const char *bs_block_name(const bs_ctx *c) { return c->block->name; }
int bs_run_partial(const bs_ctx *c) { return c->sim && c->sim->partial; }

const void *bs_block_kept(const bs_ctx *c)
{
    return c->block->hybrid ? c->block->hybrid->kept : NULL;
}

double bs_run_steady_fraction(const bs_ctx *c)
{
    return c->block->model->sim.steady_fraction;
}

void bs_input_label(const bs_ctx *c, int port, int k, char *buf, size_t size)
{
    const bs_block *b = c->block;
    const bs_driver *d = &bs_drivers(b)[port];
    const bs_block *src = &b->model->blocks[d->block];
    char pb[24];
    int n;
    if (src->n_out > 1)
        n = snprintf(buf, size, "%s.%s", src->name,
                     bs_block_port_name(src, 1, d->port, pb, sizeof pb));
    else
        n = snprintf(buf, size, "%s", src->name);
    if (bs_in_width(b)[port] > 1 && n >= 0 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, "[%d]", k + 1);
}

/* Record a block's error with a code: model mistakes (BS_E_MODEL) point at
   the block; file trouble (BS_E_IO) is a failed run, not a bad model. */
static int block_fail(bs_ctx *c, int code, const char *fmt, va_list ap)
{
    const bs_block *b = c->block;
    char msg[900];
    vsnprintf(msg, sizeof msg, fmt, ap);
    bs_error *err = c->sim ? c->sim->run_error : NULL;
    if (err && !err->code)
        bs_error_set(err, code, bs_block_file(b), b->mark.line, b->mark.column,
                     "block '%s' (%s): %s", b->name, b->type->name, msg);
    return -1;
}

int bs_block_error(bs_ctx *c, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    block_fail(c, BS_E_MODEL, fmt, ap);
    va_end(ap);
    return -1;
}

void bs_block_warning(bs_ctx *c, const char *fmt, ...)
{
    if (!c->sim || !c->sim->results)
        return;
    char msg[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    bs_error w;
    bs_error_set(&w, 0, bs_block_file(c->block), c->block->mark.line, c->block->mark.column,
                 "block '%s': %s", c->block->name, msg);
    bs_results_add_warning(c->sim->results, &w);
}

void bs_report(bs_ctx *c, const char *signal, const char *key, double value)
{
    bs_sim *s = c->sim;
    if (s && s->results)
        bs_results_add(s->results, c->block, (int)(c->block - s->m->blocks), signal, key,
                       value);
}

int bs_sim_reserve(bs_sim *s, const bs_block *b, double bytes, const char *what,
                   const char *hint, bs_error *err)
{
    const bs_model *m = s->m;
    if (s->reserved + bytes <= s->memory_limit) {
        s->reserved += bytes;
        return 0;
    }
    char needs[32], holds[32], allowed[32];
    bs_format_bytes(bytes, needs, sizeof needs);
    bs_format_bytes(s->reserved + bytes, holds, sizeof holds);
    bs_format_bytes(s->memory_limit, allowed, sizeof allowed);
    char who[300] = "the run";
    if (b)
        snprintf(who, sizeof who, "block '%s' (%s)", b->name, b->type->name);
    if (err && !err->code)
        bs_error_set(err, BS_E_MODEL, b ? bs_block_file(b) : m->path, b ? b->mark.line : 0,
                     b ? b->mark.column : 0, "%s: %s would need %s, and the run would hold %s, "
                     "more than simulation.memory_limit (%s): raise it, or %s", who, what,
                     needs, holds, allowed, hint ? hint : "shorten the run or record less");
    return BS_E_MODEL;
}

int bs_run_reserve(bs_ctx *c, double bytes, const char *what)
{
    if (!c->sim)
        return 0;
    return bs_sim_reserve(c->sim, c->block, bytes, what, NULL, c->sim->run_error) ? -1 : 0;
}

bs_table *bs_table_new(bs_ctx *c, const char *file, int columns, long capacity)
{
    bs_sim *s = c->sim;
    if (!s || !s->results) {
        bs_block_error(c, "a table outside a run");
        return NULL;
    }
    char what[96];
    snprintf(what, sizeof what, "a recording of %ld rows of %d numbers", capacity, columns);
    if (bs_run_reserve(c, (double)capacity * columns * sizeof(double), what))
        return NULL;
    if (file && (bs_file_claim_name(s, c->block, file, s->run_error) ||
                 bs_file_claim_formats(s, c->block, file, s->formats, s->run_error)))
        return NULL;
    bs_table *t = bs_results_add_table(s->results, c->block, file, columns, capacity);
    if (!t && s->run_error && !s->run_error->code)
        bs_error_set(s->run_error, BS_E_NOMEM, bs_block_file(c->block), c->block->mark.line,
                     c->block->mark.column, "block '%s' (%s): out of memory for a table of "
                     "%ld rows of %d numbers", c->block->name, c->block->type->name, capacity,
                     columns);
    return t;
}

int bs_table_set_formats(bs_ctx *c, bs_table *t, const char *const *names, int n)
{
    unsigned formats = 0;
    for (int i = 0; i < n; i++) {
        unsigned f = bs_table_formats(names[i]);
        if (!f)
            return bs_block_error(c, "format '%s' is not csv, npy or mat", names[i]);
        formats |= f;
    }
    if (!formats)
        return 0;
    bs_table_choose_formats(t, formats);
    const char *file = bs_table_file(t);
    return file ? bs_file_claim_formats(c->sim, c->block, file, formats, c->sim->run_error)
                : 0;
}
