/*
 * fcn.c -- y = an expression of the inputs, t and the model's parameters.
 *
 * `expression` is one text, or a list of them for a wider output (their
 * values one after another, as a mux would put them).  Each is compiled
 * once in setup (block.h, "Expressions of signals"): a parameter is a
 * constant in it, and evaluating it allocates nothing and looks up no
 * name.  An input read without an index is read elementwise, so each
 * text gives as many elements as its widest such input (1 if none).
 * With `inputs: 0` the block is a source: an expression of t alone (a
 * road's bump).
 *
 * Every abs, sign, min, max, floor, ceil, comparison and condition in
 * the expression is a switch with a mode and a zero-crossing function of
 * its own, per element: the block evaluates with its modes held, so the
 * solver never steps across a kink (max(0, k*(u1 - u2)) stays 0 while
 * the mode says so) and the engine locates each switch as an event.  The
 * slots below only lay the programs' modes and functions side by side:
 * text by text, element by element.
 */
#include <math.h>
#include <stdlib.h>

#include "blocksim/block.h"

enum { P_EXPRESSION, P_INPUTS };

static const bs_param_spec params[] = {
    {"expression", BS_P_STRINGS, NULL, 1, "an expression of u (or u1 .. uN, elements u[k]), t "
     "and the parameters, e.g. \"max(0, k*(u1 - u2))\"; a list of them for a wider output"},
    {"inputs", BS_P_NUMBER, "1", 0, "number of inputs: 1 is u, more are u1 .. uN; 0 makes "
     "a source, an expression of t and the parameters"},
    {0}
};

typedef struct {
    const bs_program *program;
    int width;                 /* elements it computes                       */
    int y0, mode0, zc0;        /* where its values, modes and functions start */
} fcn_text;

typedef struct {
    int n;                     /* texts                                      */
    double *stack;             /* scratch for the deepest of them            */
    fcn_text text[];
} fcn_data;

/* The modes of element e of text tx (NULL when it has none). */
static int *modes_of(const bs_ctx *c, const fcn_text *tx, int e)
{
    int nm = bs_program_modes(tx->program);
    return nm ? c->mode + tx->mode0 + e * nm : NULL;
}

static int setup(bs_setup *s)
{
    const bs_value *inputs = bs_setup_param(s, P_INPUTS), *e = bs_setup_param(s, P_EXPRESSION);
    if (!(inputs->num >= 0 && inputs->num <= 1024) || inputs->num != floor(inputs->num))
        return bs_setup_error(s, inputs, "inputs must be a whole number from 0 to 1024, not %g",
                              inputs->num);
    if (bs_setup_ports(s, (int)inputs->num, 1))
        return -1;
    for (int k = 0; k < e->n; k++)
        if (bs_setup_compile(s, e, k, (int)inputs->num))
            return -1;
    return 0;
}

static int widths(bs_setup *s)
{
    int n = bs_setup_param(s, P_EXPRESSION)->n, total = 0, modes = 0, zcs = 0;
    for (int k = 0; k < n; k++) {
        const bs_program *p = bs_setup_program(s, k);
        int w = bs_setup_program_width(s, p);
        if (w < 0)
            return -1;
        if (w == 0)
            return 0;                        /* an input width not known yet */
        total += w;
        modes += w * bs_program_modes(p);
        zcs += w * bs_program_zero_crossings(p);
    }
    bs_set_output_width(s, 0, total);
    if (!bs_setup_is_final(s))
        return 0;
    bs_setup_modes(s, modes);
    bs_setup_zero_crossings(s, zcs);
    for (int k = 0, at = 0; k < n; k++) {
        const bs_program *p = bs_setup_program(s, k);
        int w = bs_setup_program_width(s, p), nz = bs_program_zero_crossings(p);
        for (int e = 0; e < w; e++)
            for (int i = 0; i < nz; i++)
                bs_setup_zero_crossing_direction(s, at++, bs_program_zero_crossing_direction(p, i));
    }
    return 0;
}

static int init(bs_ctx *c)
{
    int n = c->p[P_EXPRESSION].n, stack = 1;
    fcn_data *d = calloc(1, sizeof *d + (size_t)n * sizeof d->text[0]);
    if (!d)
        return bs_block_error(c, "out of memory");
    c->data = d;
    d->n = n;
    for (int k = 0, y = 0, m = 0, z = 0; k < n; k++) {
        fcn_text *tx = &d->text[k];
        tx->program = bs_block_program(c, k);
        tx->width = bs_program_width(tx->program, c);
        tx->y0 = y;
        tx->mode0 = m;
        tx->zc0 = z;
        y += tx->width;
        m += tx->width * bs_program_modes(tx->program);
        z += tx->width * bs_program_zero_crossings(tx->program);
        if (bs_program_stack(tx->program) > stack)
            stack = bs_program_stack(tx->program);
        for (int e = 0; bs_program_modes(tx->program) && e < tx->width; e++)
            bs_program_init_modes(tx->program, modes_of(c, tx, e));
    }
    if (!(d->stack = malloc((size_t)stack * sizeof *d->stack)))
        return bs_block_error(c, "out of memory");
    return 0;
}

static void release(bs_ctx *c)
{
    fcn_data *d = c->data;
    if (d)
        free(d->stack);
    free(d);
}

static void output(bs_ctx *c)
{
    const fcn_data *d = c->data;
    for (int k = 0; k < d->n; k++) {
        const fcn_text *tx = &d->text[k];
        for (int e = 0; e < tx->width; e++)
            c->y[0][tx->y0 + e] = bs_program_eval(tx->program, c, e, modes_of(c, tx, e), NULL,
                                                  d->stack);
    }
}

static void zero_crossings(bs_ctx *c)
{
    const fcn_data *d = c->data;
    for (int k = 0; k < d->n; k++) {
        const fcn_text *tx = &d->text[k];
        int nz = bs_program_zero_crossings(tx->program);
        for (int e = 0; nz && e < tx->width; e++)
            bs_program_eval(tx->program, c, e, modes_of(c, tx, e), c->zc + tx->zc0 + e * nz,
                            d->stack);
    }
}

static void crossing(bs_ctx *c, const int *direction)
{
    const fcn_data *d = c->data;
    for (int k = 0; k < d->n; k++) {
        const fcn_text *tx = &d->text[k];
        int nz = bs_program_zero_crossings(tx->program);
        for (int e = 0; nz && e < tx->width; e++)
            bs_program_crossing(tx->program, modes_of(c, tx, e), direction + tx->zc0 + e * nz);
    }
}

static int set_mode(bs_ctx *c)
{
    const fcn_data *d = c->data;
    int changed = 0;
    for (int k = 0; k < d->n; k++) {
        const fcn_text *tx = &d->text[k];
        for (int e = 0; bs_program_modes(tx->program) && e < tx->width; e++)
            changed |= bs_program_set_mode(tx->program, c, e, modes_of(c, tx, e), d->stack);
    }
    return changed;
}

const bs_block_type bs_fcn_block = {
    .name = "fcn",
    .summary = "an expression of the inputs, t and the parameters; its abs, min, max, "
               "comparisons and conditions switch at located zero crossings",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .release = release,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
