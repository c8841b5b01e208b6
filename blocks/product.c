/*
 * product.c -- y = u1 (* or /) u2 (* or /) ... elementwise.
 *
 * `ops` has one character per input port: '*' multiplies by that input,
 * '/' divides by it (so "/" alone is 1/u).  Widths follow the sum's rule:
 * the output is as wide as the widest input and 1-wide inputs are
 * expanded.  init turns the operators into a flag array in c->data.
 * Division by zero gives an infinity, which the solver then reports.
 * Direct feedthrough; no state.
 */
#include <stdlib.h>

#include "block.h"

enum { P_OPS };

static const bs_param_spec params[] = {
    {"ops", BS_P_STRING, "**", 0, "one '*' (multiply) or '/' (divide) per input"},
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
    const bs_value *ops = bs_setup_param(s, P_OPS);
    int n = 0;
    for (const char *p = ops->str; *p; p++, n++)
        if (*p != '*' && *p != '/')
            return bs_setup_error(s, ops, "ops: '%c' is not '*' or '/'", *p);
    if (n == 0)
        return bs_setup_error(s, ops, "ops is empty: the product needs an input");
    if (n > MAX_INPUTS)
        return bs_setup_error(s, ops, "ops gives %d inputs; at most %d are supported",
                              n, MAX_INPUTS);
    if (bs_setup_ports(s, n, 1) < 0)
        return -1;
    for (int i = 0; i < n; i++)
        bs_setup_input_name(s, i, input_names[i]);
    return 0;
}

static int widths(bs_setup *s)
{
    int n = 0, wide = 0;
    for (const char *p = bs_setup_param(s, P_OPS)->str; *p; p++)
        n++;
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
            return bs_setup_error(s, NULL, "input %d is %d wide but the product is %d wide "
                                  "(inputs must be 1 wide or all the same)", i + 1, w, wide);
    }
    return 0;
}

static int init(bs_ctx *c)
{
    char *divide = calloc((size_t)c->n_in, sizeof *divide);
    if (!divide)
        return bs_block_error(c, "out of memory");
    for (int i = 0; i < c->n_in; i++)
        divide[i] = c->p[P_OPS].str[i] == '/';
    c->data = divide;
    return 0;
}

static void output(bs_ctx *c)
{
    const char *divide = c->data;
    double *y = c->y[0];
    int width = c->yw[0];
    for (int j = 0; j < width; j++)
        y[j] = 1.0;
    for (int i = 0; i < c->n_in; i++) {
        const double *u = c->u[i];
        int step = c->uw[i] == 1 ? 0 : 1;   /* 0: expand a scalar */
        if (divide[i])
            for (int j = 0; j < width; j++)
                y[j] /= u[j * step];
        else
            for (int j = 0; j < width; j++)
                y[j] *= u[j * step];
    }
}

static void release(bs_ctx *c)
{
    free(c->data);
    c->data = NULL;
}

const bs_block_type bs_product_block = {
    .name = "product",
    .summary = "multiply and divide inputs elementwise (ops \"*/\")",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .release = release,
};
