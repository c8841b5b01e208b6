/*
 * discrete_pid.c -- a PID controller sampled every T, parallel form, on a
 * scalar error e, by forward Euler:
 *
 *   v_k = P e_k + I xi_k + D N (e_k - xf_k),   y_k = v_k clipped to `limits`
 *   xi_(k+1) = xi_k + T e_k         (not while clamped, see below)
 *   xf_(k+1) = xf_k + T N (e_k - xf_k)
 *
 * the discretisation of P + I/s + D N s/(s + N) with s -> (z - 1)/T
 * (stable for N T < 2).  With limits, anti-windup by conditional
 * integration: xi holds while y_k is clipped and e_k would drive it
 * further.  Discrete states xi, xf; direct feedthrough unless P = D = 0.
 */
#include <math.h>

#include "blocksim/block.h"
#include "family_pid.h"

/* P, I, D, N, limits, x0 first, as family_pid.h wants them */
enum { P_P = PID_P, P_I = PID_I, P_D = PID_D, P_N = PID_N, P_LIMITS = PID_LIMITS, P_X0 = PID_X0,
       P_SAMPLE_TIME, P_OFFSET };

static const bs_param_spec params[] = {
    {"P", BS_P_NUMBER, "1", 0, "proportional gain"},
    {"I", BS_P_NUMBER, "0", 0, "integral gain"},
    {"D", BS_P_NUMBER, "0", 0, "derivative gain"},
    {"N", BS_P_NUMBER, "100", 0, "derivative filter bandwidth (rad/s, > 0, N T < 2)"},
    {"limits", BS_P_VECTOR, NULL, 0, "[lower, upper] output limits, with anti-windup; "
     "default none"},
    {"x0", BS_P_NUMBER, "0", 0, "initial integral xi"},
    {"sample_time", BS_P_NUMBER, NULL, 1, "seconds between hits (> 0)"},
    {"offset", BS_P_NUMBER, "0", 0, "hits at offset + k sample_time (0 <= offset < sample_time)"},
    {0}
};

enum { XI = PID_XI, XF = PID_XF };    /* the states */

static int setup(bs_setup *s)
{
    const bs_value *n = bs_setup_param(s, P_N);
    const bs_value *T = bs_setup_param(s, P_SAMPLE_TIME);
    if (bs_setup_sample_params(s, T, bs_setup_param(s, P_OFFSET)))
        return -1;
    if (!(n->num > 0 && n->num * T->num < 2))
        return bs_setup_error(s, n, "N must be positive with N sample_time < 2 (the filter's "
                              "forward Euler is unstable beyond), not %g", n->num);
    if (pid_check_limits(s) < 0 || bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, pid_feedthrough(s));
    bs_setup_discrete_states(s, 2);
    return 0;
}

static int widths(bs_setup *s)
{
    bs_set_output_width(s, 0, 1);
    if (bs_setup_is_final(s) && bs_input_width(s, 0) != 1)
        return bs_setup_error(s, NULL, "the input is %d wide; a discrete_pid takes a scalar "
                              "error", bs_input_width(s, 0));
    return 0;
}

static int init(bs_ctx *c)
{
    c->xd[XI] = c->p[P_X0].num;
    c->xd[XF] = 0;
    return 0;
}

static void output(bs_ctx *c)
{
    const bs_value *lim = &c->p[P_LIMITS];
    double v = pid_unclipped(c, c->xd);
    c->y[0][0] = lim->n && v > lim->v[1] ? lim->v[1] : lim->n && v < lim->v[0] ? lim->v[0] : v;
}

static void update(bs_ctx *c)
{
    const bs_value *lim = &c->p[P_LIMITS];
    double e = c->u[0][0], v = pid_unclipped(c, c->xd), T = c->p[P_SAMPLE_TIME].num;
    double push = c->p[P_I].num * e;   /* the integral term's way */
    int clamped = lim->n && ((v > lim->v[1] && push > 0) || (v < lim->v[0] && push < 0));
    if (!clamped)
        c->xd[XI] += T * e;
    c->xd[XF] += T * c->p[P_N].num * (e - c->xd[XF]);
}

const bs_block_type bs_discrete_pid_block = {
    .name = "discrete_pid",
    .summary = "PID sampled every sample_time (forward Euler), optional limits with "
               "anti-windup",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .update = update,
    .linear = 1,
};
