/*
 * test_fcn.c -- the fcn block against closed forms and against a second
 * method written here.
 *
 * Values: tests/models/fcn_values.yaml at every output time against the
 * formulas in its header (1e-12).  Events: tests/models/fcn_events.yaml,
 * each switch of an expression integrated over [0, 10 pi] against its
 * closed-form integral (1e-9, at rtol 1e-13 as test_hybrid's |sin t|),
 * with the located kinks at k pi (1e-9) and noevent(...) locating none.
 */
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
