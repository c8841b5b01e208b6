/*
 * test_fcn.c -- the fcn block against closed forms and against a second
 * method written here.
 *
 * Values: tests/models/fcn_values.yaml at every output time against the
 * formulas in its header (1e-12).  Events: tests/models/fcn_events.yaml,
 * each switch of an expression integrated over [0, 10 pi] against its
 * closed-form integral (1e-9, at rtol 1e-13 as test_hybrid's |sin t|),
 * with the located kinks at k pi (1e-9) and noevent(...) locating none.
 * The student models (models/quarter_car.yaml, active_suspension.yaml,
 * swaps/asymmetric_damper.yaml) against a second method each: RK4 with
 * its own location of the switches, or the passive car's closed form.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test.h"
#include "util.h"

#define PI 3.14159265358979323846

/* ---- Values ---------------------------------------------------------------- */

void test_fcn_values(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/fcn_values.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    CHECK(tb && bs_table_columns(tb) == 6 && bs_table_rows(tb) == 9);
    for (int i = 0; tb && i <= 8; i++) {
        double t = 0.25 * i, s = sin(2 * t);
        CHECK_CLOSE(TABLE_AT(r, "sc", "f[1]", t), 3 * s * s + sin(t), 0, 1e-12);
        CHECK_CLOSE(TABLE_AT(r, "sc", "f[2]", t), -2 * s + t, 0, 1e-12);
        CHECK_CLOSE(TABLE_AT(r, "sc", "f[3]", t), 4.5 + s, 0, 1e-12);
        CHECK_CLOSE(TABLE_AT(r, "sc", "f[4]", t), -6 + s, 0, 1e-12);
        CHECK_CLOSE(TABLE_AT(r, "sc", "g", t), 3 * t, 0, 1e-12);
    }
    CHECK(r && bs_results_event_count(r) == 0);   /* a smooth expression: no switch */
    bs_results_free(r);
    /* a parameter given on the command line is a constant of the program */
    const char *k5[] = {"k=5", NULL};
    r = bs_test_run_memory("tests/models/fcn_values.yaml", k5, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(TABLE_AT(r, "sc", "f[1]", 1.0), 5 * pow(sin(2.0), 2) + sin(1.0), 0, 1e-12);
    CHECK_CLOSE(TABLE_AT(r, "sc", "g", 2.0), 10, 0, 1e-12);
    bs_results_free(r);
}

/* ---- Events ---------------------------------------------------------------- */

void test_fcn_events(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/fcn_events.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    double T = 10 * PI;
    CHECK_CLOSE(RESULT(r, "sc", "ia", "final"), 20, 0, 1e-9);
    CHECK_CLOSE(RESULT(r, "sc", "im", "final"), 10, 0, 1e-9);
    CHECK_CLOSE(RESULT(r, "sc", "ic", "final"), 20, 0, 1e-9);
    CHECK_CLOSE(RESULT(r, "sc", "if", "final"), 30 * 31 / 2 + 31 * (T - 31), 0, 1e-9);
    CHECK_CLOSE(RESULT(r, "sc", "iq", "final"), 20, 0, 1e-6);
    /* every kink of abs, max and the condition at k pi, alternating */
    const char *kinked[] = {"a", "m", "c"};
    for (int b = 0; b < 3; b++) {
        CHECK(bs_test_event_count(r, kinked[b], -2, 0) == 9);
        for (int k = 1; k <= 9; k++)
            CHECK_CLOSE(bs_test_event_time(r, kinked[b], 0, 0, k - 1), k * PI, 0, 1e-9);
    }
    /* abs(sin t) falls through 0 at odd k pi; max(0, u): 0 - u rises there */
    CHECK(bs_test_event_count(r, "a", 0, -1) == 5);
    CHECK(bs_test_event_count(r, "m", 0, 1) == 5);
    /* the staircase: each step up the upper function x - (L + 1) rising */
    CHECK(bs_test_event_count(r, "f", -2, 0) == 31);
    CHECK(bs_test_event_count(r, "f", 1, 1) == 31);
    for (int k = 1; k <= 31; k++)
        CHECK_CLOSE(bs_test_event_time(r, "f", 1, 1, k - 1), k, 0, 1e-9);
    CHECK(bs_test_event_count(r, "q", -2, 0) == 0);
    bs_results_free(r);
}

/* ---- The quarter car: lift-off against a second method ---------------------------
 *
 * models/quarter_car.yaml integrated here by the classical Runge-Kutta
 * method at a fixed step of 1e-5 s (the fastest mode, the wheel on tyre,
 * spring and bump stop, is ~100 rad/s: h omega = 1e-3, an error ~1e-12
 * over the run), with its own location of every switch: the right-hand
 * side is evaluated with the modes held (on the bump or not, the tyre in
 * contact or not, the bump stop open, closed in compression or in
 * rebound), and where a step ends with a switching function on the wrong
 * side for its mode the step is cut by bisection (one RK4 step of theta h
 * from its start each time) to the earliest such instant, to 1e-15 s,
 * and that mode flips.  The engine's event times (the bump stop closing
 * and opening, the lift-off and the touchdown) must agree within 1e-8 s. */

struct quarter_car {
    double ms, mu, ks, cs, kt, kb, gap, rgap, g, h, L, V, t0;
    int road, contact, stop;      /* the modes: before/on/past the bump 0/1/2,
                                     contact 0/1, the stop -1/0/+1            */
};

enum { QC_ROAD_START, QC_ROAD_END, QC_TYRE, QC_STOP_BUMP, QC_STOP_REBOUND, QC_N };

static double qc_road(const struct quarter_car *q, double t)
{
    return q->road == 1 ? q->h * sin(PI * q->V * (t - q->t0) / q->L) : 0;
}

/* x = (zs, zs', zu, zu') */
static void qc_rhs(const struct quarter_car *q, double t, const double *x, double *dx)
{
    double s = x[2] - x[0], fs = q->ks * s + q->cs * (x[3] - x[1]);
    double fb = q->stop > 0 ? q->kb * (s - q->gap) : q->stop < 0 ? q->kb * (s + q->rgap) : 0;
    double ft = q->contact ? q->kt * (qc_road(q, t) - x[2]) + (q->ms + q->mu) * q->g : 0;
    dx[0] = x[1];
    dx[1] = (fs + fb) / q->ms;
    dx[2] = x[3];
    dx[3] = (ft - fs - fb - (q->ms + q->mu) * q->g) / q->mu;
}

/* Switching function i, and whether its sign is the one the modes say. */
static double qc_switch(const struct quarter_car *q, int i, double t, const double *x)
{
    double s = x[2] - x[0];
    switch (i) {
    case QC_ROAD_START: return t - q->t0;
    case QC_ROAD_END: return t - (q->t0 + q->L / q->V);
    case QC_TYRE: return q->kt * (qc_road(q, t) - x[2]) + (q->ms + q->mu) * q->g;
    case QC_STOP_BUMP: return s - q->gap;
    default: return s + q->rgap;
    }
}

static int qc_agrees(const struct quarter_car *q, int i, double gi)
{
    switch (i) {
    case QC_ROAD_START: return (gi > 0) == (q->road > 0);
    case QC_ROAD_END: return (gi > 0) == (q->road > 1);
    case QC_TYRE: return (gi > 0) == q->contact;
    case QC_STOP_BUMP: return (gi > 0) == (q->stop > 0);
    default: return (gi < 0) == (q->stop < 0);
    }
}

static void qc_step(const struct quarter_car *q, double t, const double *x, double h, double *out)
{
    double k1[4], k2[4], k3[4], k4[4], y[4];
    qc_rhs(q, t, x, k1);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h / 2 * k1[i];
    qc_rhs(q, t + h / 2, y, k2);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h / 2 * k2[i];
    qc_rhs(q, t + h / 2, y, k3);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h * k3[i];
    qc_rhs(q, t + h, y, k4);
    for (int i = 0; i < 4; i++) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* Integrate from rest to t_end; the times of the switches into when[],
   their functions into which[] (at most n); returns how many. */
static int qc_integrate(struct quarter_car *q, double t_end, double *when, int *which, int n)
{
    double x[4] = {0, 0, 0, 0}, t = 0, h = 1e-5, next[4];
    int found = 0;
    q->road = 0, q->contact = 1, q->stop = 0;
    while (t < t_end - 1e-12) {
        double step = fmin(h, t_end - t);
        qc_step(q, t, x, step, next);
        int first = -1;
        double lo_first = 1;
        for (int i = 0; i < QC_N; i++) {
            if (qc_agrees(q, i, qc_switch(q, i, t + step, next)))
                continue;
            double lo = 0, hi = 1, y[4];     /* agrees at lo, not at hi */
            while ((hi - lo) * step > 1e-15) {
                double mid = (lo + hi) / 2;
                qc_step(q, t, x, mid * step, y);
                if (qc_agrees(q, i, qc_switch(q, i, t + mid * step, y)))
                    lo = mid;
                else
                    hi = mid;
            }
            if (first < 0 || hi < lo_first)
                first = i, lo_first = hi;
        }
        if (first < 0) {
            memcpy(x, next, sizeof x);
            t += step;
            continue;
        }
        qc_step(q, t, x, lo_first * step, next);
        memcpy(x, next, sizeof x);
        t += lo_first * step;
        if (found < n)
            when[found] = t, which[found] = first;
        found++;
        switch (first) {
        case QC_ROAD_START: q->road = 1; break;
        case QC_ROAD_END: q->road = 2; break;
        case QC_TYRE: q->contact = !q->contact; break;
        case QC_STOP_BUMP: q->stop = q->stop > 0 ? 0 : 1; break;
        default: q->stop = q->stop < 0 ? 0 : -1; break;
        }
    }
    return found;
}

void test_fcn_quarter_car(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("models/quarter_car.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    struct quarter_car q = {.ms = 400, .mu = 40, .ks = 20000, .cs = 1500, .kt = 2e5,
                            .kb = 2e5, .gap = 0.05, .rgap = 0.08, .g = 9.81, .h = 0.08,
                            .L = 0.5, .V = 10, .t0 = 0.2};
    double when[16];
    int which[16];
    int n = qc_integrate(&q, 0.3, when, which, 16);
    /* road start 0.2, bump stop closes, lift-off, road end 0.25, the stop
       opens, touchdown -- as the engine logs them */
    static const int want[] = {QC_ROAD_START, QC_STOP_BUMP, QC_TYRE, QC_ROAD_END, QC_STOP_BUMP,
                               QC_TYRE};
    CHECK(n == 6);
    for (int k = 0; k < n && k < 6; k++)
        CHECK(which[k] == want[k]);
    if (n >= 6) {
        printf("    lift-off at %.15g s, touchdown at %.15g s (second method)\n", when[2],
               when[5]);
        CHECK_CLOSE(bs_test_event_time(r, "stop_travel", 0, 1, 0), when[1], 0, 1e-8);
        CHECK_CLOSE(bs_test_event_time(r, "tyre", 0, 1, 0), when[2], 0, 1e-8);
        CHECK_CLOSE(bs_test_event_time(r, "stop_travel", 0, -1, 0), when[4], 0, 1e-8);
        CHECK_CLOSE(bs_test_event_time(r, "tyre", 0, -1, 0), when[5], 0, 1e-8);
        CHECK_CLOSE(bs_test_event_time(r, "road", 0, 0, 0), 0.2, 0, 1e-12);
        CHECK_CLOSE(bs_test_event_time(r, "road", 1, 0, 0), 0.25, 0, 1e-12);
    }
    /* airborne: no tyre force between lift-off and touchdown */
    CHECK(TABLE_AT(r, "forces", "tyre_force [kN]", 0.26) == 0);
    CHECK(RESULT(r, "forces", "tyre_force [kN]", "min") == 0);
    CHECK(RESULT(r, "forces", "stop_force [kN]", "max") > 0);
    bs_results_free(r);
}

/* ---- The asymmetric damper swap against a second method ---------------------------
 *
 * models/suspension.yaml --with models/swaps/asymmetric_damper.yaml to
 * 10 s: Figure 11's car with each damper c_comp u in compression (u > 0)
 * and c_reb u in rebound.  Integrated here by RK4 at 1e-4 s (the road's
 * 17.45 rad/s: h w = 1.7e-3) with each stretch rate's reversal located
 * by bisection, as above; the bounce at every second within 1e-9 m, and
 * the engine located as many reversals. */

struct two_dof {
    double m, J, k, c_comp, c_reb, l1, l2, A, w, phi;
    int compressing[2];       /* the modes: each damper in compression      */
};

/* x = (x, x', θ, θ'); the stretch rates into v. */
static void tdof_rates(const struct two_dof *p, double t, const double *x, double *v)
{
    v[0] = p->A * p->w * cos(p->w * t) - x[1] + p->l1 * x[3];
    v[1] = p->A * p->w * cos(p->w * t - p->phi) - x[1] - p->l2 * x[3];
}

static void tdof_rhs(const struct two_dof *p, double t, const double *x, double *dx)
{
    double v[2], f[2];
    tdof_rates(p, t, x, v);
    double s1 = p->A * sin(p->w * t) - x[0] + p->l1 * x[2];
    double s2 = p->A * sin(p->w * t - p->phi) - x[0] - p->l2 * x[2];
    for (int i = 0; i < 2; i++)
        f[i] = (p->compressing[i] ? p->c_comp : p->c_reb) * v[i];
    f[0] += p->k * s1;
    f[1] += p->k * s2;
    dx[0] = x[1];
    dx[1] = (f[0] + f[1]) / p->m;
    dx[2] = x[3];
    dx[3] = (-p->l1 * f[0] + p->l2 * f[1]) / p->J;
}

static void tdof_step(const struct two_dof *p, double t, const double *x, double h, double *out)
{
    double k1[4], k2[4], k3[4], k4[4], y[4];
    tdof_rhs(p, t, x, k1);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h / 2 * k1[i];
    tdof_rhs(p, t + h / 2, y, k2);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h / 2 * k2[i];
    tdof_rhs(p, t + h / 2, y, k3);
    for (int i = 0; i < 4; i++) y[i] = x[i] + h * k3[i];
    tdof_rhs(p, t + h, y, k4);
    for (int i = 0; i < 4; i++) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* Does damper i's mode agree with its stretch rate after a step of h? */
static int tdof_agrees(const struct two_dof *p, int i, double t, const double *x, double h)
{
    double y[4], v[2];
    tdof_step(p, t, x, h, y);
    tdof_rates(p, t + h, y, v);
    return (v[i] > 0) == p->compressing[i];
}

void test_fcn_asymmetric_damper(void)
{
    const char *over[] = {"T_end=10", NULL};
    bs_results *r = NULL;
    int rc = bs_test_run_with("models/suspension.yaml", "models/swaps/asymmetric_damper.yaml",
                              over, "asymmetric", &r);
    CHECK(rc == 0);
    double V = 50 / 3.6, lambda = 5;
    struct two_dof p = {.m = 2000, .J = 2500, .k = 30000, .c_comp = 1500, .c_reb = 4500,
                        .l1 = 1, .l2 = 1.5, .A = 0.01, .w = 2 * PI * V / lambda,
                        .phi = 2 * PI * 2.5 / lambda, .compressing = {1, 0}};
    double x[4] = {0, 0, 0, 0}, t = 0, h = 1e-4;
    long reversals = 0;
    for (int second = 1; second <= 10; second++) {
        long steps = lround(1 / h);
        for (long s = 0; s < steps; s++) {
            double left = h;               /* what is left of this step */
            while (left > 0) {
                double cut = left;
                int which = -1;
                for (int i = 0; i < 2; i++) {
                    if (tdof_agrees(&p, i, t, x, left))
                        continue;
                    double lo = 0, hi = left;
                    while (hi - lo > 1e-15) {
                        double mid = (lo + hi) / 2;
                        if (tdof_agrees(&p, i, t, x, mid))
                            lo = mid;
                        else
                            hi = mid;
                    }
                    if (hi <= cut)
                        cut = hi, which = i;
                }
                double y[4];
                tdof_step(&p, t, x, cut, y);
                memcpy(x, y, sizeof x);
                t += cut;
                left -= cut;
                if (which >= 0) {
                    p.compressing[which] = !p.compressing[which];
                    reversals++;
                }
            }
        }
        t = second;                        /* the steps' rounding, not carried */
        CHECK_CLOSE(TABLE_AT(r, "fig11_bounce", "fig11_x [mm]", second) / 1000, x[0], 0, 1e-9);
        CHECK_CLOSE(TABLE_AT(r, "fig11_pitch", "fig11_theta [mrad]", second) / 1000, x[2], 0,
                    1e-9);
    }
    printf("    x(10) = %.9g mm, theta(10) = %.9g mrad, %ld reversals (second method)\n",
           1000 * x[0], 1000 * x[2], reversals);
    CHECK(bs_test_event_count(r, "fig11_c1", -2, 0) + bs_test_event_count(r, "fig11_c2", -2, 0) ==
          reversals);
    /* the rebound side is the stiffer: the body packs down, its mean below 0 */
    CHECK(RESULT(r, "fig11_bounce", "fig11_x [mm]", "center") < -1);
    bs_results_free(r);
}

/* ---- Active suspension ----------------------------------------------------------
 *
 * models/active_suspension.yaml.  Passive (c_sky = 0) the car is linear
 * while the tyre stays on the road, so its steady response to the two
 * road sines is the closed form Im(H(w) A e^(i w t)) summed, with
 *   (ks + i w cs - ms w^2) Zs = (ks + i w cs) Zu,
 *   (ks + kt + i w cs - mu w^2) Zu = (ks + i w cs) Zs + kt Zr;
 * from t = 15 s on (the slowest transient, e^(-1.9 t), is below 1e-12)
 * the body and wheel within 1e-8 m at every output time.  Active: the
 * body's steady rms is less than a third of the passive one, and the
 * actuator's force reaches its limit exactly, never past it. */

void test_fcn_active_suspension(void)
{
    int rc;
    bs_error err;
    const char *passive[] = {"c_sky=0", NULL};
    bs_results *p = bs_test_run_memory("models/active_suspension.yaml", passive, &rc, &err);
    CHECK(rc == 0);
    double ms = 400, mu = 40, ks = 20000, cs = 1500, kt = 2e5;
    double A[2] = {0.02, 0.005}, w[2] = {7, 40};
    double complex Hs[2], Hu[2];
    for (int i = 0; i < 2; i++) {
        double complex spring = ks + I * w[i] * cs, body = spring - ms * w[i] * w[i];
        /* Zu (ks + kt + i w cs - mu w^2 - spring^2/body) = kt Zr */
        Hu[i] = kt / (spring + kt - mu * w[i] * w[i] - spring * spring / body);
        Hs[i] = spring / body * Hu[i];
    }
    const bs_table *tb = p ? bs_results_find_table(p, "heights") : NULL;
    int col_s = tb ? bs_table_column(tb, "body_z [mm]") : -1;
    int col_u = tb ? bs_table_column(tb, "wheel_z [mm]") : -1;
    int col_r = tb ? bs_table_column(tb, "road_height [mm]") : -1;
    CHECK(col_s > 0 && col_u > 0 && col_r > 0);
    double worst = 0, least_tyre = INFINITY;
    long compared = 0;
    for (long k = 0; tb && col_s > 0 && k < bs_table_rows(tb); k++) {
        const double *row = bs_table_data(tb) + k * bs_table_columns(tb);
        double t = row[0], zs = 0, zu = 0;
        least_tyre = fmin(least_tyre, kt * (row[col_r] - row[col_u]) / 1000 + (ms + mu) * 9.81);
        if (t < 15)
            continue;
        for (int i = 0; i < 2; i++) {
            zs += cimag(Hs[i] * A[i] * cexp(I * w[i] * t));
            zu += cimag(Hu[i] * A[i] * cexp(I * w[i] * t));
        }
        worst = fmax(worst, fmax(fabs(row[col_s] / 1000 - zs), fabs(row[col_u] / 1000 - zu)));
        compared++;
    }
    CHECK(least_tyre > 0);                 /* on the road all along: linear */
    CHECK(compared == 2501);
    CHECK(worst < 1e-8);
    printf("    passive: within %.2g m of the closed form; ", worst);
    double rms_passive = RESULT(p, "heights", "body_z [mm]", "rms");
    bs_results_free(p);
    bs_results *a = bs_test_run_memory("models/active_suspension.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    double rms_active = RESULT(a, "heights", "body_z [mm]", "rms");
    printf("body rms %.4g mm passive, %.4g mm active\n", rms_passive, rms_active);
    CHECK(rms_active < rms_passive / 3);
    CHECK(RESULT(a, "force", "actuator_force [N]", "max") == 500);
    CHECK(RESULT(a, "force", "actuator_force [N]", "min") == -500);
    bs_results_free(a);
}
