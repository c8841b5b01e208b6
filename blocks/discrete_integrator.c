/*
 * discrete_integrator.c -- the integral of u sampled every T seconds,
 * by forward Euler, backward Euler or the trapezoidal rule; elementwise.
 *
 * With the state x (x_0 = x0) and K the gain:
 *   forward_euler   y_k = x_k                 x_(k+1) = x_k + K T u_k
 *   backward_euler  y_k = x_k + K T u_k       x_(k+1) = y_k
 *   trapezoidal     y_k = x_k + K T/2 u_k     x_(k+1) = y_k + K T/2 u_k
 * so y_k = y_(k-1) + K T u_(k-1), + K T u_k, + K T (u_k + u_(k-1))/2.
 * Forward Euler has no direct feedthrough (it may close a loop on its
 * own); the other two do.
 */
#include <string.h>

#include "blocksim/block.h"
#include "family_states.h"

enum { P_SAMPLE_TIME, P_OFFSET, P_METHOD, P_GAIN, P_X0 };

static const bs_param_spec params[] = {
    {"sample_time", BS_P_NUMBER, NULL, 1, "seconds between hits (> 0)"},
    {"offset", BS_P_NUMBER, "0", 0, "hits at offset + k sample_time (0 <= offset < sample_time)"},
    {"method", BS_P_STRING, "forward_euler", 0, "forward_euler, backward_euler or trapezoidal",
     "forward_euler|backward_euler|trapezoidal"},
    {"gain", BS_P_NUMBER, "1", 0, "K: y integrates K u"},
    {"x0", BS_P_VECTOR, "0", 0, "initial state: one number, or one per element"},
    {0}
};

static const char *const methods[] = {"forward_euler", "backward_euler", "trapezoidal"};

/* The weight of u_k in y_k: 0, 1 or 1/2 (times K T). */
static double now_weight(const bs_value *method)
{
    for (int i = 0; i < 3; i++)
        if (strcmp(method->str, methods[i]) == 0)
            return i == 0 ? 0.0 : i == 1 ? 1.0 : 0.5;
    return -1;
}

static int setup(bs_setup *s)
{
    const bs_value *method = bs_setup_param(s, P_METHOD);
    if (now_weight(method) < 0)
        return bs_setup_error(s, method, "method must be forward_euler, backward_euler or "
                              "trapezoidal, not '%s'", method->str);
    if (bs_setup_sample_params(s, bs_setup_param(s, P_SAMPLE_TIME),
                               bs_setup_param(s, P_OFFSET)) ||
        bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, now_weight(method) > 0);
    return 0;
}

static int widths(bs_setup *s)
{
    return states_widths(s, bs_setup_param(s, P_X0), params[P_X0].name, bs_setup_discrete_states);
}

static int init(bs_ctx *c)
{
    states_start_discrete(c, &c->p[P_X0]);
    return 0;
}

static void output(bs_ctx *c)
{
    double w = now_weight(&c->p[P_METHOD]) * c->p[P_GAIN].num * c->p[P_SAMPLE_TIME].num;
    for (int i = 0; i < c->nxd; i++)
        c->y[0][i] = w == 0.0 ? c->xd[i] : c->xd[i] + w * c->u[0][i];
}

static void update(bs_ctx *c)
{
    double kt = c->p[P_GAIN].num * c->p[P_SAMPLE_TIME].num;
    double w = now_weight(&c->p[P_METHOD]);
    for (int i = 0; i < c->nxd; i++)
        c->xd[i] = w == 0.5 ? c->y[0][i] + 0.5 * kt * c->u[0][i]
                   : w == 1.0 ? c->y[0][i] : c->xd[i] + kt * c->u[0][i];
}

const bs_block_type bs_discrete_integrator_block = {
    .name = "discrete_integrator",
    .summary = "discrete-time integral of the input (forward/backward Euler, trapezoidal)",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .update = update,
    .linear = 1,
};
