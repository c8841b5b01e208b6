/*
 * family_pid.c -- the PID controllers' common part (see family_pid.h).
 * pid_unclipped runs in the per-step path: arithmetic only.
 */
#include "family_pid.h"

int pid_check_limits(bs_setup *s)
{
    const bs_value *lim = bs_setup_param(s, PID_LIMITS);
    if (lim->n != 0 && (lim->n != 2 || !(lim->v[0] < lim->v[1])))
        return bs_setup_error(s, lim, "limits must be [lower, upper] with lower < upper");
    return 0;
}

int pid_feedthrough(bs_setup *s)
{
    return bs_setup_param(s, PID_P)->num != 0 || bs_setup_param(s, PID_D)->num != 0;
}

double pid_unclipped(const bs_ctx *c, const double *x)
{
    const bs_value *p = c->p;
    double e = p[PID_P].num != 0 || p[PID_D].num != 0 ? c->u[0][0] : 0.0;
    return p[PID_P].num * e + p[PID_I].num * x[PID_XI] +
           p[PID_D].num * p[PID_N].num * (e - x[PID_XF]);
}
