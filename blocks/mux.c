/*
 * mux.c -- y = [u1; u2; ...; uN], the inputs concatenated in port order.
 *
 * `inputs` ports in1..inN of any width; the output is as wide as all of
 * them together, which is known only once every input width is known.
 * Direct feedthrough; no state.
 */
#include <math.h>

#include "block.h"

enum { P_INPUTS };

static const bs_param_spec params[] = {
    {"inputs", BS_P_NUMBER, "2", 0, "number of input ports (in1..inN)"},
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
    const bs_value *inputs = bs_setup_param(s, P_INPUTS);
    double n = inputs->num;
    if (!(n >= 1 && n <= MAX_INPUTS) || n != floor(n))
        return bs_setup_error(s, inputs, "inputs must be a whole number from 1 to %d, not %g",
                              MAX_INPUTS, n);
    if (bs_setup_ports(s, (int)n, 1) < 0)
        return -1;
    for (int i = 0; i < (int)n; i++)
        bs_setup_input_name(s, i, input_names[i]);
    return 0;
}

static int widths(bs_setup *s)
{
    int n = (int)bs_setup_param(s, P_INPUTS)->num, total = 0;
    for (int i = 0; i < n; i++) {
        int w = bs_input_width(s, i);
        if (w == 0)
            return 0;   /* not known yet: wait */
        total += w;
    }
    bs_set_output_width(s, 0, total);
    return 0;
}

static void output(bs_ctx *c)
{
    double *y = c->y[0];
    for (int i = 0; i < c->n_in; i++) {
        const double *u = c->u[i];
        for (int k = 0; k < c->uw[i]; k++)
            *y++ = u[k];
    }
}

const bs_block_type bs_mux_block = {
    .name = "mux",
    .summary = "concatenate inputs into one vector: y = [u1; u2; ...]",
    .params = params,
    .setup = setup,
    .widths = widths,
    .output = output,
    .linear = 1,
};
