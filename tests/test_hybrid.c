/*
 * test_hybrid.c -- zero crossings and modes against closed forms.
 *
 * Each test runs one model from tests/models/hybrid_*.yaml in memory and
 * compares the event log (the times the engine located) and the scope's
 * table with the exact answer.  The tolerances are what locating a
 * crossing to the solver's root tolerance (about 100 rounding errors of
 * t) at rtol 1e-10 gives, with room: 1e-8 relative for the bouncing ball
 * and the relay (a crossing found only to the solver's step, or an
 * integrator not reset at the right instant, is off by 1e-4 or more),
 * 1e-9 absolute for corner times; the integrals of |sin t| and of a
 * clipped sine run at rtol 1e-12 and 1e-13 (a quadrature's error grows with
 * its steps: at rtol 1e-10 it is 3e-7 over 1300 of them).
 *
 * The last two run hybrid models under the band, KLU and GMRES solvers,
 * where the state reaches the blocks by a copy into the sim's arrays,
 * the Jacobian comes from the diagram's structure and an affine diagram
 * is evaluated as J x + G s: the ball against the same closed form, and
 * chains of 120 states with a saturation or a sawtooth against the dense
 * solver's run of the same model.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test.h"
#include "util.h"

#define PI 3.14159265358979323846

/* ---- The bouncing ball --------------------------------------------------- */

/* Dropped from h = 10 m, g = 9.81, restitution e = 0.8: the first impact
   at t1 = sqrt(2h/g) with speed v1 = g t1, then one every 2 v1 e^k / g.
   The first 10 impacts within 1e-8 relative, each falling through zero
   and resetting v (function 1 of block 'v'); the height never below
   -1e-9 at the output times (the ball does not fall through the floor). */
static void check_ball(const bs_results *r)
{
    double g = 9.81, h = 10, e = 0.8, t1 = sqrt(2 * h / g), v1 = g * t1, t = t1;
    CHECK(bs_test_event_count(r, "v", 0, -1) >= 10);
    for (int k = 0; k < 10; k++) {
        CHECK_CLOSE(bs_test_event_time(r, "v", 0, -1, k), t, 1e-8, 0);
        t += 2 * v1 * pow(e, k + 1) / g;
    }
    CHECK(bs_test_event_count(r, "v", -2, 1) == 0); /* only falling crossings count */
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    int col = tb ? bs_table_column(tb, "x") : -1;
    CHECK(col > 0);
    double lowest = INFINITY;
    for (long i = 0; tb && col > 0 && i < bs_table_rows(tb); i++)
        lowest = fmin(lowest, bs_table_data(tb)[i * bs_table_columns(tb) + col]);
    CHECK(lowest > -1e-9);
    /* after the first impact v = +e v1 at once */
    CHECK_CLOSE(TABLE_AT(r, "sc", "v", 1.5), e * v1 - g * (1.5 - t1), 1e-8, 1e-8);
}

void test_hybrid_bouncing_ball(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_ball.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    check_ball(r);
    bs_results_free(r);
}

/* ---- A relay around a lag --------------------------------------------------- */

/* tau y' = u - y, u = 1 until y rises through 0.8, then 0 until it falls
   through 0.3: the first switch at tau ln 5, then on for tau ln(0.7/0.2)
   and off for tau ln(0.8/0.3); the period within 1e-8 relative. */
void test_hybrid_relay(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_relay.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    double tau = 0.5, rise = tau * log(0.7 / 0.2), fall = tau * log(0.8 / 0.3);
    CHECK_CLOSE(bs_test_event_time(r, "thermostat", 0, 1, 0), tau * log(5.0), 1e-8, 0);
    long n = bs_test_event_count(r, "thermostat", 0, 1);
    CHECK(n >= 8);
    for (long k = 1; k < n; k++) {
        double on0 = bs_test_event_time(r, "thermostat", 0, 1, k - 1);
        double off = bs_test_event_time(r, "thermostat", 1, -1, k - 1);
        double on1 = bs_test_event_time(r, "thermostat", 0, 1, k);
        CHECK_CLOSE(on1 - on0, rise + fall, 1e-8, 0);
        CHECK_CLOSE(off - on0, fall, 1e-8, 0);
    }
    /* the lag's own value at the switches: exactly the thresholds */
    CHECK_CLOSE(TABLE_AT(r, "sc", "lag", 0.5), 1 - exp(-0.5 / tau), 0, 1e-9);
    /* held_on starts on between the thresholds (its lag at 0.5, x1 = tau
       y): it stays on, the lag falling as 0.5 e^(-t/tau), until 0.3 */
    CHECK_CLOSE(TABLE_AT(r, "sc_on", "lag_on", 0.1), 0.5 * exp(-0.1 / tau), 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "held_on", 1, -1, 0), tau * log(0.5 / 0.3), 1e-8, 0);
    bs_results_free(r);
}

/* ---- An integrator behind a saturation -------------------------------------- */

/* The integral of sat(2 sin t, -1, 1). */
static double clipped_area(double t)
{
    const double a = PI / 6, base = 2 - sqrt(3.0), top = base + 2 * PI / 3;
    if (t <= a)
        return 2 * (1 - cos(t));
    if (t <= 5 * a)
        return base + (t - a);
    if (t <= 7 * a)
        return top - sqrt(3.0) - 2 * cos(t);
    if (t <= 11 * a)
        return top - (t - 7 * a);
    if (t <= 13 * a)
        return base + sqrt(3.0) - 2 * cos(t);
    return base + (t - 13 * a);
}

/* 2 sin t through saturation [-1, 1]: corners where sin t = +-1/2, each
   within 1e-9 with its function and direction; the integral within 1e-9
   at every output time, and that of the dead zone's output (the input
   less the clipped input), whose corners are the same five events. */
void test_hybrid_saturation(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_saturation.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double a = PI / 6;
    const struct { double t; int function, direction, k; } corners[] = {
        {a, 0, 1, 0}, {5 * a, 0, -1, 0}, {7 * a, 1, -1, 0}, {11 * a, 1, 1, 0}, {13 * a, 0, 1, 1},
    };
    CHECK(bs_test_event_count(r, "clip", -2, 0) == 5);
    for (int k = 0; k < 5; k++)
        CHECK_CLOSE(bs_test_event_time(r, "clip", corners[k].function, corners[k].direction,
                                       corners[k].k), corners[k].t, 0, 1e-9);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    int col = tb ? bs_table_column(tb, "area") : -1, gap = tb ? bs_table_column(tb, "gap_area") : -1;
    CHECK(col > 0 && gap > 0 && bs_table_rows(tb) == 701);
    double worst = 0;
    for (long i = 0; col > 0 && gap > 0 && i < bs_table_rows(tb); i++) {
        const double *row = bs_table_data(tb) + i * bs_table_columns(tb);
        worst = fmax(worst, fabs(row[col] - clipped_area(row[0])));
        worst = fmax(worst, fabs(row[gap] - (2 * (1 - cos(row[0])) - clipped_area(row[0]))));
    }
    CHECK(bs_test_event_count(r, "gap", -2, 0) == 5);
    CHECK_CLOSE(worst, 0, 0, 1e-9);
    /* clip and gap cross together: each instant is one event for the
       solver (one restart), logged once per block, at the same time */
    CHECK(r && bs_results_stats(r)->restarts == 5);
    for (int k = 0; k < 5; k++)
        CHECK(bs_test_event_time(r, "clip", -2, 0, k) == bs_test_event_time(r, "gap", -2, 0, k));
    bs_results_free(r);
}

/* ---- |sin t| --------------------------------------------------------------- */

/* The integral of |sin t| over [0, 10 pi] is 20 (1e-9); the nine kinks
   inside are events at k pi (1e-9), alternately falling and rising; the
   integral of |t^2 / 2| over [0, 10] is 1000 / 6 (1e-9 relative). */
void test_hybrid_abs_sine(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_abs_sine.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(RESULT(r, "sc", "area", "final"), 20, 0, 1e-9);
    CHECK(bs_test_event_count(r, "a", 0, 0) == 9);
    for (int k = 1; k <= 9; k++)
        CHECK_CLOSE(bs_test_event_time(r, "a", 0, k % 2 ? -1 : 1, (k - 1) / 2), k * PI, 0,
                    1e-9);
    /* never negative: the mode follows the sign of sin t from the start */
    CHECK(RESULT(r, "sc", "a", "min") >= 0);
    bs_results_free(r);
    /* t^2 / 2 leaves 0 with a zero slope: abs starts in its + mode */
    r = bs_test_run_memory("tests/models/hybrid_abs_parabola.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK(RESULT(r, "sc", "flat", "min") >= 0);
    CHECK_CLOSE(RESULT(r, "sc", "flat_area", "final"), 1000.0 / 6, 1e-9, 0);
    bs_results_free(r);
}

/* ---- Zeno ---------------------------------------------------------------------- */

/* dx/dt = -sign(x) chatters at x = 0 from t = 1: the run stops after
   max_consecutive_events (200) with an error at the sign block's line
   naming it and the time, partial, t_end 1 (1e-9); blocksim exits 1. */
void test_hybrid_zeno(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_zeno.yaml", NULL, &rc, &err);
    CHECK(rc == BS_E_SOLVER);
    CHECK(err.line == 11 && err.column == 3);
    CHECK(strstr(err.message, "block 'sgn' (sign): 201 events in a row at t = 1 ") != NULL);
    CHECK(r && bs_results_partial(r));
    CHECK_CLOSE(r ? bs_results_t_end(r) : NAN, 1, 0, 1e-9);
    CHECK(r && bs_results_stats(r)->events == 201);
    bs_results_free(r);
    CHECK(bs_test_cli("run tests/models/hybrid_zeno.yaml --out /dev/null/x", "zeno") != 0);
    char args[1200];
    snprintf(args, sizeof args, "run tests/models/hybrid_zeno.yaml --out '%s/zeno'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "zeno") == 1);
    CHECK(strstr(bs_test_text("zeno", "err"), "hybrid_zeno.yaml:11:3: block 'sgn' (sign): "
                                               "201 events in a row at t = 1 ") != NULL);
    CHECK(strstr(bs_test_text("zeno", "out"), "PARTIAL") != NULL);
}

/* ---- Switching blocks ------------------------------------------------------------ */

/* The integrals of max(sin, cos), min(sin, cos), the switch's square wave
   sign(sin t) and the friction 0.5 sign(sin t) + 0.2 sin t. */
static double top_area(double t)
{
    const double r = sqrt(2.0) / 2;
    if (t <= PI / 4)
        return sin(t);
    if (t <= 5 * PI / 4)
        return r + r - cos(t);
    return 3 * r + sin(t) + r;
}

static double square_area(double t)
{
    return t <= PI ? t : 2 * PI - t;
}

/* Within 1e-9 at every output time (rtol 1e-12), with the switches as
   events at pi/4, 5 pi/4 (max and min) and pi (switch, friction, sign). */
void test_hybrid_switching(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_switching.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    int ct = tb ? bs_table_column(tb, "top_area") : -1;
    int cb = tb ? bs_table_column(tb, "bottom_area") : -1;
    int cs = tb ? bs_table_column(tb, "square_area") : -1;
    int cd = tb ? bs_table_column(tb, "drag_area") : -1;
    int cg = tb ? bs_table_column(tb, "sgn_area") : -1;
    CHECK(ct > 0 && cb > 0 && cs > 0 && cd > 0 && cg > 0 && bs_table_rows(tb) == 601);
    double worst = 0;
    for (long i = 0; tb && ct > 0 && cg > 0 && i < bs_table_rows(tb); i++) {
        const double *row = bs_table_data(tb) + i * bs_table_columns(tb);
        double t = row[0], both = 1 - cos(t) + sin(t);
        worst = fmax(worst, fabs(row[ct] - top_area(t)));
        worst = fmax(worst, fabs(row[cb] - (both - top_area(t))));
        worst = fmax(worst, fabs(row[cs] - square_area(t)));
        worst = fmax(worst, fabs(row[cd] - (0.5 * square_area(t) + 0.2 * (1 - cos(t)))));
        worst = fmax(worst, fabs(row[cg] - square_area(t)));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-9);
    const char *pairs[] = {"top", "bottom"};
    for (int i = 0; i < 2; i++) {
        CHECK(bs_test_event_count(r, pairs[i], -2, 0) == 2);
        CHECK_CLOSE(bs_test_event_time(r, pairs[i], -2, 0, 0), PI / 4, 0, 1e-9);
        CHECK_CLOSE(bs_test_event_time(r, pairs[i], -2, 0, 1), 5 * PI / 4, 0, 1e-9);
    }
    CHECK_CLOSE(bs_test_event_time(r, "square", 0, -1, 0), PI, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "drag", 0, -1, 0), PI, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "sgn", 0, -1, 0), PI, 0, 1e-9);
    bs_results_free(r);
}

/* ---- Vector inputs ------------------------------------------------------------- */

/* The integral of sin t where sin t > 1/2 (t <= 6: one interval). */
static double upper_sine_area(double t)
{
    if (t <= PI / 6)
        return 0;
    return t < 5 * PI / 6 ? cos(PI / 6) - cos(t) : sqrt(3.0);
}

/* The integrals of max(sin t, 1/2) and max(2 cos t, 1/2) (t <= 6); 2 cos t
   = 1/2 at a = acos(1/4) and 2 pi - a. */
static double top_sine_area(double t)
{
    if (t <= PI / 6)
        return t / 2;
    if (t <= 5 * PI / 6)
        return PI / 12 + cos(PI / 6) - cos(t);
    return PI / 12 + sqrt(3.0) + (t - 5 * PI / 6) / 2;
}

static double top_cosine_area(double t)
{
    const double a = acos(0.25);
    if (t <= a)
        return 2 * sin(t);
    if (t <= 2 * PI - a)
        return 2 * sin(a) + (t - a) / 2;
    return 2 * sin(a) + PI - a + 2 * (sin(t) + sin(a));
}

/* Each element its own: v = [sin t, 2 cos t] clipped to [-1, 1] (the
   second is 2 sin(t + pi/2), so its integral is clipped_area's from pi/2);
   switched by the control [sin t, 0.5] against 0.5 with >= (the second
   element always passes: 2 cos t) and with !=0 (both pass: v), and by >
   under the scalar control 0.5 (neither passes: 0), and by > under
   [sin t, 0.5] (gt2: the first element passes where sin t > 1/2, the
   crossing's direction deciding even where the located root sits exactly
   on the threshold; the second never); max(v, 1/2); every integral within
   1e-9 at every output time, >='s and gt2's events where sin t = 1/2,
   none for gt. */
void test_hybrid_vectors(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_vectors.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    const char *labels[] = {"clip_area[1]", "clip_area[2]", "gt_area[1]", "gt_area[2]",
                            "ge_area[1]", "ge_area[2]", "top_area[1]", "top_area[2]",
                            "ne_area[1]", "ne_area[2]", "gt2_area[1]", "gt2_area[2]"};
    int col[12], found = tb != NULL;
    for (int k = 0; k < 12; k++)
        found &= (col[k] = tb ? bs_table_column(tb, labels[k]) : -1) > 0;
    CHECK(found && bs_table_rows(tb) == 601);
    double worst[12] = {0};
    for (long i = 0; found && i < bs_table_rows(tb); i++) {
        const double *row = bs_table_data(tb) + i * bs_table_columns(tb);
        double t = row[0];
        double want[12] = {1 - cos(t), clipped_area(t + PI / 2) - clipped_area(PI / 2),
                           0, 0, upper_sine_area(t), 2 * sin(t),
                           top_sine_area(t), top_cosine_area(t), 1 - cos(t), 2 * sin(t),
                           upper_sine_area(t), 0};
        for (int k = 0; k < 12; k++)
            worst[k] = fmax(worst[k], fabs(row[col[k]] - want[k]));
    }
    for (int k = 0; k < 12; k++)
        CHECK_CLOSE(worst[k], 0, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "ge", 0, 1, 0), PI / 6, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "ge", 0, -1, 0), 5 * PI / 6, 0, 1e-9);
    CHECK(bs_test_event_count(r, "gt", -2, 0) == 0);
    CHECK_CLOSE(bs_test_event_time(r, "gt2", 0, 1, 0), PI / 6, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "gt2", 0, -1, 0), 5 * PI / 6, 0, 1e-9);
    bs_results_free(r);
}

/* ---- Filters and controllers -------------------------------------------------------- */

/* derivative: sin t through s/(tau s + 1) from rest is (sin t - x)/tau,
   x = (sin t - tau cos t + tau e^(-t/tau))/(1 + tau^2), 1e-7, and from
   x0 = 0.5, x + 0.5 e^(-t/tau); pid on
   e = 1: 0.5 + t + 10 e^(-5t), 1e-7; the clamped pid (see the model):
   piecewise linear, 1e-9, its limits met at 1.5 and 6 (events, 1e-9) --
   without anti-windup it would still be at 2 at t = 3.2; a pid from
   x0 = 0.25 whose only feedthrough is its D term, on sin t, 1e-7. */
void test_hybrid_filters(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_filters.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double tau = 0.1;
    const double times[] = {0, 0.05, 0.3, 1, 1.5, 2.99, 3, 3.2, 4, 5.99, 6, 6.5, 8};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i];
        double x = (sin(t) - tau * cos(t) + tau * exp(-t / tau)) / (1 + tau * tau);
        CHECK_CLOSE(TABLE_AT(r, "sc", "slope", t), (sin(t) - x) / tau, 0, 1e-7);
        CHECK_CLOSE(TABLE_AT(r, "sc", "settling", t), (sin(t) - x - 0.5 * exp(-t / tau)) / tau,
                    0, 1e-7);
        CHECK_CLOSE(TABLE_AT(r, "sc", "ctl", t), 0.5 + t + 10 * exp(-5 * t), 0, 1e-7);
        double held = t < 1.5 ? 0.5 + t : t < 3 ? 2 : t < 6 ? 4 - t : -2;
        CHECK_CLOSE(TABLE_AT(r, "sc", "held", t), held, 0, 1e-9);
        double filtered = 5.0 / 26 * (5 * sin(t) - cos(t) + exp(-5 * t));
        CHECK_CLOSE(TABLE_AT(r, "sc", "sampled", t), 2 * (1.25 - cos(t)) +
                    5 * (sin(t) - filtered), 0, 1e-7);
    }
    CHECK_CLOSE(bs_test_event_time(r, "held", 0, 1, 0), 1.5, 0, 1e-9);
    CHECK_CLOSE(bs_test_event_time(r, "held", 1, -1, 0), 6, 0, 1e-9);
    bs_results_free(r);
}

/* ---- Stop ---------------------------------------------------------------------------- */

/* The input leaves zero at t = 2.5: the run is complete there (1e-9),
   stopped by 'halt', its scope's last row at the stop; the CLI says so
   and its JSON carries "stopped_by". */
void test_hybrid_stop(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/hybrid_stop.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    double t = NAN;
    CHECK_STR(r ? bs_results_stopped_by(r, &t) : NULL, "halt");
    CHECK_CLOSE(t, 2.5, 0, 1e-9);
    CHECK(r && !bs_results_partial(r));
    CHECK_CLOSE(r ? bs_results_t_end(r) : NAN, t, 0, 0);
    CHECK_CLOSE(RESULT(r, "sc", "ramp", "final"), 2.5, 0, 1e-9);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    CHECK(tb && bs_table_rows(tb) == 251);
    bs_results_free(r);
    char args[1200];
    snprintf(args, sizeof args, "run tests/models/hybrid_stop.yaml --json --out '%s/stop'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "stop") == 0);
    CHECK(strstr(bs_test_text("stop", "out"), "\"stopped_by\": {\"block\": \"halt\", \"t\": 2.5")
          != NULL);
    snprintf(args, sizeof args, "run tests/models/hybrid_stop.yaml --out '%s/stop'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "stop_text") == 0);
    CHECK(strstr(bs_test_text("stop_text", "out"), "complete, t = 2.5 (stopped by block "
                                                   "'halt' at t = 2.5") != NULL);
}

/* ---- Linear analysis ------------------------------------------------------------------- */

/* A saturation is linearized in the mode it is in at the operating point
   (B = 1 inside its limits, 0 at a limit; exact to 1e-9 by central
   differences) and reported as the nonlinear block; a discrete block or a
   delay is refused with a message naming it, at its line. */
void test_hybrid_linearize(void)
{
    const char *in[] = {"drive"}, *out[] = {"x"};
    const char *levels[][2] = {{"level=0.5", NULL}, {"level=2", NULL}, {"level=-3", NULL}};
    const double want_b[] = {1, 0, 0};
    for (int k = 0; k < 3; k++) {
        bs_model *m = bs_test_load("tests/models/analysis_saturation.yaml", levels[k]);
        bs_linear *l = NULL;
        bs_error err;
        CHECK(m && bs_model_linearize(m, in, 1, out, 1, NULL, &l, &err) == 0);
        if (l) {
            CHECK_CLOSE(bs_linear_matrix(l, 'A')[0], -1, 0, 1e-9);
            CHECK_CLOSE(bs_linear_matrix(l, 'B')[0], want_b[k], 0, 1e-9);
            CHECK_STR(bs_linear_nonlinear_block(l), "clip");
        }
        bs_linear_free(l);
        bs_model_free(m);
    }
    const struct { const char *model, *input, *output; int line; const char *message; } bad[] = {
        {"tests/models/discrete_zoh_loop.yaml", "reference", "plant", 29,
         "block 'hold' (zero_order_hold) is discrete (sampled every 0.05 s)"},
        {"tests/models/delay_step.yaml", "u", "ramp", 14,
         "block 'late' (transport_delay) remembers its past input (a delay)"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        bs_model *m = bs_test_load(bad[i].model, NULL);
        bs_linear *l = NULL;
        bs_error err;
        CHECK(m && bs_model_linearize(m, &bad[i].input, 1, &bad[i].output, 1, NULL, &l, &err) ==
                       BS_E_MODEL);
        CHECK(l == NULL && err.line == bad[i].line);
        CHECK(strncmp(err.message, bad[i].message, strlen(bad[i].message)) == 0);
        bs_model_free(m);
    }
    CHECK(bs_test_cli("linearize tests/models/analysis_saturation.yaml --input drive --output x",
                      "lin_sat") == 0);
    CHECK(strstr(bs_test_text("lin_sat", "out"), "NONLINEAR (block 'clip'): central differences "
                 "at the operating point, switching blocks in their modes there") != NULL);
    CHECK(bs_test_cli("tf tests/models/analysis_saturation.yaml --input drive --output x",
                      "tf_sat") == 0);
    CHECK(strstr(bs_test_text("tf_sat", "err"), "warning: block 'clip' is nonlinear: this is "
                 "the linearization at the operating point, every switching block held in "
                 "the mode it is in there") != NULL);
    CHECK(bs_test_cli("modes tests/models/delay_step.yaml", "modes_delay") == 2);
    CHECK(strstr(bs_test_text("modes_delay", "err"), "block 'late' (transport_delay)") != NULL);
}

/* ---- The command line ------------------------------------------------------------------ */

/* run --events lists the ball's 12 impacts to t = 12 (block v, function
   1, falling), --stats counts them and the root function evaluations;
   --json has every event with its time in full and the counts; check
   shows the reset's zero crossing. */
void test_hybrid_cli_events(void)
{
    char args[1200];
    snprintf(args, sizeof args, "run tests/models/hybrid_ball.yaml --events --stats --out "
             "'%s/ball'", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "ball_events") == 0);
    const char *out = bs_test_text("ball_events", "out");
    CHECK(strstr(out, "\nevents (12)\n") != NULL);
    CHECK(strstr(out, "  1.4278431228") != NULL && strstr(out, " v  ") != NULL);
    CHECK(strstr(out, "  events                     12\n") != NULL);
    CHECK(strstr(out, "  root function evaluations  ") != NULL);
    CHECK(strstr(out, "  solver restarts            12\n") != NULL);
    snprintf(args, sizeof args, "run tests/models/hybrid_ball.yaml --json --out '%s/ball'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "ball_json") == 0);
    out = bs_test_text("ball_json", "out");
    CHECK(strstr(out, "\"events\": [{\"t\": 1.4278431228") != NULL);
    CHECK(strstr(out, "\"block\": \"v\", \"function\": 1, \"direction\": \"falling\"}") != NULL);
    CHECK(strstr(out, "\"events\": 12, \"root_evals\": ") != NULL);
    CHECK(bs_test_cli("check tests/models/hybrid_ball.yaml", "ball_check") == 0);
    CHECK(strstr(bs_test_text("ball_check", "out"), "zero crossings: 1") != NULL);
    CHECK(bs_test_cli("check tests/models/discrete_zoh_loop.yaml", "zoh_check") == 0);
    CHECK(strstr(bs_test_text("zoh_check", "out"), "sampled every 0.05 s from 0") != NULL);
}

/* ---- Events under the band, KLU and GMRES solvers ----------------------------------- */

/* Load a model file written into the scratch directory and run it in
   memory; NULL (and a test failure naming what) if either fails. */
static bs_results *run_written(const char *path, const char *what)
{
    bs_error err;
    bs_model *m = bs_model_load(path, NULL, 0, &err);
    bs_results *r = NULL;
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    if (!m || bs_model_run(m, &opt, &r, &err) != 0) {
        char msg[2048];
        bs_error_format(&err, msg, sizeof msg);
        bs_test_fail(__FILE__, __LINE__, "%s: %s", what, msg);
        bs_results_free(r);
        r = NULL;
    }
    bs_model_free(m);
    return r;
}

/* The ball of tests/models/hybrid_ball.yaml, with simulation.linear_solver
   set to `solver` (the file with one line added); returns the path. */
static const char *write_ball(const char *solver)
{
    static char path[1024];
    char src[1024], text[4096];
    snprintf(src, sizeof src, "%s/tests/models/hybrid_ball.yaml", bs_test_srcdir);
    snprintf(path, sizeof path, "%s/hybrid_ball_%s.yaml", bs_test_tmpdir, solver);
    FILE *in = fopen(src, "r"), *out = fopen(path, "w");
    size_t n = in ? fread(text, 1, sizeof text - 1, in) : 0;
    text[n] = 0;
    char *at = strstr(text, "\nsimulation:\n");
    if (in && out && at) {
        at += strlen("\nsimulation:\n");
        fprintf(out, "%.*s  linear_solver: %s\n%s", (int)(at - text), text, solver, at);
    } else {
        bs_test_fail(__FILE__, __LINE__, "cannot write %s from %s", path, src);
    }
    if (in)
        fclose(in);
    if (out)
        fclose(out);
    return path;
}

/* The bouncing ball under each solver but dense: the same impact times
   (1e-8 relative) as test_hybrid_bouncing_ball.  The ball is affine
   (integrators, a gain, a constant), so band, KLU and GMRES evaluate it
   as J x + G s with the exact Jacobian, and a reset restarts them. */
void test_hybrid_ball_solvers(void)
{
    static const char *const solvers[] = {"band", "klu", "gmres"};
    for (int k = 0; k < 3; k++) {
        bs_results *r = run_written(write_ball(solvers[k]), solvers[k]);
        if (!r)
            continue;
        const bs_solver_stats *st = bs_results_stats(r);
        CHECK_STR(st->linear_solver, solvers[k]);
        CHECK(st->jacobian_colours == 0 && st->rhs_evals_jacobian == 0); /* exact */
        CHECK(st->restarts == st->events && st->events >= 10);
        check_ball(r);
        bs_results_free(r);
    }
}

#define CHAIN_MASSES 60        /* 120 states and more: auto leaves dense */

/* A chain of masses as bench/gen_chain.c writes it (m 1, k 400, c 0.4,
   the first tied to a wall), with one hybrid part.  saw 0: pushed by
   sin 5t through a first spring that yields, its force clipped to +-0.5
   by a saturation (nonlinear: the x1 column of the Jacobian is
   differenced, the blocks evaluate the diagram); saw 1: pushed by a
   sawtooth, an integrator of 2.7 reset to 0 where it rises through 1
   (affine: the exact Jacobian, the diagram evaluated as J x + G s, and
   the sawtooth's state one of the 121).  solver NULL: none given (auto).
   Returns the path. */
static const char *write_hybrid_chain(const char *solver, int saw)
{
    static char path[1024];
    const int n = CHAIN_MASSES;
    snprintf(path, sizeof path, "%s/hybrid_chain_%s_%d.yaml", bs_test_tmpdir,
             solver ? solver : "auto", saw);
    FILE *f = fopen(path, "w");
    if (!f) {
        bs_test_fail(__FILE__, __LINE__, "cannot write %s", path);
        return path;
    }
    fprintf(f, "parameters: {m: 1, k: 400, c: 0.4, F0: 1, w: 5, limit: 0.5, rate: 2.7}\n"
               "simulation:\n  stop: 5\n  output_interval: 0.01\n  rtol: 1e-10\n"
               "  atol: 1e-13\n");
    if (solver)
        fprintf(f, "  linear_solver: %s\n", solver);
    fprintf(f, "blocks:\n  record: {type: scope, inputs: 4}\n");
    if (saw)
        fprintf(f, "  slope: {type: constant, value: rate}\n"
                   "  force: {type: integrator, reset: rising}\n"
                   "  one: {type: constant, value: 1}\n"
                   "  over: {type: sum, signs: \"+-\"}\n");
    else
        fprintf(f, "  force: {type: sine, amplitude: F0, frequency: w}\n"
                   "  yield: {type: saturation, lower: -limit, upper: limit}\n");
    for (int i = 1; i <= n; i++) {
        fprintf(f, "  forces%d: {type: sum, signs: \"--%s%s\"}\n", i, i < n ? "++" : "",
                i == 1 ? "+" : "");
        fprintf(f, "  accel%d: {type: gain, gain: 1/m}\n", i);
        fprintf(f, "  v%d: {type: integrator}\n  x%d: {type: integrator}\n", i, i);
        if (i > 1)
            fprintf(f, "  stretch%d: {type: sum, signs: \"+-\"}\n"
                       "  rate%d: {type: sum, signs: \"+-\"}\n", i, i);
        fprintf(f, "  spring%d: {type: gain, gain: k}\n  damper%d: {type: gain, gain: c}\n", i,
                i);
    }
    fprintf(f, "connections:\n  - {from: force, to: [forces1.5%s]}\n"
               "  - {from: x1, to: record.1}\n  - {from: x%d, to: record.2}\n"
               "  - {from: x%d, to: record.3}\n  - {from: v%d, to: record.4}\n",
            saw ? ", over.1" : "", n / 2, n, n);
    if (saw)
        fprintf(f, "  - {from: slope, to: force.in}\n  - {from: one, to: over.2}\n"
                   "  - {from: over, to: force.reset}\n");
    for (int i = 1; i <= n; i++) {
        fprintf(f, "  - {from: forces%d, to: accel%d}\n  - {from: accel%d, to: v%d}\n", i, i,
                i, i);
        /* v_i and x_i to their own damper and spring (through rate_i and
           stretch_i past the first) and to the next mass's */
        if (i == 1)
            fprintf(f, "  - {from: v1, to: [x1, damper1%s]}\n"
                       "  - {from: x1, to: [spring1%s]}\n", n > 1 ? ", rate2.2" : "",
                    n > 1 ? ", stretch2.2" : "");
        else if (i < n)
            fprintf(f, "  - {from: v%d, to: [x%d, rate%d.1, rate%d.2]}\n"
                       "  - {from: x%d, to: [stretch%d.1, stretch%d.2]}\n", i, i, i, i + 1, i,
                    i, i + 1);
        else
            fprintf(f, "  - {from: v%d, to: [x%d, rate%d.1]}\n"
                       "  - {from: x%d, to: stretch%d.1}\n", i, i, i, i, i);
        if (i > 1)
            fprintf(f, "  - {from: stretch%d, to: spring%d}\n  - {from: rate%d, to: damper%d}\n"
                       "  - {from: spring%d, to: forces%d.3}\n"
                       "  - {from: damper%d, to: forces%d.4}\n", i, i, i, i, i, i - 1, i, i - 1);
        if (i == 1 && !saw)
            fprintf(f, "  - {from: spring1, to: yield}\n  - {from: yield, to: forces1.1}\n");
        else
            fprintf(f, "  - {from: spring%d, to: forces%d.1}\n", i, i);
        fprintf(f, "  - {from: damper%d, to: forces%d.2}\n", i, i);
    }
    fclose(f);
    return path;
}

/* The largest difference between two runs' records, column by column,
   against each column's largest value (a relative error at the output
   grid that does not blow up where a signal crosses zero). */
static double record_difference(const bs_results *a, const bs_results *b)
{
    const bs_table *ta = bs_results_find_table(a, "record");
    const bs_table *tb = bs_results_find_table(b, "record");
    CHECK(ta && tb && bs_table_rows(ta) == 501 && bs_table_rows(tb) == 501);
    if (!ta || !tb || bs_table_rows(ta) != bs_table_rows(tb))
        return INFINITY;
    const double *va = bs_table_data(ta), *vb = bs_table_data(tb);
    int cols = bs_table_columns(ta);
    double worst = 0;
    for (int c = 1; c < cols; c++) {
        double diff = 0, size = 0;
        for (long r = 0; r < bs_table_rows(ta); r++) {
            diff = fmax(diff, fabs(va[r * cols + c] - vb[r * cols + c]));
            size = fmax(size, fabs(vb[r * cols + c]));
        }
        worst = fmax(worst, size > 0 ? diff / size : diff);
    }
    return worst;
}

/* The chain with a yielding spring and the chain pushed by a sawtooth,
   120 and 121 states: auto picks band; it, KLU and GMRES give the dense
   solver's record within 1e-8 of each signal's size at every output time
   (at rtol 1e-10), and the same events (times within 1e-8), each solver
   restarting at each.  The saturation's x1 column is differenced (one
   colour); the sawtooth's Jacobian is exact. */
void test_hybrid_chain_solvers(void)
{
    static const char *const solvers[] = {NULL, "band", "klu", "gmres"};
    static const char *const used[] = {"band", "band", "klu", "gmres"};
    for (int saw = 0; saw <= 1; saw++) {
        bs_results *dense = run_written(write_hybrid_chain("dense", saw), "dense");
        if (!dense)
            continue;
        const bs_solver_stats *sd = bs_results_stats(dense);
        CHECK_STR(sd->linear_solver, "dense");
        const char *block = saw ? "force" : "yield";
        long events = bs_test_event_count(dense, block, -2, 0);
        CHECK(events >= 10 && sd->events == events && sd->restarts == events);
        for (int k = 0; k < 4; k++) {
            char what[64];
            snprintf(what, sizeof what, "%s, %s", used[k], saw ? "sawtooth" : "yielding spring");
            bs_results *r = run_written(write_hybrid_chain(solvers[k], saw), what);
            if (!r)
                continue;
            const bs_solver_stats *st = bs_results_stats(r);
            CHECK_STR(st->linear_solver, used[k]);
            CHECK(bs_test_event_count(r, block, -2, 0) == events);
            CHECK(st->events == events && st->restarts == events);
            if (k < 3)
                CHECK(st->jacobian_colours == !saw);
            double diff = record_difference(r, dense);
            if (!(diff <= 1e-8))
                bs_test_fail(__FILE__, __LINE__, "%s: differs from dense by %g of the "
                             "signal's size", what, diff);
            for (long e = 0; e < events; e++)
                CHECK_CLOSE(bs_test_event_time(r, block, -2, 0, e),
                            bs_test_event_time(dense, block, -2, 0, e), 0, 1e-8);
            bs_results_free(r);
        }
        bs_results_free(dense);
    }
}
