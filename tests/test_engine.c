/*
 * test_engine.c -- the engine as a whole: schedule, warnings, methods,
 * stop-time override, reruns, solver failure with partial output, stale
 * files, a start time other than 0, max_step, steady_fraction.
 */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test.h"
#include "util.h"

/* Closed form of m x'' + c x' + k x = 0, x(0) = 1, x'(0) = 0 (m=1, c=0.4, k=4). */
static double damped(double t)
{
    double zw = 0.2, wd = sqrt(4.0 - 0.04);
    return exp(-zw * t) * (cos(wd * t) + zw / wd * sin(wd * t));
}

/* Blocks written in reverse order: wrong scheduling shows at t = 0 already
   (the scope would read a signal not yet computed), and the block wired to
   nothing is a warning, not an error. */
void test_engine_schedule_order(void)
{
    bs_model *m = bs_test_load("tests/models/engine_reverse.yaml", NULL);
    if (!m)
        return;
    CHECK(bs_model_warning_count(m) == 1);
    if (bs_model_warning_count(m) == 1) {
        CHECK_STR(bs_model_warning(m, 0)->message, "block 'lonely' is connected to nothing");
        CHECK(bs_model_warning(m, 0)->line == 21);
    }
    bs_model_free(m);
    CHECK(bs_test_run("tests/models/engine_reverse.yaml", NULL, "reverse", NULL) == 0);
    bs_csv *c = bs_csv_read(bs_test_out("reverse", "sc.csv"));
    int col = bs_csv_col(c, "total");
    CHECK(col == 1);
    CHECK(bs_csv_rows(c) == 3);
    for (int r = 0; r < bs_csv_rows(c); r++)
        CHECK_CLOSE(bs_csv_get(c, r, col), 3 * 2 * 5 - 5, 0, 0); /* exact arithmetic */
    bs_csv_free(c);
    /* a state-space block with D and a proper transfer function before their
       source: y(0) = 2 u(0) and 3 u(0), and the closed forms after (1e-7) */
    CHECK(bs_test_run("tests/models/engine_reverse_direct.yaml", NULL, "reverse_direct", NULL) ==
          0);
    c = bs_csv_read(bs_test_out("reverse_direct", "sc.csv"));
    CHECK(bs_csv_rows(c) == 5);
    for (int r = 0; r < bs_csv_rows(c); r++) {
        double t = bs_csv_get(c, r, 0), u = 1 + sin(2 * t);
        double x = 1 - exp(-t) + (sin(2 * t) - 2 * cos(2 * t) + 2 * exp(-t)) / 5;
        CHECK_CLOSE(t, 0.25 * r, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(c, r, 1), x + 2 * u, 0, 1e-7);
        CHECK_CLOSE(bs_csv_get(c, r, 2), 3 * u - 2 * x, 0, 1e-7);
    }
    bs_csv_free(c);
}

/* Adams (fixed-point iteration) reaches the same closed form.  It is
   Adams, not BDF with fixed-point iteration: on this smooth, non-stiff
   problem at rtol 1e-10 its orders up to 12 need far fewer steps than
   BDF's up to 5 on the same equations and tolerances
   (blocks_mass_spring.yaml): fewer than half (seen: 298 and 1086). */
void test_engine_adams(void)
{
    bs_results *r = NULL, *bdf = NULL;
    CHECK(bs_test_run("tests/models/engine_adams.yaml", NULL, "adams", &r) == 0);
    bs_csv *c = bs_csv_read(bs_test_out("adams", "sc.csv"));
    CHECK(bs_csv_rows(c) == 21);
    for (double t = 0; t <= 10; t += 0.5)
        CHECK_CLOSE(bs_csv_at(c, 1, t), damped(t), 0, 1e-8);
    const bs_solver_stats *st = r ? bs_results_stats(r) : NULL;
    CHECK(st && st->steps > 50 && st->rhs_evals >= st->steps);
    CHECK(st && st->jacobian_evals == 0 && st->linear_setups == 0); /* no Newton */
    CHECK(bs_test_run("tests/models/blocks_mass_spring.yaml", NULL, "adams_bdf", &bdf) == 0);
    const bs_solver_stats *sb = bdf ? bs_results_stats(bdf) : NULL;
    CHECK(st && sb && sb->jacobian_evals > 0 && 2 * st->steps < sb->steps);
    bs_csv_free(c);
    bs_results_free(r);
    bs_results_free(bdf);
}

/* A stop-time override shortens the run; a second run of the same loaded
   model starts again from the initial state and gives the same numbers. */
void test_engine_stop_time_and_rerun(void)
{
    bs_error err;
    bs_model *m = bs_test_load("models/example.yaml", NULL);
    if (!m)
        return;
    bs_run_options opt = bs_test_options("rerun");
    opt.stop_time = 2.5;
    bs_results *r1 = NULL, *r2 = NULL;
    CHECK(bs_model_run(m, &opt, &r1, &err) == 0);
    CHECK(bs_model_run(m, &opt, &r2, &err) == 0);
    double f1 = NAN, f2 = NAN;
    CHECK(bs_results_get(r1, "scope", "x", "final", &f1) == 0);
    CHECK(bs_results_get(r2, "scope", "x", "final", &f2) == 0);
    CHECK_CLOSE(bs_results_t_end(r1), 2.5, 0, 1e-12);
    CHECK_CLOSE(f1, damped(2.5), 0, 1e-5); /* the model's own rtol is 1e-8 */
    CHECK(f1 == f2);
    CHECK(bs_results_stats(r1)->steps == bs_results_stats(r2)->steps);
    bs_csv *c = bs_csv_read(bs_test_out("rerun", "scope.csv"));
    CHECK(bs_csv_rows(c) == 251);
    bs_csv_free(c);
    bs_results_free(r1);
    bs_results_free(r2);
    bs_model_free(m);
}

/* x' = x^2 from 1 blows up at t = 1: the run fails with CVODE's flag and
   the time, keeps the output so far under a .partial name, and leaves no
   complete-looking file behind. */
void test_engine_solver_failure(void)
{
    bs_results *r = NULL;
    int rc = bs_test_run("tests/models/engine_blowup.yaml", NULL, "blowup", &r);
    CHECK(rc == BS_E_SOLVER);
    CHECK(r && bs_results_partial(r));
    CHECK(r && bs_results_t_end(r) > 0.9 && bs_results_t_end(r) < 1.0);
    CHECK(access(bs_test_out("blowup", "sc.csv"), F_OK) != 0);
    CHECK(access(bs_test_out("blowup", "sc.partial.csv"), F_OK) == 0);
    bs_csv *c = bs_csv_read(bs_test_out("blowup", "sc.partial.csv"));
    CHECK(bs_csv_rows(c) > 90);
    for (int i = 0; i < bs_csv_rows(c); i += 10) { /* the part computed is right */
        double t = bs_csv_get(c, i, 0);
        CHECK_CLOSE(bs_csv_get(c, i, 1), 1 / (1 - t), 1e-4, 0);
    }
    bs_csv_free(c);
    bs_results_free(r);
}

/* A block that refuses to start (a psd whose record would begin after the
   end) is a model error that writes nothing and removes nothing: the
   earlier complete results in the directory stay. */
void test_engine_init_failure_keeps_files(void)
{
    CHECK(bs_test_run("models/example.yaml", NULL, "keep", NULL) == 0);
    CHECK(access(bs_test_out("keep", "scope.csv"), F_OK) == 0);
    int rc = bs_test_run("tests/models/engine_badpsd.yaml", NULL, "keep", NULL);
    CHECK(rc == BS_E_MODEL);
    CHECK(access(bs_test_out("keep", "scope.csv"), F_OK) == 0);
    CHECK(access(bs_test_out("keep", "scope.partial.csv"), F_OK) != 0);
    /* and a scope too big to hold is refused the same way, without a leak */
    bs_error err;
    bs_model *m = bs_test_load("tests/models/engine_long.yaml", NULL);
    if (!m)
        return;
    bs_run_options opt = bs_test_options("huge");
    opt.stop_time = 1e9;
    bs_results *r = NULL;
    CHECK(bs_model_run(m, &opt, &r, &err) == BS_E_MODEL);
    CHECK(strstr(err.message, "a recording of 100000000002 rows of 2 numbers would need "
                              "1.46 TiB") != NULL);
    CHECK(strstr(err.message, "simulation.memory_limit (4.00 GiB)") != NULL);
    /* 100000000002 rows x 2 x 8 bytes = 1490.12 GiB = 1.46 TiB */
    bs_results_free(r);
    bs_model_free(m);
}

/* Two sinks naming one file is an error before anything runs, not a
   silent overwrite: nothing is written. */
void test_engine_same_file(void)
{
    bs_model *m = bs_test_load("tests/models/engine_samefile.yaml", NULL);
    if (!m)
        return;
    bs_run_options opt = bs_test_options("same");
    bs_results *r = NULL;
    bs_error err;
    CHECK(bs_model_run(m, &opt, &r, &err) == BS_E_MODEL);
    CHECK_STR(err.message, "block 'b' (scope): output file 'same.csv' is also written by block "
                           "'a': give one of them another file name");
    CHECK(r && bs_results_partial(r) && bs_results_t_end(r) == 0);
    CHECK(access(bs_test_out("same", "same.csv"), F_OK) != 0);
    bs_results_free(r);
    bs_model_free(m);
    /* nor may two columns of one file share a name */
    m = bs_test_load("tests/models/engine_duplabel.yaml", NULL);
    if (!m)
        return;
    opt = bs_test_options("duplabel");
    r = NULL;
    CHECK(bs_model_run(m, &opt, &r, &err) == BS_E_MODEL);
    CHECK_STR(err.message, "block 'sc' (scope): signals 1 and 2 are both called 'c': give the "
                           "scope labels");
    CHECK(err.line == 5);
    bs_results_free(r);
    bs_model_free(m);
}

/* A stop time between output points still ends the recording: the last
   row is the stop time itself (0, 0.3, 0.6, 0.9, 1). */
void test_engine_stop_off_grid(void)
{
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/engine_offgrid.yaml", NULL, "offgrid", &r) == 0);
    bs_csv *c = bs_csv_read(bs_test_out("offgrid", "sc.csv"));
    CHECK(bs_csv_rows(c) == 5);
    CHECK_CLOSE(bs_csv_get(c, 4, 0), 1.0, 0, 0);
    CHECK_CLOSE(bs_csv_get(c, 3, 0), 0.9, 1e-15, 0);
    double final = NAN;
    CHECK(bs_results_get(r, "sc", "c", "final", &final) == 0);
    CHECK_CLOSE(final, 1.0, 0, 0);
    bs_csv_free(c);
    bs_results_free(r);
}

/* A value that is not a number stops the solver with the block named. */
void test_engine_not_a_number(void)
{
    bs_error err;
    bs_model *m = bs_test_load("tests/models/engine_nan.yaml", NULL);
    if (!m)
        return;
    bs_run_options opt = bs_test_options("nan");
    bs_results *r = NULL;
    CHECK(bs_model_run(m, &opt, &r, &err) == BS_E_SOLVER);
    CHECK(strstr(err.message, "CV_FIRST_RHSFUNC_ERR") != NULL);
    CHECK(strstr(err.message, "block 'ratio' gives a value that is not a finite number") != NULL);
    bs_results_free(r);
    bs_model_free(m);
}

/* ---- Files of earlier runs ----------------------------------------------------- */

/* The names in tmpdir/tag/, sorted, joined by spaces (static buffer). */
static const char *listing(const char *tag)
{
    static char text[4096];
    char *names[64];
    int n = 0;
    DIR *d = opendir(bs_test_out(tag, ""));
    for (struct dirent *e; d && n < 64 && (e = readdir(d)) != NULL;)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            names[n++] = strdup(e->d_name);
    if (d)
        closedir(d);
    for (int i = 1; i < n; i++)          /* insertion sort: a few names */
        for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char *t = names[j];
            names[j] = names[j - 1];
            names[j - 1] = t;
        }
    text[0] = 0;
    for (int i = 0; i < n; i++) {
        size_t len = strlen(text);
        snprintf(text + len, sizeof text - len, "%s%s", i ? " " : "", names[i]);
        free(names[i]);
    }
    return text;
}

/* One directory, three runs of x' = x^2 from 1 (1/(1 - t), which blows up
   at t = 1): to 0.5 (complete: sc.csv), to 2 (fails: sc.partial.csv, and
   the complete sc.csv of the first run is removed), to 0.5 again (sc.csv,
   and the stale partial file is removed).  After each, the directory
   holds exactly that one file: no temporary is left behind.  The rows
   are those of each run (51 to t = 0.5, last x = 2). */
void test_engine_stale_files(void)
{
    bs_model *m = bs_test_load("tests/models/engine_blowup.yaml", NULL);
    if (!m)
        return;
    const double stops[3] = {0.5, NAN, 0.5};
    const int codes[3] = {0, BS_E_SOLVER, 0};
    const char *files[3] = {"sc.csv", "sc.partial.csv", "sc.csv"};
    for (int i = 0; i < 3; i++) {
        bs_run_options opt = bs_test_options("stale");
        opt.stop_time = stops[i];
        bs_results *r = NULL;
        bs_error err;
        CHECK(bs_model_run(m, &opt, &r, &err) == codes[i]);
        CHECK_STR(listing("stale"), files[i]);
        bs_csv *c = bs_csv_read(bs_test_out("stale", files[i]));
        if (i != 1) {
            CHECK(bs_csv_rows(c) == 51);
            CHECK_CLOSE(bs_csv_get(c, 50, 1), 2.0, 1e-7, 0);
        } else {
            CHECK(bs_csv_rows(c) > 90);
        }
        bs_csv_free(c);
        bs_results_free(r);
    }
    bs_model_free(m);
}

/* ---- Simulation settings ----------------------------------------------------------- */

/* simulation.start = 2 (see the model): the grid starts there (1001 rows
   of 0.002 s by default), the integrators start there, a step before
   the start is already final, one after it switches at 3, a sine keeps
   its own time, the spectrum records [2, 4), and the steady window is
   the last quarter of [2, 4].  1e-9 absolute for the integrated
   polynomials (BDF is exact on them up to rounding and the tolerances). */
void test_engine_start_time(void)
{
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/engine_start.yaml", NULL, "start", &r) == 0);
    bs_csv *c = bs_csv_read(bs_test_out("start", "sc.csv"));
    CHECK(bs_csv_rows(c) == 1001);
    CHECK(bs_csv_cols(c) == 6);
    for (int i = 0; i < bs_csv_rows(c); i += 50) {
        double t = bs_csv_get(c, i, 0);
        CHECK_CLOSE(t, 2 + 0.002 * i, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(c, i, 1), t, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(c, i, 2), 1 + (t * t - 4) / 2, 0, 1e-9);
        CHECK_CLOSE(bs_csv_get(c, i, 3), 7, 0, 0);
        CHECK_CLOSE(bs_csv_get(c, i, 4), t > 3 ? t - 3 : 0, 0, 1e-9);
        CHECK_CLOSE(bs_csv_get(c, i, 5), sin(t), 0, 1e-12);
    }
    CHECK_CLOSE(bs_csv_get(c, 1000, 0), 4, 0, 1e-12);
    bs_csv_free(c);
    CHECK_CLOSE(bs_results_t_end(r), 4, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "min"), 2, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "amplitude"), 0.25, 0, 1e-12);   /* [3.5, 4] */
    CHECK_CLOSE(RESULT(r, "spectrum", "wave", "resolution_hz"), 0.5, 1e-15, 0);
    bs_results_free(r);
}

/* max_step bounds every step: x' = 1 over 10 s takes 10 steps unbounded
   (seen), and at least 10 / 0.05 = 200 with max_step 0.05, none of them
   longer (CVODE's last step is at most h). */
void test_engine_max_step(void)
{
    const char *const unlimited[] = {"h=0", NULL};
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/engine_max_step.yaml", NULL, "max_step", &r) == 0);
    const bs_solver_stats *st = r ? bs_results_stats(r) : NULL;
    CHECK(st && st->steps >= 200);
    CHECK(st && st->last_step > 0 && st->last_step <= 0.05 * (1 + 1e-12));
    CHECK_CLOSE(RESULT(r, "sc", "x", "final"), 10, 1e-9, 0);
    bs_results_free(r);
    CHECK(bs_test_run("tests/models/engine_max_step.yaml", unlimited, "max_step0", &r) == 0);
    st = r ? bs_results_stats(r) : NULL;
    CHECK(st && st->steps < 100);
    CHECK(st && st->last_step > 0.05);
    bs_results_free(r);
    /* max_steps: 10 steps between two output times, where 20 are needed */
    const char *const few[] = {"n=10", NULL};
    bs_model *m = bs_test_load("tests/models/engine_max_step.yaml", few);
    bs_run_options opt = bs_test_options("max_steps");
    bs_error err;
    CHECK(m && bs_model_run(m, &opt, &r, &err) == BS_E_SOLVER);
    CHECK(strstr(err.message, ": CV_TOO_MUCH_WORK: too many steps: raise simulation.max_steps") !=
          NULL);
    CHECK(r && bs_results_t_end(r) == 0);   /* not even the first output time after 0 */
    bs_results_free(r);
    bs_model_free(m);
}

/* A model without a simulation section runs with the README's defaults:
   start 0, stop 10, the grid (stop - start)/1000 = 0.01 (1001 rows), the
   steady window the last quarter (the clock's amplitude 1.25), and rtol
   1e-6: the oscillator within 1e-4 of its closed form (seen: 6e-6; rtol
   1e-3 would be 3e-3 off). */
void test_engine_defaults(void)
{
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/engine_defaults.yaml", NULL, "defaults", &r) == 0);
    CHECK_CLOSE(bs_results_t_end(r), 10, 0, 0);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "amplitude"), 1.25, 0, 1e-12);
    bs_csv *c = bs_csv_read(bs_test_out("defaults", "sc.csv"));
    CHECK(bs_csv_rows(c) == 1001);
    double worst = 0;
    for (int i = 0; i < bs_csv_rows(c); i++) {
        double t = bs_csv_get(c, i, 0);
        if (t != i * 0.01)
            bs_test_fail(__FILE__, __LINE__, "row %d: t = %.17g", i, t);
        worst = fmax(worst, fabs(bs_csv_get(c, i, 1) - damped(t)));
    }
    CHECK(worst <= 1e-4);
    bs_csv_free(c);
    bs_results_free(r);
}

/* steady_fraction sets the summary's window: for the clock over [0, 4]
   the window [4 - 4f, 4] holds t = 4 - 4f ... 4 on the 0.01 grid, so the
   amplitude is 4f/2 and the rms that of those points; f = 0.25 (the
   model's) and 0.6 (-p) give different numbers, and final, min and max
   do not move. */
void test_engine_steady_fraction(void)
{
    const double fractions[2] = {0.25, 0.6};
    for (int i = 0; i < 2; i++) {
        char frac[32];
        snprintf(frac, sizeof frac, "frac=%g", fractions[i]);
        const char *const ov[] = {frac, NULL};
        bs_results *r = NULL;
        CHECK(bs_test_run("tests/models/engine_steady.yaml", ov, "steady", &r) == 0);
        int first = (int)lround(400 * (1 - fractions[i])), n = 401 - first;
        double sq = 0;
        for (int k = first; k <= 400; k++)
            sq += (k / 100.0) * (k / 100.0);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "amplitude"), 2 * fractions[i], 0, 1e-12);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "rms"), sqrt(sq / n), 1e-12, 0);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "center"), 4 - 2 * fractions[i], 0, 1e-12);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "final"), 4, 0, 1e-12);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "min"), 0, 0, 1e-12);
        CHECK_CLOSE(RESULT(r, "sc", "clk", "max"), 4, 0, 1e-12);
        bs_results_free(r);
    }
}
