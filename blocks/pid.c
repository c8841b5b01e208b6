/*
 * pid.c -- a PID controller in parallel form on a scalar error e:
 *
 *   u = P e + I xi + D N (e - xf),   xi' = e,   xf' = N (e - xf)
 *
 * i.e. P + I/s + D N s/(s + N): the derivative through a first-order
 * filter of bandwidth N rad/s.  States: xi (the integral), xf (the
 * filtered error).  With `limits` [lower, upper] the output is clipped
 * and the integral is clamped (anti-windup by conditional integration):
 * while the output sits at a limit and e would drive it further, xi
 * stops.  Then the block has modes -- the region of the unclipped output
 * (-1, 0, +1) and the sign of e -- and zero-crossing functions
 * v - upper, v - lower and, while at a limit, e (v the unclipped output),
 * so the corners and the start and end of the clamping are events (the
 * region follows family_modes.h's limit rule); without limits it is a
 * linear block with none.  Direct feedthrough unless P = D = 0.
 */
#include <math.h>

#include "blocksim/block.h"
#include "family_modes.h"
#include "family_pid.h"

/* P, I, D, N, limits, x0, as family_pid.h wants them */
enum { P_P = PID_P, P_I = PID_I, P_D = PID_D, P_N = PID_N, P_LIMITS = PID_LIMITS,
       P_X0 = PID_X0 };

static const bs_param_spec params[] = {
    {"P", BS_P_NUMBER, "1", 0, "proportional gain"},
    {"I", BS_P_NUMBER, "0", 0, "integral gain"},
    {"D", BS_P_NUMBER, "0", 0, "derivative gain"},
    {"N", BS_P_NUMBER, "100", 0, "derivative filter bandwidth (rad/s, > 0)"},
    {"limits", BS_P_VECTOR, NULL, 0, "[lower, upper] output limits, with anti-windup; "
     "default none"},
    {"x0", BS_P_NUMBER, "0", 0, "initial integral xi"},
    {0}
};

enum { REGION, ERROR_SIGN };          /* the modes */
enum { XI = PID_XI, XF = PID_XF };    /* the states */

static int setup(bs_setup *s)
{
    const bs_value *n = bs_setup_param(s, P_N);
    if (!(n->num > 0 && isfinite(n->num)))
        return bs_setup_error(s, n, "N must be a positive bandwidth (rad/s), not %g", n->num);
    if (pid_check_limits(s) < 0 || bs_setup_ports(s, 1, 1) < 0)
        return -1;
    bs_setup_feedthrough(s, 0, pid_feedthrough(s));
    return 0;
}

static int widths(bs_setup *s)
{
    bs_set_output_width(s, 0, 1);
    if (!bs_setup_is_final(s))
        return 0;
    if (bs_input_width(s, 0) != 1)
        return bs_setup_error(s, NULL, "the input is %d wide; a pid takes a scalar error",
                              bs_input_width(s, 0));
    bs_setup_states(s, 2);
    if (bs_setup_param(s, P_LIMITS)->n) {
        bs_setup_modes(s, 2);
        bs_setup_zero_crossings(s, 3);
    }
    return 0;
}

static int init(bs_ctx *c)
{
    c->x[XI] = c->p[P_X0].num;
    c->x[XF] = 0;
    if (c->nmode)
        c->mode[ERROR_SIGN] = 1;
    return 0;
}

static void output(bs_ctx *c)
{
    const bs_value *lim = &c->p[P_LIMITS];
    int region = c->nmode ? c->mode[REGION] : 0;
    c->y[0][0] = region > 0 ? lim->v[1] : region < 0 ? lim->v[0] : pid_unclipped(c, c->x);
}

static void derivatives(bs_ctx *c)
{
    double e = c->u[0][0];
    /* clamped: at a limit, and the integral term pushing further into it */
    int push = c->p[P_I].num > 0 ? 1 : c->p[P_I].num < 0 ? -1 : 0;
    int clamped = c->nmode && c->mode[REGION] != 0 && c->mode[REGION] == push * c->mode[ERROR_SIGN];
    c->dx[XI] = clamped ? 0.0 : e;
    c->dx[XF] = c->p[P_N].num * (e - c->x[XF]);
}

static void zero_crossings(bs_ctx *c)
{
    double v = pid_unclipped(c, c->x);
    c->zc[0] = v - c->p[P_LIMITS].v[1];
    c->zc[1] = v - c->p[P_LIMITS].v[0];
    c->zc[2] = c->mode[REGION] ? c->u[0][0] : 1.0; /* e matters only at a limit */
}

static void crossing(bs_ctx *c, const int *dir)
{
    c->mode[REGION] = modes_limit_cross(c->mode[REGION], dir[0], dir[1]);
    if (dir[2])
        c->mode[ERROR_SIGN] = dir[2];
}

static int set_mode(bs_ctx *c)
{
    if (!c->nmode)                    /* no limits: nothing switches */
        return 0;
    const bs_value *lim = &c->p[P_LIMITS];
    double v = pid_unclipped(c, c->x), e = c->u[0][0];
    int region = modes_limit_region(v, lim->v[0], lim->v[1], c->mode[REGION]);
    int sign = e > 0 ? 1 : e < 0 ? -1 : c->mode[ERROR_SIGN];
    int changed = region != c->mode[REGION] || sign != c->mode[ERROR_SIGN];
    c->mode[REGION] = region;
    c->mode[ERROR_SIGN] = sign;
    return changed;
}

const bs_block_type bs_pid_block = {
    .name = "pid",
    .summary = "PID, parallel form P + I/s + D N s/(s + N); optional output limits with "
               "anti-windup",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .derivatives = derivatives,
    .linear = 1,
    .zero_crossings = zero_crossings,
    .crossing = crossing,
    .set_mode = set_mode,
};
