/*
 * test_delay.c -- transport_delay against closed forms and the
 * suspension reference.
 *
 * A delayed sine within 1e-7 at rtol 1e-10 (the history is interpolated
 * by cubics between the solver's accepted steps: 2e-10 off here; linear
 * interpolation between steps of 0.01 would be 1e-5 off); a delayed step
 * that comes out exactly a delay later, as a time event (0 tolerance on
 * the values either side, 1e-9 on the ramp after it); and the
 * suspension of Figure 11 with the rear road made by delaying the front
 * road, whose steady amplitudes must be the reference's (2e-5 relative:
 * the scope's 0.5 ms samples of a 17.45 rad/s sine miss its peaks by up
 * to 1e-5).
 */
#include <math.h>
#include <string.h>

#include "test.h"
#include "util.h"

/* sin t through a delay of 0.7321: sin(t - 0.7321) after it, 0 before. */
void test_delay_sine(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/delay_sine.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double tau = 0.7321;
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    int col = tb ? bs_table_column(tb, "late") : -1;
    CHECK(col > 0 && bs_table_rows(tb) == 1001);
    double worst = 0;
    for (long i = 0; col > 0 && i < bs_table_rows(tb); i++) {
        const double *row = bs_table_data(tb) + i * bs_table_columns(tb);
        double want = row[0] < tau ? 0.0 : sin(row[0] - tau);
        worst = fmax(worst, fabs(row[col] - want));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-7);
    /* the first input comes out at exactly t0 + tau, a time event */
    CHECK(bs_test_event_time(r, "late", -1, 0, 0) == tau);
    bs_results_free(r);
}

/* A step 0 -> 1 at t = 1 through a delay of 0.5 into an integrator: the
   delay's time event at exactly 1.5, its output 0 up to 1.49 and 1 from
   1.5, and the ramp t - 1.5 (1e-9). */
void test_delay_step(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/delay_step.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK(bs_test_event_count(r, "late", -1, 0) == 2);
    CHECK(bs_test_event_time(r, "late", -1, 0, 1) == 1.5);
    CHECK(TABLE_AT(r, "sc", "late", 1.49) == 0);
    CHECK(TABLE_AT(r, "sc", "late", 1.5) == 1);
    CHECK(TABLE_AT(r, "sc", "late", 2.5) == 1);
    const double times[] = {1.0, 1.49, 1.5, 1.51, 2.0, 3.0};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        CHECK_CLOSE(TABLE_AT(r, "sc", "ramp", times[i]), fmax(0, times[i] - 1.5), 0, 1e-9);
    bs_results_free(r);
}

/* A zero delay outputs its input (2t, exactly, at every output time: its
   driver is computed first); a delay of 0.5 with initial 0.25 shows 0.25
   before 0.5 and 2 (t - 0.5) after (1e-9: the history interpolates the
   recorded ramp). */
void test_delay_zero_initial(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/delay_zero_initial.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const bs_table *tb = r ? bs_results_find_table(r, "sc") : NULL;
    int now = tb ? bs_table_column(tb, "now") : -1, late = tb ? bs_table_column(tb, "late") : -1;
    CHECK(now > 0 && late > 0 && bs_table_rows(tb) == 201);
    double worst_now = 0, worst_late = 0;
    for (long i = 0; now > 0 && late > 0 && i < bs_table_rows(tb); i++) {
        const double *row = bs_table_data(tb) + i * bs_table_columns(tb);
        worst_now = fmax(worst_now, fabs(row[now] - 2 * row[0]));
        double want = row[0] < 0.5 ? 0.25 : 2 * (row[0] - 0.5);
        worst_late = fmax(worst_late, fabs(row[late] - want));
    }
    CHECK(worst_now == 0);
    CHECK_CLOSE(worst_late, 0, 0, 1e-9);
    bs_results_free(r);
}

/* Figure 11 with y2 = y1(t - tau), y2' = y1'(t - tau), tau = (l1+l2)/V:
   once the rear wheel is on the road, the steady amplitudes of the
   phase-shifted sine (reference c3000.X_ss_amp_m, c3000.Theta_ss_amp_rad
   of ../shared/reference/suspension.json); both delays let the road out
   at exactly tau = 0.18 s. */
void test_delay_suspension(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("models/suspension_delay.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double x_amp = 1.185296332e-4, theta_amp = 2.196470325e-3;
    CHECK_CLOSE(1e-3 * RESULT(r, "fig11_bounce", "fig11_x [mm]", "amplitude"), x_amp, 2e-5, 0);
    CHECK_CLOSE(1e-3 * RESULT(r, "fig11_pitch", "fig11_theta [mrad]", "amplitude"), theta_amp,
                2e-5, 0);
    double tau = 2.5 / (50 / 3.6);
    CHECK(bs_test_event_time(r, "fig11_y2", -1, 0, 0) == tau);
    CHECK(bs_test_event_time(r, "fig11_y2dot", -1, 0, 0) == tau);
    bs_results_free(r);
}

/* The history records the start once the modes are settled: a clip that
   starts at its limit is recorded clipped (0 until 0.5, then exactly 1 --
   a constant is interpolated exactly; recording before settling would let
   5 out). */
void test_delay_settled_start(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/delay_saturated.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK(TABLE_AT(r, "sc", "late", 0.49) == 0);
    CHECK(TABLE_AT(r, "sc", "late", 0.5) == 1);
    CHECK(RESULT(r, "sc", "late", "max") == 1 && RESULT(r, "sc", "late", "min") == 0);
    CHECK(RESULT(r, "sc", "late", "final") == 1);
    bs_results_free(r);
}
