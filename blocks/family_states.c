/*
 * family_states.c -- widths and initial values of the elementwise blocks
 * with one state per element (see family_states.h).  Setup and init
 * only: nothing here runs per step.
 */
#include "family_states.h"

int states_widths(bs_setup *s, const bs_value *x0, const char *name,
                  void (*declare)(bs_setup *s, int n))
{
    int in = bs_input_width(s, 0), width = in > x0->n ? in : x0->n;
    if (width > 0)
        bs_set_output_width(s, 0, width);
    if (!bs_setup_is_final(s))
        return 0;
    if (in != width || (x0->n != 1 && x0->n != width))
        return bs_setup_error(s, x0, "%s has %d elements but the input is %d wide", name,
                              x0->n, in);
    if (declare)
        declare(s, width);
    return 0;
}

void states_initial(double *x, int n, const bs_value *x0)
{
    for (int i = 0; i < n; i++)
        x[i] = x0->v[x0->n == 1 ? 0 : i];
}

void states_start_discrete(bs_ctx *c, const bs_value *x0)
{
    states_initial(c->xd, c->nxd, x0);
    states_initial(c->y[0], c->nxd, x0);
}
