/*
 * min_max.c -- the smallest or largest of its inputs.
 *
 * With `inputs` N > 1, elementwise over N inputs (1 wide inputs expand);
 * with N = 1, over the elements of its one input (a 1 wide output).  The
 * mode of each output element is the candidate it passes on, so the
 * output is one input exactly, never a blend.  Each candidate j has a
 * zero-crossing function s (u_selected - u_j) (s = +1 for max, -1 for
 * min), positive while the selection holds; where one falls through zero
 * another candidate overtakes, and the engine locates it.  The selected
 * candidate's own function is a constant 1.
 */
#include <math.h>
#include <string.h>

#include "blocksim/block.h"

enum { P_FUNCTION, P_INPUTS };

static const bs_param_spec params[] = {
    {"function", BS_P_STRING, "max", 0, "min or max", "min|max"},
    {"inputs", BS_P_NUMBER, "2", 0, "number of inputs; 1: over the elements of one input"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *fn = bs_setup_param(s, P_FUNCTION), *inputs = bs_setup_param(s, P_INPUTS);
    if (strcmp(fn->str, "min") != 0 && strcmp(fn->str, "max") != 0)
        return bs_setup_error(s, fn, "function must be min or max, not '%s'", fn->str);
    if (!(inputs->num >= 1 && inputs->num <= 1024) || inputs->num != floor(inputs->num))
        return bs_setup_error(s, inputs, "inputs must be a whole number from 1 to 1024, not %g",
                              inputs->num);
    return bs_setup_ports(s, (int)inputs->num, 1);
}

/* Output elements and candidates per element. */
static void shape(int n_in, int out_width, int in0_width, int *elements, int *candidates)
{
    *elements = n_in == 1 ? 1 : out_width;
    *candidates = n_in == 1 ? in0_width : n_in;
}

static int widths(bs_setup *s)
{
    int n = bs_setup_input_count(s);
    if (n == 1)
        bs_set_output_width(s, 0, 1);
    else if (bs_setup_elementwise(s))
        return -1;
    if (bs_setup_is_final(s)) {
        int elements, candidates;
        shape(n, bs_output_width(s, 0), bs_input_width(s, 0), &elements, &candidates);
        bs_setup_modes(s, elements);
        bs_setup_zero_crossings(s, elements * candidates);
        for (int i = 0; i < elements * candidates; i++)
            bs_setup_zero_crossing_direction(s, i, -1);
    }
    return 0;
}

/* Candidate j of output element e, signed so that larger is better. */
static double candidate(const bs_ctx *c, int e, int j)
{
    double v = c->n_in == 1 ? c->u[0][j] : c->u[j][c->uw[j] == 1 ? 0 : e];
    return c->p[P_FUNCTION].str[1] == 'a' ? v : -v;   /* "max" : "min" */
}

static void output(bs_ctx *c)
{
    int sign = c->p[P_FUNCTION].str[1] == 'a' ? 1 : -1;
    for (int e = 0; e < c->nmode; e++)
        c->y[0][e] = sign * candidate(c, e, c->mode[e]);
}

static void zero_crossings(bs_ctx *c)
{
    int nc = c->nzc / c->nmode;
    for (int e = 0; e < c->nmode; e++) {
        double best = candidate(c, e, c->mode[e]);
        for (int j = 0; j < nc; j++)
            c->zc[e * nc + j] = j == c->mode[e] ? 1.0 : best - candidate(c, e, j);
    }
}

/* Element e's best candidate; a tie goes to `prefer` (then the present). */
static int best(const bs_ctx *c, int e, int prefer)
{
    int nc = c->nzc / c->nmode, pick = prefer;
    for (int j = 0; j < nc; j++)
        if (candidate(c, e, j) > candidate(c, e, pick))
            pick = j;
    return pick;
}

static void crossing(bs_ctx *c, const int *dir)
{
    int nc = c->nzc / c->nmode;
    for (int e = 0; e < c->nmode; e++)
        for (int j = 0; j < nc; j++)
            if (dir[e * nc + j]) {
                c->mode[e] = best(c, e, j);  /* the one overtaking wins a tie */
                break;
            }
}

static int set_mode(bs_ctx *c)
{
    int changed = 0;
    for (int e = 0; e < c->nmode; e++) {
        int m = best(c, e, c->mode[e]);
        changed |= m != c->mode[e];
        c->mode[e] = m;
    }
    return changed;
}

const bs_block_type bs_min_max_block = {
    .name = "min_max",
    .summary = "minimum or maximum of the inputs (or of one input's elements); switches "
               "located as zero crossings",
    .params = params,
    .setup = setup,
    .widths = widths,
    .output = output,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
