/*
 * integrator.c -- y = x, dx/dt = u, x(t0) = x0; optionally reset by a
 * zero crossing (a bouncing ball's velocity).
 *
 * One continuous state per element.  The width is the larger of len(x0)
 * and the input's width; a single x0 is expanded to every element.  The
 * output is the state, not the input, so there is no direct feedthrough:
 * this is what breaks a feedback loop for the scheduler.
 *
 * Reset.  With `reset` rising, falling or either, a second input `reset`
 * (1 wide: resets every element; or as wide as the state: element by
 * element) is a zero-crossing function: where it crosses zero in that
 * direction the engine stops exactly there and the state jumps to x0, or,
 * with reset_value: input, to a third input `value` read at that instant
 * (1 wide or as wide as the state).  Neither input reaches the output
 * directly, so `value` may be computed from the integrator's own output:
 * a ball's velocity v with reset falling on its height and value -e v
 * bounces with restitution e, and no algebraic loop.
 */
#include <string.h>

#include "blocksim/block.h"
#include "family_states.h"

enum { P_X0, P_RESET, P_RESET_VALUE };

static const bs_param_spec params[] = {
    {"x0", BS_P_VECTOR, "0", 0, "initial state: one number, or one per element"},
    {"reset", BS_P_STRING, "none", 0, "none, or rising, falling, either: reset where input "
     "'reset' crosses zero so", "none|rising|falling|either"},
    {"reset_value", BS_P_STRING, "x0", 0, "what a reset sets the state to: x0, or input "
     "(a third input 'value')", "x0|input"},
    {0}
};

enum { IN, RESET, VALUE };

/* +1 rising, -1 falling, 0 either; 2: no reset; -2: not a direction. */
static int reset_kind(const bs_value *v)
{
    static const char *const names[] = {"falling", "either", "rising"};
    if (strcmp(v->str, "none") == 0)
        return 2;
    for (int i = 0; i < 3; i++)
        if (strcmp(v->str, names[i]) == 0)
            return i - 1;
    return -2;
}

static int setup(bs_setup *s)
{
    const bs_value *reset = bs_setup_param(s, P_RESET);
    const bs_value *value = bs_setup_param(s, P_RESET_VALUE);
    int kind = reset_kind(reset);
    if (kind == -2)
        return bs_setup_error(s, reset, "reset must be none, rising, falling or either, not "
                              "'%s'", reset->str);
    int from_input = strcmp(value->str, "input") == 0;
    if (!from_input && strcmp(value->str, "x0") != 0)
        return bs_setup_error(s, value, "reset_value must be x0 or input, not '%s'",
                              value->str);
    if (from_input && kind == 2)
        return bs_setup_error(s, value, "reset_value: input needs a reset (rising, falling "
                              "or either)");
    int n = kind == 2 ? 1 : from_input ? 3 : 2;
    if (bs_setup_ports(s, n, 1) < 0)
        return -1;
    for (int p = 0; p < n; p++)
        bs_setup_feedthrough(s, p, 0);
    if (n > 1) {
        bs_setup_input_name(s, IN, "in");
        bs_setup_input_name(s, RESET, "reset");
    }
    if (n > 2)
        bs_setup_input_name(s, VALUE, "value");
    return 0;
}

static int widths(bs_setup *s)
{
    const bs_value *x0 = bs_setup_param(s, P_X0);
    int in = bs_input_width(s, 0);
    int width = in > x0->n ? in : x0->n;
    if (width > 0)
        bs_set_output_width(s, 0, width);
    if (!bs_setup_is_final(s))
        return 0;
    if (in != width)
        return bs_setup_error(s, x0, "x0 has %d elements but the input is %d wide",
                              x0->n, in);
    if (x0->n != 1 && x0->n != width)
        return bs_setup_error(s, x0, "x0 has %d elements; give 1 or %d", x0->n, width);
    for (int p = RESET; p < bs_setup_input_count(s); p++)
        if (bs_input_width(s, p) != 1 && bs_input_width(s, p) != width)
            return bs_setup_error(s, NULL, "input '%s' is %d wide; give 1 or %d",
                                  p == RESET ? "reset" : "value", bs_input_width(s, p), width);
    bs_setup_states(s, width);
    if (bs_setup_input_count(s) > 1) {
        int n = bs_input_width(s, RESET);
        bs_setup_zero_crossings(s, n);
        for (int i = 0; i < n; i++)
            bs_setup_zero_crossing_direction(s, i, reset_kind(bs_setup_param(s, P_RESET)));
    }
    return 0;
}

static int init(bs_ctx *c)
{
    states_initial(c->x, c->nx, &c->p[P_X0]);
    return 0;
}

/* Most integrators hold one state: copy it without the set-up of a loop
   the compiler vectorises (it runs on every right-hand-side evaluation). */
static void output(bs_ctx *c)
{
    double *y = c->y[0];
    if (c->nx == 1) {
        y[0] = c->x[0];
        return;
    }
    for (int i = 0; i < c->nx; i++)
        y[i] = c->x[i];
}

static void derivatives(bs_ctx *c)
{
    const double *u = c->u[0];
    if (c->nx == 1) {
        c->dx[0] = u[0];
        return;
    }
    for (int i = 0; i < c->nx; i++)
        c->dx[i] = u[i];
}

/* y_i = x_i, dx_i/dt = u_i (the reset input enters no derivative). */
static void dependencies(const bs_ctx *c, bs_deps *d)
{
    for (int i = 0; i < c->nx; i++) {
        bs_deps_output_state(d, 0, i, i, 1.0);
        bs_deps_derivative_input(d, i, 0, i, 1.0);
    }
}

static void zero_crossings(bs_ctx *c)
{
    for (int i = 0; i < c->nzc; i++)
        c->zc[i] = c->u[RESET][i];
}

static void crossing(bs_ctx *c, const int *direction)
{
    const bs_value *x0 = &c->p[P_X0];
    for (int j = 0; j < c->nzc; j++) {
        if (!direction[j])
            continue;
        int from = c->nzc == 1 ? 0 : j, to = c->nzc == 1 ? c->nx : j + 1;
        for (int i = from; i < to; i++)
            if (c->n_in > VALUE)
                c->x[i] = c->u[VALUE][c->uw[VALUE] == 1 ? 0 : i];
            else
                c->x[i] = x0->v[x0->n == 1 ? 0 : i];
    }
}

const bs_block_type bs_integrator_block = {
    .name = "integrator",
    .summary = "integrate the input: y = x, dx/dt = u, x(t0) = x0; optional reset on a "
               "zero crossing",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .derivatives = derivatives,
    .linear = 1,
    .dependencies = dependencies,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
};
