/*
 * ports.c -- every block's ports, wires bound to them, widths inferred:
 * the setup half of the block API (block.h).
 *
 * Each block's setup() declares its ports (counts, names, feedthrough);
 * then every wire is bound to an output and an input port (every input
 * driven exactly once); then widths propagate to a fixed point.
 *
 * Width inference: every output width starts unknown (0).  Each pass calls
 * every block's widths() with the input widths known so far; blocks set
 * what they can.  When a pass changes nothing, one final pass (inputs all
 * known) lets each block check its inputs and declare its states.
 *
 * Port tables come from the model's arena: a block costs no mallocs.
 */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "base/expr_program.h"
#include "model/model.h"

struct bs_setup {
    bs_model *m;          /* the model being built                            */
    bs_block *b;          /* the block whose slot is running                  */
    int final;            /* final widths pass                                */
    int changed;          /* an output width changed in this pass             */
    int too_wide;         /* a block asked for a width above BS_MAX_WIDTH     */
    int nomem;            /* the arena ran out while a block declared itself  */
    bs_error *err;        /* where bs_setup_error writes                      */
};

/* ---- The setup API (block.h) ---------------------------------------------- */

const bs_value *bs_setup_param(const bs_setup *s, int index)
{
    return &s->b->params[index];
}

const char *bs_setup_block_name(const bs_setup *s)
{
    return s->b->name;
}

/* A block's port tables are one piece of the arena (see model.h). */
int bs_setup_ports(bs_setup *s, int n_inputs, int n_outputs)
{
    bs_block *b = s->b;
    if (n_inputs < 0 || n_outputs < 0 || n_inputs > BS_MAX_WIDTH || n_outputs > BS_MAX_WIDTH)
        return bs_setup_error(s, NULL, "%d inputs and %d outputs: not a number of ports",
                              n_inputs, n_outputs);
    if (b->ports)
        s->m->n_inputs -= b->n_in; /* setup declared ports twice: the last ones count */
    b->n_in = n_inputs;
    b->n_out = n_outputs;
    size_t ni = (size_t)n_inputs, no = (size_t)n_outputs;
    size_t bytes = (ni + no) * sizeof(const char *) + ni * sizeof(bs_driver) +
                   (2 * ni + 2 * no) * sizeof(int);
    if (!(b->ports = bs_arena_alloc(&s->m->arena, bytes)))
        return bs_error_set(s->err, BS_E_NOMEM, s->m->path, 0, 0, "out of memory");
    s->m->n_inputs += n_inputs;
    for (int i = 0; i < n_inputs; i++) {
        bs_in_names(b)[i] = n_inputs == 1 ? "in" : NULL; /* NULL: "in<k>" */
        bs_feedthrough(b)[i] = 1;
        bs_drivers(b)[i].block = -1;
    }
    for (int j = 0; j < n_outputs; j++)
        bs_out_names(b)[j] = n_outputs == 1 ? "out" : NULL;
    return 0;
}

void bs_setup_input_name(bs_setup *s, int port, const char *name)
{
    bs_in_names(s->b)[port] = name;
}

void bs_setup_output_name(bs_setup *s, int port, const char *name)
{
    bs_out_names(s->b)[port] = name;
}

void bs_setup_feedthrough(bs_setup *s, int port, int direct)
{
    bs_feedthrough(s->b)[port] = direct != 0;
}

void bs_setup_sample_period(bs_setup *s, double period)
{
    s->b->sample_period = period;
}

int bs_setup_input_count(const bs_setup *s)
{
    return s->b->n_in;
}

int bs_setup_elementwise(bs_setup *s)
{
    bs_block *b = s->b;
    int wide = 0;
    for (int i = 0; i < b->n_in; i++)
        if (bs_in_width(b)[i] > wide)
            wide = bs_in_width(b)[i];
    bs_set_output_width(s, 0, wide);
    for (int i = 0; s->final && i < b->n_in; i++)
        if (bs_in_width(b)[i] != 1 && bs_in_width(b)[i] != wide)
            return bs_setup_error(s, NULL, "input %d is %d wide but the output is %d wide "
                                  "(inputs must be 1 wide or all the same width)", i + 1,
                                  bs_in_width(b)[i], wide);
    return 0;
}

int bs_setup_is_final(const bs_setup *s)
{
    return s->final;
}

int bs_input_width(const bs_setup *s, int port)
{
    return bs_in_width(s->b)[port];
}

int bs_output_width(const bs_setup *s, int port)
{
    return bs_out_width(s->b)[port];
}

void bs_set_output_width(bs_setup *s, int port, int width)
{
    if (width > BS_MAX_WIDTH) {
        s->too_wide = 1;
        width = BS_MAX_WIDTH;
    }
    if (width > 0 && bs_out_width(s->b)[port] != width) {
        bs_out_width(s->b)[port] = width;
        s->changed = 1;
    }
}

int bs_widths_scalar(bs_setup *s)
{
    for (int port = 0; port < s->b->n_out; port++)
        bs_set_output_width(s, port, 1);
    return 0;
}

void bs_setup_states(bs_setup *s, int n)
{
    s->b->nx = n;
}

/* ---- Hybrid parts: sample times, discrete states, zero crossings, modes -- */

/* The block's hybrid record, made on first use (most blocks never ask). */
static bs_block_hybrid *hybrid(bs_setup *s)
{
    if (!s->b->hybrid)
        s->b->hybrid = bs_arena_alloc(&s->m->arena, sizeof *s->b->hybrid);
    if (!s->b->hybrid)
        s->nomem = 1;
    return s->b->hybrid;
}

static int clamp_count(int n)
{
    return n < 0 ? 0 : n > BS_MAX_WIDTH ? BS_MAX_WIDTH : n;
}

void bs_setup_sample_time(bs_setup *s, double period, double offset)
{
    bs_block_hybrid *h = hybrid(s);
    if (!h)
        return;
    h->discrete = 1;
    h->sample_offset = offset;
    s->b->sample_period = period;
}

int bs_setup_sample_params(bs_setup *s, const bs_value *period, const bs_value *offset)
{
    double p = period->num, o = offset ? offset->num : 0.0;
    const bs_sim_config *c = &s->m->sim;
    if (!(p > 0 && isfinite(p)))
        return bs_setup_error(s, period, "%s must be a positive number of seconds, not %g",
                              s->b->type->params[period - s->b->params].name, p);
    if (!(o >= 0 && o < p))
        return bs_setup_error(s, offset, "%s must be at least 0 and less than the sample "
                              "time %g, not %g", s->b->type->params[offset - s->b->params].name,
                              p, o);
    if ((c->t1 - c->t0) / p > BS_MAX_SAMPLES)
        return bs_setup_error(s, period, "a sample time of %g would make more than 1e12 hits "
                              "between start and stop", p);
    bs_setup_sample_time(s, p, o);
    return s->nomem ? bs_error_set(s->err, BS_E_NOMEM, s->m->path, 0, 0, "out of memory") : 0;
}

void bs_setup_discrete_states(bs_setup *s, int n)
{
    bs_block_hybrid *h = hybrid(s);
    if (h)
        h->n_discrete = clamp_count(n);
}

void bs_setup_zero_crossings(bs_setup *s, int n)
{
    bs_block_hybrid *h = hybrid(s);
    if (!h)
        return;
    n = clamp_count(n);
    if (n > h->n_zc) { /* declared again, larger: a fresh table (the arena keeps the old) */
        h->zc_direction = bs_arena_array(&s->m->arena, (size_t)n, 1);
        if (!h->zc_direction) {
            s->nomem = 1;
            n = 0;
        }
    }
    for (int i = 0; i < n; i++)
        h->zc_direction[i] = 0;
    h->n_zc = n;
}

void bs_setup_zero_crossing_direction(bs_setup *s, int i, int direction)
{
    bs_block_hybrid *h = s->b->hybrid;
    if (h && i >= 0 && i < h->n_zc)
        h->zc_direction[i] = (signed char)(direction > 0 ? 1 : direction < 0 ? -1 : 0);
}

void bs_setup_modes(bs_setup *s, int n)
{
    bs_block_hybrid *h = hybrid(s);
    if (h)
        h->n_modes = clamp_count(n);
}

int bs_setup_error(bs_setup *s, const bs_value *at, const char *fmt, ...)
{
    char msg[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const bs_mark *mk = at ? &at->mark : &s->b->mark;
    return bs_block_fail(s->b, mk, s->err, "block '%s' (%s): %s", s->b->name, s->b->type->name,
                         msg);
}

/* ---- Expressions of signals (block.h: compiled programs) ------------------ */

/* The node text `item` of parameter `param` of the block was written as
   (NULL when it was not written: a default). */
static const bs_node *text_node(const bs_setup *s, int param, int item)
{
    const bs_model *m = s->m;
    const bs_node *body = m->diagram->blocks[s->b - m->blocks].value;
    const bs_node *n = bs_node_lookup(body, s->b->type->params[param].name);
    if (n && bs_node_kind(n) == BS_NODE_LIST)
        n = (uint32_t)item < bs_node_count(n) ? n->u.items[item] : NULL;
    return n && bs_node_kind(n) == BS_NODE_TEXT ? n : NULL;
}

/* An error at byte `offset` of that text (a quoted text starts one column
   after its mark), with the chain of inclusions. */
static int text_error(bs_setup *s, int param, int item, int offset, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
static int text_error(bs_setup *s, int param, int item, int offset, const char *fmt, ...)
{
    char msg[700];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const bs_block *b = s->b;
    const bs_node *n = text_node(s, param, item);
    if (!n)
        return bs_setup_error(s, &b->params[param], "%s", msg);
    bs_error_set(s->err, BS_E_MODEL, bs_node_file(s->m->diagram, n), (int)n->line,
                 bs_node_column(n) + bs_node_quoted(n) + offset, "block '%s', parameter '%s': %s",
                 b->name, b->type->params[param].name, msg);
    bs_diagram_explain(s->m->diagram, bs_node_file_index(n), s->err);
    return BS_E_MODEL;
}

static const char *program_text(const bs_block *b, const bs_program *p)
{
    const bs_value *v = &b->params[p->param];
    return v->strs ? v->strs[p->item] : v->str;
}

int bs_setup_compile(bs_setup *s, const bs_value *v, int item, int n_inputs)
{
    bs_block *b = s->b;
    bs_model *m = s->m;
    long param = v - b->params;
    if (param < 0 || param >= b->n_params)
        return bs_setup_error(s, NULL, "bs_setup_compile: not one of the block's parameters");
    const char *text = v->strs ? (item >= 0 && item < v->n ? v->strs[item] : NULL)
                               : item == 0 ? v->str : NULL;
    if (!text)
        return bs_setup_error(s, v, "%s has no text %d",
                              b->type->params[param].name, item + 1);
    const bs_diagram *d = m->diagram;
    int i = (int)(b - m->blocks);
    const bs_vars *vars = m->scope_vars ? m->scope_vars[bs_diagram_scope_of(d, i)] : m->vars;
    bs_expr_error e;
    struct bs_program *p;
    if (bs_expr_compile(text, vars, n_inputs, &m->arena, &p, &e) < 0)
        return text_error(s, (int)param, item, e.offset, "%s", e.message);
    p->param = (int)param;
    p->item = item;
    bs_block_hybrid *h = hybrid(s);
    if (h && h->n_programs == h->cap_programs) {
        int cap = h->cap_programs ? 2 * h->cap_programs : 4;
        const bs_program **grown = bs_arena_array(&m->arena, (size_t)cap, sizeof *grown);
        if (grown && h->n_programs)
            memcpy(grown, h->programs, (size_t)h->n_programs * sizeof *grown);
        h->programs = grown;
        h->cap_programs = grown ? cap : 0;
    }
    if (!h || !h->programs)
        return bs_error_set(s->err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
    h->programs[h->n_programs++] = p;
    return 0;
}

static const bs_program *program_of(const bs_block *b, int i)
{
    const bs_block_hybrid *h = b->hybrid;
    return h && i >= 0 && i < h->n_programs ? h->programs[i] : NULL;
}

const bs_program *bs_setup_program(const bs_setup *s, int i)
{
    return program_of(s->b, i);
}

const bs_program *bs_block_program(const bs_ctx *c, int i)
{
    return program_of(c->block, i);
}

/* The length of the name at byte `offset` of text. */
static int name_length(const char *text, int offset)
{
    int n = 0;
    while (text[offset + n] == '_' || (text[offset + n] >= '0' && text[offset + n] <= '9') ||
           ((text[offset + n] | 32) >= 'a' && (text[offset + n] | 32) <= 'z'))
        n++;
    return n;
}

int bs_setup_program_width(bs_setup *s, const bs_program *p)
{
    const bs_block *b = s->b;
    const char *text = program_text(b, p);
    int width = 1, first = -1;
    for (int r = 0; r < p->n_refs; r++) {
        const struct bs_input_ref *ref = &p->refs[r];
        int w = bs_in_width(b)[ref->port], at = ref->offset;
        if (w <= 0)
            return 0;
        if (ref->element >= 0) {
            if (ref->element >= w && s->final)
                return text_error(s, p->param, p->item, at, "%.*s[%d]: %.*s is %d wide",
                                  name_length(text, at), text + at, ref->element + 1,
                                  name_length(text, at), text + at, w);
            continue;
        }
        if (w == 1)
            continue;
        if (width == 1) {
            width = w;
            first = r;
        } else if (w != width && s->final) {
            int f = p->refs[first].offset;
            return text_error(s, p->param, p->item, at, "%.*s is %d wide but %.*s is %d wide: "
                              "inputs read without an index must be 1 wide or all as wide "
                              "(index one: %.*s[1])", name_length(text, at), text + at, w,
                              name_length(text, f), text + f, width, name_length(text, at),
                              text + at);
        }
    }
    return width;
}

/* ---- Files a block reads, what it keeps ---------------------------------- */

int bs_setup_path(bs_setup *s, const bs_value *at, const char *name, char *buf, size_t size)
{
    const char *from = bs_block_file(s->b);
    const char *slash = strrchr(from, '/');
    int dir = name[0] == '/' || !slash ? 0 : (int)(slash - from) + 1;
    int n = snprintf(buf, size, "%.*s%s", dir, from, name);
    if (n < 0 || (size_t)n >= size)
        return bs_setup_error(s, at, "the path of '%s' is too long", name);
    return 0;
}

void *bs_setup_keep(bs_setup *s, size_t bytes, const char *what)
{
    bs_block_hybrid *h = hybrid(s);
    if (!h) {
        bs_error_set(s->err, BS_E_NOMEM, s->m->path, 0, 0, "out of memory");
        return NULL;
    }
    if (bs_model_budget(s->m, s->b, (double)bytes, what, s->err)) {
        bs_block_explain(s->b, s->err);
        return NULL;
    }
    void *p = bs_arena_alloc(&s->m->arena, bytes ? bytes : 1);
    if (!p) {
        bs_error_set(s->err, BS_E_NOMEM, s->m->path, 0, 0, "out of memory for %s", what);
        return NULL;
    }
    h->kept = p;
    return p;
}

/* ---- Wires --------------------------------------------------------------- */

/* A port as written: a name, or a 1-based number; NULL means the only port. */
static int find_port(const bs_model *m, const bs_block *b, int output, const char *written,
                     const bs_node *at, bs_error *err)
{
    int n = output ? b->n_out : b->n_in;
    const char *dir = output ? "output" : "input";
    if (n == 0)
        return bs_node_error(m->diagram, at, err, "block '%s' (%s) has no %s ports", b->name,
                             b->type->name, dir);
    if (!written) {
        if (n == 1)
            return 0;
        return bs_node_error(m->diagram, at, err, "block '%s' (%s) has %d %s ports: say which, "
                             "e.g. '%s.%d'", b->name, b->type->name, n, dir, b->name, 1);
    }
    char *end;
    long k = strtol(written, &end, 10);
    if (*end == 0 && end != written) {
        if (k >= 1 && k <= n)
            return (int)k - 1;
        return bs_node_error(m->diagram, at, err, "block '%s' (%s) has no %s port %ld (it has "
                             "%d)", b->name, b->type->name, dir, k, n);
    }
    for (int i = 0; i < n; i++) { /* the declared name, or the generic in<k> */
        char generic[24], pb[24];
        snprintf(generic, sizeof generic, "%s%d", output ? "out" : "in", i + 1);
        if (strcmp(written, generic) == 0 ||
            strcmp(written, bs_block_port_name(b, output, i, pb, sizeof pb)) == 0)
            return i;
    }
    char names[64][24];
    const char *list[64];
    int nl = n < 64 ? n : 64;
    char avail[400] = "";
    for (int i = 0; i < nl; i++) {
        list[i] = bs_block_port_name(b, output, i, names[i], sizeof names[i]);
        size_t len = strlen(avail);
        snprintf(avail + len, sizeof avail - len, "%s%s", i ? ", " : "", list[i]);
    }
    const char *near = bs_closest_name(written, list, (size_t)nl);
    if (near)
        return bs_node_error(m->diagram, at, err, "block '%s' (%s) has no %s port '%s' (did you "
                             "mean '%s'?)", b->name, b->type->name, dir, written, near);
    return bs_node_error(m->diagram, at, err, "block '%s' (%s) has no %s port '%s' (its %s "
                         "ports: %s)", b->name, b->type->name, dir, written, dir, avail);
}

/* "blk" or "blk.port": the block's index, and the port as written (NULL
   for none). */
static int wire_end(const bs_model *m, const bs_node *n, int *block, const char **port,
                    bs_error *err)
{
    const char *s = n->u.text;
    const char *dot = strchr(s, '.');
    size_t len = dot ? (size_t)(dot - s) : strlen(s);
    *block = bs_block_findn(m, s, len);
    if (*block < 0) {
        char name[256];
        snprintf(name, sizeof name, "%.*s", (int)(len < 255 ? len : 255), s);
        const char **names = malloc(((size_t)m->n_blocks + 1) * sizeof *names);
        for (int i = 0; names && i < m->n_blocks; i++)
            names[i] = m->blocks[i].name;
        const char *near = names ? bs_closest_name(name, names, (size_t)m->n_blocks) : NULL;
        int rc = bs_node_error(m->diagram, n, err, "connections: no block named '%s'%s%s%s",
                               name, near ? " (did you mean '" : "", near ? near : "",
                               near ? "'?)" : "");
        free(names);
        return rc;
    }
    if (dot && !dot[1])
        return bs_node_error(m->diagram, n, err, "connections: missing port name after '%.*s.'",
                             (int)len, s);
    *port = dot ? dot + 1 : NULL;
    return 0;
}

/* A port that a swap file's new block lacks: say where the block came
   from.  Returns BS_E_MODEL. */
static int note_swapped(const bs_model *m, const bs_block *b, bs_error *err)
{
    const bs_diagram *d = m->diagram;
    const bs_node *by = d->n_replaced ? bs_diagram_replaced_by(d, b->name) : NULL;
    size_t len = strlen(err->message);
    if (by)
        snprintf(err->message + len, sizeof err->message - len, " (block '%s' was replaced "
                 "by %s:%u:%d; its wires were kept)", b->name, bs_node_file(d, by), by->line,
                 bs_node_column(by));
    return BS_E_MODEL;
}

static int bind_wires(bs_model *m, bs_error *err)
{
    const bs_diagram *dg = m->diagram;
    for (int w = 0; w < dg->n_wires; w++) {
        const bs_dwire *wire = &dg->wires[w];
        int fb, tb;
        const char *fport, *tport;
        if (wire_end(m, wire->from, &fb, &fport, err) || wire_end(m, wire->to, &tb, &tport, err))
            return BS_E_MODEL;
        bs_block *from = &m->blocks[fb], *to = &m->blocks[tb];
        int op = find_port(m, from, 1, fport, wire->from, err);
        if (op < 0)
            return note_swapped(m, from, err);
        int ip = find_port(m, to, 0, tport, wire->to, err);
        if (ip < 0)
            return note_swapped(m, to, err);
        bs_driver *d = &bs_drivers(to)[ip];
        char pb[24];
        if (d->block >= 0)
            return bs_node_error(dg, wire->to, err, "input '%s' of block '%s' is driven "
                                 "twice (already by '%s', line %d)",
                                 bs_block_port_name(to, 0, ip, pb, sizeof pb), to->name,
                                 m->blocks[d->block].name, d->mark.line);
        d->block = fb;
        d->port = op;
        d->mark = bs_node_mark(wire->to);
        from->connected = to->connected = 1;
    }
    for (int i = 0; i < m->n_blocks; i++) {
        bs_block *b = &m->blocks[i];
        for (int p = 0; p < b->n_in; p++) {
            char pb[24];
            if (bs_drivers(b)[p].block < 0) {
                bs_block_fail(b, NULL, err, "input '%s' of block '%s' (%s) is not connected",
                              bs_block_port_name(b, 0, p, pb, sizeof pb), b->name,
                              b->type->name);
                note_swapped(m, b, err);
                if (!m->inspected)
                    return BS_E_MODEL;
                /* inspected: a warning, and the input reads as a scalar */
                if (bs_model_add_warning(m, NULL, NULL, "%s", "") == 0) {
                    bs_error *w = &m->warnings[m->n_warnings - 1];
                    *w = *err;
                    w->code = 0;
                }
                bs_error_clear(err);
            }
        }
        if (!b->connected && bs_model_add_warning(m, b, &b->mark,
                                                  "block '%s' is connected to nothing", b->name))
            return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
    }
    return 0;
}

/* ---- Widths -------------------------------------------------------------- */

static int widths_pass(bs_model *m, int final, int *changed, bs_error *err)
{
    bs_setup s = {.m = m, .final = final, .err = err};
    for (int i = 0; i < m->n_blocks; i++) {
        bs_block *b = &m->blocks[i];
        for (int p = 0; p < b->n_in; p++) {
            const bs_driver *d = &bs_drivers(b)[p];
            bs_in_width(b)[p] = d->block < 0 ? 1 : bs_out_width(&m->blocks[d->block])[d->port];
        }
        s.b = b;
        if (b->type->widths && b->type->widths(&s)) {
            if (!err->code)
                bs_setup_error(&s, NULL, "its input widths were refused, without a reason "
                               "given");
            return BS_E_MODEL;
        }
        if (s.too_wide)
            return bs_setup_error(&s, NULL, "a signal wider than %d values", BS_MAX_WIDTH);
        if (s.nomem)
            return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
    }
    *changed = s.changed;
    return 0;
}

static int infer_widths(bs_model *m, bs_error *err)
{
    int changed = 1, passes = 0;
    while (changed) {
        if (widths_pass(m, 0, &changed, err))
            return BS_E_MODEL;
        if (++passes > 4 * m->n_blocks + 8)
            break; /* widths only grow from known values; this bounds a bad block */
    }
    for (int i = 0; i < m->n_blocks; i++) {
        bs_block *b = &m->blocks[i];
        for (int p = 0; p < b->n_in; p++) {
            char pb[24];
            if (bs_in_width(b)[p] <= 0)
                return bs_block_fail(b, NULL, err, "cannot infer the width of input '%s' of "
                                     "block '%s': nothing upstream fixes it (a block with "
                                     "states, given an initial state of the right length, does)",
                                     bs_block_port_name(b, 0, p, pb, sizeof pb), b->name);
        }
    }
    if (widths_pass(m, 1, &changed, err))
        return BS_E_MODEL;
    for (int i = 0; i < m->n_blocks; i++) {
        bs_block *b = &m->blocks[i];
        for (int p = 0; p < b->n_in; p++) {
            const bs_driver *d = &bs_drivers(b)[p];
            int w = d->block < 0 ? 1 : bs_out_width(&m->blocks[d->block])[d->port];
            if (w != bs_in_width(b)[p]) { /* a block changed its mind in the final pass */
                char pb[24];
                return bs_block_fail(b, NULL, err, "input '%s' of block '%s': width %d does "
                                     "not match its driver's %d",
                                     bs_block_port_name(b, 0, p, pb, sizeof pb), b->name,
                                     bs_in_width(b)[p], w);
            }
        }
        for (int p = 0; p < b->n_out; p++)
            if (bs_out_width(b)[p] <= 0)
                return bs_block_fail(b, NULL, err, "block '%s' (%s): could not infer the "
                                     "width of output %d", b->name, b->type->name, p + 1);
    }
    return 0;
}

int bs_model_ports(bs_model *m, bs_error *err)
{
    bs_setup s = {.m = m, .err = err};
    for (int i = 0; i < m->n_blocks; i++) {
        s.b = &m->blocks[i];
        int rc = s.b->type->setup ? s.b->type->setup(&s) : bs_setup_ports(&s, 0, 0);
        if (rc && !err->code) /* every failure says something, even a block's slip */
            bs_setup_error(&s, NULL, "its parameters were refused, without a reason given");
        if (rc)
            return err->code;
        if (s.nomem)
            return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
        if (!s.b->ports && (rc = bs_setup_ports(&s, 0, 0)) != 0) /* declared none */
            return rc;
    }
    if (bind_wires(m, err) || infer_widths(m, err))
        return err->code ? err->code : BS_E_MODEL;
    return 0;
}

int bs_model_wire(const bs_model *m, int wire, int *from_block, int *from_port, int *to_block,
                  int *to_port)
{
    const bs_diagram *d = m->diagram;
    if (wire < 0 || wire >= d->n_wires)
        return -1;
    bs_error scratch;
    const char *fport, *tport;
    const bs_dwire *w = &d->wires[wire];
    if (wire_end(m, w->from, from_block, &fport, &scratch) ||
        wire_end(m, w->to, to_block, &tport, &scratch))
        return -1;
    *from_port = find_port(m, &m->blocks[*from_block], 1, fport, w->from, &scratch);
    *to_port = find_port(m, &m->blocks[*to_block], 0, tport, w->to, &scratch);
    return *from_port < 0 || *to_port < 0 ? -1 : 0;
}
