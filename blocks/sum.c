/*
 * sum.c -- y = (+/-) u1 (+/-) u2 ...
 *
 * `signs` has one character per input port, '+' or '-'; '|' is a spacer
 * that is skipped (as in Simulink, "+|-" is two inputs).  The output is as
 * wide as the widest input, and scalar inputs are expanded: every input
 * must be 1 wide or the output's width.  init turns the signs into an
 * array of +1/-1 factors in c->data, so output() is one multiply-add loop
 * per input with no string work.  Direct feedthrough; no state.
 */
#include <stdlib.h>

#include "block.h"

enum { P_SIGNS };

static const bs_param_spec params[] = {
    {"signs", BS_P_STRING, "++", 0, "one '+' or '-' per input ('|' is a spacer)"},
    {NULL}
};

#define MAX_INPUTS 32
static const char *const input_names[MAX_INPUTS] = {
    "in1", "in2", "in3", "in4", "in5", "in6", "in7", "in8",
    "in9", "in10", "in11", "in12", "in13", "in14", "in15", "in16",
    "in17", "in18", "in19", "in20", "in21", "in22", "in23", "in24",
    "in25", "in26", "in27", "in28", "in29", "in30", "in31", "in32",
};

static int setup(bs_setup *s)
{
    const bs_value *signs = bs_setup_param(s, P_SIGNS);
    int n = 0;
    for (const char *p = signs->str; *p; p++) {
        if (*p == '|')
            continue;
        if (*p != '+' && *p != '-')
            return bs_setup_error(s, signs, "signs: '%c' is not '+', '-' or '|'", *p);
        n++;
    }
    if (n == 0)
        return bs_setup_error(s, signs, "signs \"%s\" has no '+' or '-': the sum needs an input",
                              signs->str);
    if (n > MAX_INPUTS)
        return bs_setup_error(s, signs, "signs gives %d inputs; at most %d are supported",
                              n, MAX_INPUTS);
    if (bs_setup_ports(s, n, 1) < 0)
        return -1;
    for (int i = 0; i < n; i++)
        bs_setup_input_name(s, i, input_names[i]);
    return 0;
}

/* The output is as wide as the widest input known so far; it may grow as
   more inputs become known.  The final call checks the expansion rule. */
static int widths(bs_setup *s)
{
    const bs_value *signs = bs_setup_param(s, P_SIGNS);
    int n = 0, wide = 0;
    for (const char *p = signs->str; *p; p++)
        n += *p != '|';
    for (int i = 0; i < n; i++)
        if (bs_input_width(s, i) > wide)
            wide = bs_input_width(s, i);
    if (wide > 0)
        bs_set_output_width(s, 0, wide);
    if (!bs_setup_is_final(s))
        return 0;
    for (int i = 0; i < n; i++) {
        int w = bs_input_width(s, i);
        if (w != 1 && w != wide)
            return bs_setup_error(s, NULL, "input %d is %d wide but the sum is %d wide "
                                  "(inputs must be 1 wide or all the same)", i + 1, w, wide);
    }
    return 0;
}

static int init(bs_ctx *c)
{
    double *factor = calloc((size_t)c->n_in, sizeof *factor);
    if (!factor)
        return bs_block_error(c, "out of memory");
    int i = 0;
    for (const char *p = c->p[P_SIGNS].str; *p; p++)
        if (*p != '|')
            factor[i++] = *p == '-' ? -1.0 : 1.0;
    c->data = factor;
    return 0;
}

static void output(bs_ctx *c)
{
    const double *factor = c->data;
    double *y = c->y[0];
    const double *const *u = c->u;
    const int *uw = c->uw;
    int width = c->yw[0], n = c->n_in;
    /* element by element, the inputs in port order from 0.0: the same
       rounding as the sum written out, with the total kept in a register
       (no zeroing pass, no reloads through y) -- most sums are scalar */
    for (int j = 0; j < width; j++) {
        double total = 0.0;
        for (int i = 0; i < n; i++)
            total += factor[i] * u[i][uw[i] == 1 ? 0 : j];   /* 1 wide: expand */
        y[j] = total;
    }
}

static void release(bs_ctx *c)
{
    free(c->data);
    c->data = NULL;
}

const bs_block_type bs_sum_block = {
    .name = "sum",
    .summary = "add and subtract inputs: y = (+/-) u1 (+/-) u2 ... (signs \"+-\")",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .release = release,
    .linear = 1,
};
