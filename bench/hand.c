/*
 * hand.c -- the benchmark's hand-written models (hand.h).
 *
 * The right-hand sides repeat the diagrams' arithmetic in the same order
 * as the blocks do it (a sum adds its inputs in port order from 0.0, a
 * gain multiplies by the value its expression evaluated to), so CVODE sees
 * bit-identical numbers on both sides.  The chain's Jacobian is written
 * out as an expert would for CVODE's band solver; its entries are the sums
 * the engine's chain rule forms (-c + -c for the two dampers on a mass,
 * each a partial times +-1), so they too are the same doubles.
 *
 * The hybrid models add the blocks' zero-crossing functions, computed as
 * the blocks compute them (an integrator's reset input; a saturation's
 * u - upper and u - lower), and at a root do what the blocks' crossing()
 * does: the ball's velocity reset to -e v, the saturation's mode switched
 * by the direction of the crossing.
 */
#include <math.h>
#include <string.h>

#include <sunmatrix/sunmatrix_band.h>

#include "hand.h"


suspension suspension_make(void)
{
    const double m = 2000, J = 2500, k1 = 30000, k2 = 30000, c1 = 3000, c2 = 3000, l1 = 1,
                 l2 = 1.5, A = 0.01, V = 50 / 3.6, lambda = 5;
    suspension s = {
        .inv_m = 1 / m, .inv_J = 1 / J,
        .A = A, .w = 2 * PI * V / lambda,
        .k1 = k1, .k2 = k2, .c1 = c1, .c2 = c2,
        .f_damping = c1 + c2, .f_damping_pitch = l2 * c2 - l1 * c1,
        .f_stiffness = k1 + k2, .f_stiffness_pitch = l2 * k2 - l1 * k1,
        /* the YAML's l1^2 is pow(l1, 2): exact, as l1 * l1, for 1 and 1.5 */
        .m_damping = l1 * l1 * c1 + l2 * l2 * c2,
        .m_stiffness = l1 * l1 * k1 + l2 * l2 * k2,
        .m_road_front = l1 * k1, .m_road_rear = l2 * k2,
        .m_road_front_rate = l1 * c1, .m_road_rear_rate = l2 * c2,
    };
    s.Aw = s.A * s.w;
    return s;
}

/* State [x', x, theta', theta].  The sine block computes
   bias + amplitude sin(frequency t + phase); adding a bias of 0 (or road_front's
   phase of 0) changes at most the sign of a zero, so those are left out. */
int suspension_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    const suspension *s = user;
    const double *q = N_VGetArrayPointer(y);
    double *dq = N_VGetArrayPointer(ydot);
    double x_rate = q[0], x = q[1], theta_rate = q[2], theta = q[3];
    double y1 = s->A * sin(s->w * t);
    double y2 = s->A * sin(s->w * t + -PI);
    double y1_rate = s->Aw * sin(s->w * t + PI / 2);
    double y2_rate = s->Aw * sin(s->w * t + -PI / 2);
    double forces = -(s->f_damping * x_rate) - s->f_damping_pitch * theta_rate
                    - s->f_stiffness * x - s->f_stiffness_pitch * theta
                    + s->k1 * y1 + s->k2 * y2 + s->c1 * y1_rate + s->c2 * y2_rate;
    /* m_damping_bounce and m_stiffness_bounce of the YAML have the same
       expressions as f_damping_pitch and f_stiffness_pitch */
    double moments = -(s->f_damping_pitch * x_rate) - s->m_damping * theta_rate
                     - s->f_stiffness_pitch * x - s->m_stiffness * theta
                     - s->m_road_front * y1 + s->m_road_rear * y2
                     - s->m_road_front_rate * y1_rate + s->m_road_rear_rate * y2_rate;
    dq[0] = s->inv_m * forces;
    dq[1] = x_rate;
    dq[2] = s->inv_J * moments;
    dq[3] = theta_rate;
    return 0;
}


int chain_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    const chain *ch = user;
    const double *q = N_VGetArrayPointer(y);
    double *dq = N_VGetArrayPointer(ydot);
    const double k = ch->k, c = ch->c, inv_m = ch->inv_m;
    long n = ch->n;
    double force = ch->F0 * sin(ch->w * t);  /* bias and phase 0: see above */
    double spring = k * q[1], damper = c * q[0]; /* to the wall: k x1, c v1 */
    for (long i = 0; i < n; i++) {
        double v = q[2 * i], x = q[2 * i + 1];
        double forces = -spring - damper;
        if (i + 1 < n) {
            double spring_next = k * (q[2 * i + 3] - x);
            double damper_next = c * (q[2 * i + 2] - v);
            forces = forces + spring_next + damper_next;
            spring = spring_next;
            damper = damper_next;
        }
        if (i == 0)
            forces = forces + force;
        dq[2 * i] = inv_m * forces;
        dq[2 * i + 1] = v;
    }
    return 0;
}

/* Rows v_i (2i) and x_i (2i + 1); columns likewise.  CVODE zeroed J. */
int chain_band_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user,
                        N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    const chain *ch = user;
    const double k = ch->k, c = ch->c, inv_m = ch->inv_m;
    long n = ch->n;
    for (long i = 0; i < n; i++) {
        long v = 2 * i, x = 2 * i + 1;
        int last = i + 1 == n;
        if (i > 0) {
            SM_ELEMENT_B(J, v, v - 2) = inv_m * c;  /* the damper and spring behind */
            SM_ELEMENT_B(J, v, v - 1) = inv_m * k;
        }
        SM_ELEMENT_B(J, v, v) = inv_m * (last ? -c : -c + -c);
        SM_ELEMENT_B(J, v, x) = inv_m * (last ? -k : -k + -k);
        if (!last) {
            SM_ELEMENT_B(J, v, v + 2) = inv_m * c;  /* and ahead */
            SM_ELEMENT_B(J, v, v + 3) = inv_m * k;
        }
        SM_ELEMENT_B(J, x, v) = 1.0;
    }
    return 0;
}

/* ---- The bouncing ball ------------------------------------------------------- */

int ball_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    const ball *b = user;
    const double *q = N_VGetArrayPointer(y);
    double *dq = N_VGetArrayPointer(ydot);
    dq[0] = b->g;
    dq[1] = q[0];
    return 0;
}

int ball_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user)
{
    g[0] = N_VGetArrayPointer(y)[1];   /* the reset input: the height */
    return 0;
}

int ball_root(void *user, double t, double *y, const int *found)
{
    const ball *b = user;
    y[0] = -b->e * y[0];               /* the gain -restitution times v */
    return 1;
}

/* ---- The saturated oscillator --------------------------------------------------- */

int saturated_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    const saturated *s = user;
    const double *q = N_VGetArrayPointer(y);
    double *dq = N_VGetArrayPointer(ydot);
    double u = s->F * sin(s->w * t);   /* bias and phase 0: see above */
    double f = s->mode > 0 ? 1.0 : s->mode < 0 ? -1.0 : u;
    double forces = f - s->k * q[1] - s->c * q[0];
    dq[0] = s->inv_m * forces;
    dq[1] = q[0];
    return 0;
}

int saturated_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user)
{
    const saturated *s = user;
    double u = s->F * sin(s->w * t);
    g[0] = u - 1.0;
    g[1] = u - -1.0;
    return 0;
}

void saturated_start(void *user)
{
    ((saturated *)user)->mode = 0;     /* inside: the force starts at 0 */
}

/* As blocks/saturation.c's crossing(): rising through upper is above,
   falling back through it inside; falling through lower below, rising
   back through it inside. */
int saturated_root(void *user, double t, double *y, const int *found)
{
    saturated *s = user;
    int before = s->mode;
    if (found[0])
        s->mode = found[0] > 0 ? 1 : 0;
    if (found[1])
        s->mode = found[1] < 0 ? -1 : 0;
    return s->mode != before;
}

/* ---- The quarter car ------------------------------------------------------------- */

/* The road fcn "t > t_bump && t < t_bump + L/V ? h*sin(pi*V*(t - t_bump)/L) : 0"
   with its modes held, as its program computes it (the product left to
   right from pi; the bump's end folded when the model loads). */
static double quarter_road(const quarter_car *q, double t)
{
    return q->mode[QC_ON_BUMP] && q->mode[QC_BEFORE_END]
               ? q->h * sin(PI * q->V * (t - q->t_bump) / q->L) : 0;
}

/* The tyre's max(0, kt*(zr - zu) + (ms + mu)*g): the argument. */
static double quarter_tyre_argument(const quarter_car *q, double t, const double *x)
{
    return q->kt * (quarter_road(q, t) - x[3]) + q->preload;
}

/* State [vs, zs, vu, zu], the integrators in the file's order. */
int quarter_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
    const quarter_car *q = user;
    const double *x = N_VGetArrayPointer(y);
    double *dx = N_VGetArrayPointer(ydot);
    double tyre = q->mode[QC_CONTACT] ? quarter_tyre_argument(q, t, x) : 0.0;
    double compression = 0.0 + x[3] - x[1], rate = 0.0 + x[2] - x[0];
    double spring_damper = q->ks * compression + q->cs * rate;
    int stop = q->mode[QC_STOP];
    double travel = stop > 0 ? compression - q->gap
                    : stop < 0 ? compression - -q->rebound_gap : 0.0;
    double body_force = 0.0 + spring_damper + q->kb * travel;
    dx[0] = q->inv_ms * body_force;
    dx[1] = x[0];
    dx[2] = (tyre - body_force - q->preload) / q->mu;
    dx[3] = x[2];
    return 0;
}

/* The road's two (the second 1 until the first condition holds), the
   tyre's 0 - argument, the dead zone's u - end and u - start. */
int quarter_roots(sunrealtype t, N_Vector y, sunrealtype *g, void *user)
{
    const quarter_car *q = user;
    const double *x = N_VGetArrayPointer(y);
    double compression = 0.0 + x[3] - x[1];
    g[0] = t - q->t_bump;
    g[1] = q->mode[QC_ON_BUMP] ? t - q->bump_end : 1.0;
    g[2] = 0 - quarter_tyre_argument(q, t, x);
    g[3] = compression - q->gap;
    g[4] = compression - -q->rebound_gap;
    return 0;
}

void quarter_start(void *user)
{
    quarter_car *q = user;
    q->mode[QC_ON_BUMP] = 0, q->mode[QC_BEFORE_END] = 1;
    q->mode[QC_CONTACT] = 1, q->mode[QC_STOP] = 0;
}

/* At a root: the modes the crossings' directions say (as the blocks'
   crossing()), then settled from the values until none changes, a tie
   keeping the mode (as their set_mode()). */
int quarter_root(void *user, double t, double *y, const int *found)
{
    quarter_car *q = user;
    int *mode = q->mode, before[QC_MODES];
    memcpy(before, mode, sizeof before);
    if (found[0])
        mode[QC_ON_BUMP] = found[0] > 0;
    if (found[1])
        mode[QC_BEFORE_END] = found[1] < 0;
    if (found[2])
        mode[QC_CONTACT] = found[2] < 0;
    if (found[3])
        mode[QC_STOP] = found[3] > 0 ? 1 : 0;
    if (found[4])
        mode[QC_STOP] = found[4] < 0 ? -1 : 0;
    for (int changed = 1; changed;) {
        int was[QC_MODES];
        memcpy(was, mode, sizeof was);
        double g0 = t - q->t_bump, g1 = t - q->bump_end;
        mode[QC_ON_BUMP] = g0 > 0 ? 1 : g0 < 0 ? 0 : mode[QC_ON_BUMP];
        if (mode[QC_ON_BUMP])
            mode[QC_BEFORE_END] = g1 < 0 ? 1 : g1 > 0 ? 0 : mode[QC_BEFORE_END];
        double g2 = 0 - (q->kt * (quarter_road(q, t) - y[3]) + q->preload);
        mode[QC_CONTACT] = g2 < 0 ? 1 : g2 > 0 ? 0 : mode[QC_CONTACT];
        double compression = 0.0 + y[3] - y[1], lo = -q->rebound_gap, hi = q->gap;
        int m = mode[QC_STOP];
        if (compression > hi)
            m = 1;
        else if (compression < lo)
            m = -1;
        else if (compression < hi && compression > lo)
            m = 0;
        else if ((m > 0 && compression < hi) || (m < 0 && compression > lo))
            m = 0;
        mode[QC_STOP] = m;
        changed = memcmp(was, mode, sizeof was) != 0;
    }
    return memcmp(before, mode, sizeof before) != 0;
}
