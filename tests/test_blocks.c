/*
 * test_blocks.c -- the library blocks against analytic truth.
 *
 * Each test runs one model from tests/models/blocks_*.yaml (solved with
 * rtol 1e-10, atol 1e-12) and compares the scope's CSV with a closed form
 * at chosen times on the 0.01 output grid.  Tolerances are absolute and
 * stated per test: 1e-7 for anything the solver integrates, 1e-9 where
 * the solution is piecewise linear (which BDF reproduces exactly up to
 * round-off), and 1e-12 for purely algebraic signals.  The last test
 * loads malformed models and checks each block's exact message and mark.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "test.h"
#include "util.h"

/* ---- Helpers -------------------------------------------------------------- */

/* Run tests/models/<name>.yaml and read back its scope sc.csv (NULL, and a
   test failure, if either fails). */
static bs_csv *run_model(const char *name, const char *const *overrides, const char *tag)
{
    char model[256];
    snprintf(model, sizeof model, "tests/models/%s.yaml", name);
    int rc = bs_test_run(model, overrides, tag, NULL);
    if (rc != 0) {
        bs_test_fail(__FILE__, __LINE__, "%s: run returned %d", model, rc);
        return NULL;
    }
    return bs_csv_read(bs_test_out(tag, "sc.csv"));
}

/* Column `name` at time t; NAN (and a failure naming it) if it is absent. */
static double at(const bs_csv *c, const char *name, double t)
{
    int col = bs_csv_col(c, name);
    if (col < 0) {
        bs_test_fail(__FILE__, __LINE__, "no column \"%s\" in sc.csv", name);
        return NAN;
    }
    return bs_csv_at(c, col, t);
}

/* Free response of m x'' + c x' + k x = 0 with m = 1, c = 0.4, k = 4,
   x(0) = 1, x'(0) = 0: wn = 2, zeta = 0.1, sigma = zeta wn = 0.2,
   wd = wn sqrt(1 - zeta^2). */
static double spring_x(double t)
{
    double sigma = 0.2, wd = 2.0 * sqrt(0.99);
    return exp(-sigma * t) * (cos(wd * t) + sigma / wd * sin(wd * t));
}

static double spring_v(double t)
{
    double sigma = 0.2, wd = 2.0 * sqrt(0.99);
    return -(4.0 / wd) * exp(-sigma * t) * sin(wd * t);
}

/* ---- Sources and integrators ----------------------------------------------- */

/* integral of 2.5 is 2.5 t; of sin 2t is (1 - cos 2t)/2; of t is t^2/2.
   Tolerance 1e-7 absolute. */
void test_blocks_integrate(void)
{
    bs_csv *c = run_model("blocks_integrate", NULL, "blocks_integrate");
    if (!c)
        return;
    const double times[] = {0, 0.5, 1, 2.5, 3.14, 5};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i];
        CHECK_CLOSE(at(c, "int_c", t), 2.5 * t, 0, 1e-7);
        CHECK_CLOSE(at(c, "int_s", t), (1 - cos(2 * t)) / 2, 0, 1e-7);
        CHECK_CLOSE(at(c, "int_t", t), t * t / 2, 0, 1e-7);
    }
    bs_csv_free(c);
}

/* A step from 0.5 to 2 at t = 0.5 into an integrator: 0.5 t before the
   corner, 0.25 + 2 (t - 0.5) after.  The engine stops exactly at the
   event, so the corner is sharp: 1e-9 absolute at 0.5 and 0.51.  The
   step itself is exact (its values are copied): final at and after 0.5. */
void test_blocks_step_corner(void)
{
    bs_csv *c = run_model("blocks_step_corner", NULL, "blocks_step_corner");
    if (!c)
        return;
    CHECK_CLOSE(at(c, "u", 0.0), 0.5, 0, 0);
    CHECK_CLOSE(at(c, "u", 0.49), 0.5, 0, 0);
    CHECK_CLOSE(at(c, "u", 0.5), 2.0, 0, 0);
    CHECK_CLOSE(at(c, "u", 0.51), 2.0, 0, 0);
    CHECK_CLOSE(at(c, "ramp", 0.25), 0.125, 0, 1e-9);
    CHECK_CLOSE(at(c, "ramp", 0.49), 0.245, 0, 1e-9);
    CHECK_CLOSE(at(c, "ramp", 0.5), 0.25, 0, 1e-9);
    CHECK_CLOSE(at(c, "ramp", 0.51), 0.27, 0, 1e-9);
    CHECK_CLOSE(at(c, "ramp", 1.0), 1.25, 0, 1e-9);
    bs_csv_free(c);
}

/* ---- Transfer functions ------------------------------------------------------ */

/* 1/(tau s + 1), unit step at 0: 1 - exp(-t/tau), tau = 0.5.  1e-7 absolute. */
void test_blocks_lag(void)
{
    bs_csv *c = run_model("blocks_lag", NULL, "blocks_lag");
    if (!c)
        return;
    const double times[] = {0, 0.1, 0.5, 1, 2, 4};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        CHECK_CLOSE(at(c, "lag", times[i]), 1 - exp(-times[i] / 0.5), 0, 1e-7);
    bs_csv_free(c);
}

/* The same model with -p tau=0.25: 1 - exp(-4 t).  1e-7 absolute; at
   t = 0.5 the two taus differ by 0.23, so the override cannot pass by
   accident. */
void test_blocks_override(void)
{
    const char *const overrides[] = {"tau=0.25", NULL};
    bs_csv *c = run_model("blocks_lag", overrides, "blocks_override");
    if (!c)
        return;
    const double times[] = {0, 0.1, 0.25, 0.5, 1, 2};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        CHECK_CLOSE(at(c, "lag", times[i]), 1 - exp(-times[i] / 0.25), 0, 1e-7);
    bs_csv_free(c);
    /* the last override of a name wins: in one list, and over the base
       model's in bs_model_with_overrides (tau = 1: 1 - exp(-t)) */
    const char *const twice[] = {"tau=3", "tau=0.25", NULL};
    bs_model *base = bs_test_load("tests/models/blocks_lag.yaml", twice);
    double tau = NAN;
    CHECK(base && bs_model_parameter(base, "tau", &tau) == 0 && tau == 0.25);
    bs_override one = {"tau", "1"};
    bs_error err;
    bs_model *m = base ? bs_model_with_overrides(base, &one, 1, &err) : NULL;
    CHECK(m && bs_model_parameter(m, "tau", &tau) == 0 && tau == 1);
    bs_run_options opt = bs_test_options("blocks_override_again");
    bs_results *r = NULL;
    CHECK(m && bs_model_run(m, &opt, &r, &err) == 0);
    CHECK_CLOSE(RESULT(r, "sc", "lag", "final"), 1 - exp(-4.0), 0, 1e-7);
    bs_results_free(r);
    bs_model_free(m);
    bs_model_free(base);
}

/* (s + 2)/(s + 1), unit step at 0: 2 - exp(-t), so 1 at t = 0 through the
   feedthrough.  1e-7 absolute. */
void test_blocks_proper_tf(void)
{
    bs_csv *c = run_model("blocks_proper_tf", NULL, "blocks_proper_tf");
    if (!c)
        return;
    const double times[] = {0, 0.01, 0.5, 1, 2, 4};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        CHECK_CLOSE(at(c, "g", times[i]), 2 - exp(-times[i]), 0, 1e-7);
    bs_csv_free(c);
}

/* Denominators that are not monic, and initial states (the model's
   comment derives each closed form).  1e-7 absolute, as for every
   integrated signal; y(0) of g1 is b0/a0 = 1/2 through the feedthrough
   alone (b0 not divided by a0 would give 2, a0 forgotten in the lag 3/2). */
void test_blocks_tf_nonmonic(void)
{
    bs_csv *c = run_model("blocks_tf_nonmonic", NULL, "blocks_tf_nonmonic");
    if (!c)
        return;
    CHECK(bs_csv_rows(c) == 401);
    const double times[] = {0, 0.01, 0.5, 1, 2, 4};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i];
        CHECK_CLOSE(at(c, "g1", t), 0.5 + (1 - exp(-t / 2)), 0, 1e-7);
        CHECK_CLOSE(at(c, "g2", t), 2 - 3 * exp(-t / 2) + exp(-t), 0, 1e-7);
        CHECK_CLOSE(at(c, "g3", t), 2 * (2 * exp(-t) - exp(-2 * t)), 0, 1e-7);
        CHECK_CLOSE(at(c, "g4", t), 3 * exp(-t), 0, 1e-7);
    }
    bs_csv_free(c);
}

/* ---- The mass-spring three ways ----------------------------------------------- */

/* Integrators, gains and a sum: x and v against the free response.
   1e-7 absolute. */
void test_blocks_mass_spring(void)
{
    bs_csv *c = run_model("blocks_mass_spring", NULL, "blocks_mass_spring");
    if (!c)
        return;
    const double times[] = {0, 0.5, 1, 2, 3.7, 5, 10};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        CHECK_CLOSE(at(c, "x", times[i]), spring_x(times[i]), 0, 1e-7);
        CHECK_CLOSE(at(c, "v", times[i]), spring_v(times[i]), 0, 1e-7);
    }
    bs_csv_free(c);
}

/* k/(m s^2 + c s + k), unit step from rest: 1 - spring_x(t).  1e-7 absolute. */
void test_blocks_mass_spring_tf(void)
{
    bs_csv *c = run_model("blocks_mass_spring_tf", NULL, "blocks_mass_spring_tf");
    if (!c)
        return;
    const double times[] = {0, 0.5, 1, 2, 3.7, 5, 10};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        CHECK_CLOSE(at(c, "plant", times[i]), 1 - spring_x(times[i]), 0, 1e-7);
    bs_csv_free(c);
}

/* state_space with x0 = [1, 0], zero input, C = I: (x, v) free response.
   1e-7 absolute. */
void test_blocks_mass_spring_ss(void)
{
    bs_csv *c = run_model("blocks_mass_spring_ss", NULL, "blocks_mass_spring_ss");
    if (!c)
        return;
    const double times[] = {0, 0.5, 1, 2, 3.7, 5, 10};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        CHECK_CLOSE(at(c, "ss[1]", times[i]), spring_x(times[i]), 0, 1e-7);
        CHECK_CLOSE(at(c, "ss[2]", times[i]), spring_v(times[i]), 0, 1e-7);
    }
    bs_csv_free(c);
}

/* ---- Vectors ----------------------------------------------------------------- */

/* Integrators of width 3 and 2 (x0 per element, and one x0 for all) and
   a width-2 integrator in feedback through a diagonal gain: each element
   its own closed form (the model's comment), and one through a scalar
   gain.  1e-7 absolute. */
void test_blocks_vector_integrator(void)
{
    bs_csv *c = run_model("blocks_vector_integrator", NULL, "blocks_vector_integrator");
    if (!c)
        return;
    CHECK(bs_csv_cols(c) == 1 + 3 + 2 + 2 + 2);
    CHECK(bs_csv_rows(c) == 201);
    const double times[] = {0, 0.37, 1, 2};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i];
        CHECK_CLOSE(at(c, "ramp[1]", t), 1 + t, 0, 1e-7);
        CHECK_CLOSE(at(c, "ramp[2]", t), 2 - t, 0, 1e-7);
        CHECK_CLOSE(at(c, "ramp[3]", t), 3 + 0.5 * t, 0, 1e-7);
        CHECK_CLOSE(at(c, "fan[1]", t), 5 + 2 * t, 0, 1e-7);
        CHECK_CLOSE(at(c, "fan[2]", t), 5 + 3 * t, 0, 1e-7);
        CHECK_CLOSE(at(c, "decay[1]", t), exp(-t), 0, 1e-7);
        CHECK_CLOSE(at(c, "decay[2]", t), -2 * exp(-2 * t), 0, 1e-7);
        CHECK_CLOSE(at(c, "shrink[1]", t), 2 * exp(-t / 2), 0, 1e-7);
        CHECK_CLOSE(at(c, "shrink[2]", t), -4 * exp(-t / 2), 0, 1e-7);
    }
    bs_csv_free(c);
}

/* ---- Math and routing ----------------------------------------------------------- */

/* Sums and products (see the model's comment).  Algebraic signals: 1e-12
   absolute; the integrated ramp: 1e-7. */
void test_blocks_sum_product(void)
{
    bs_csv *c = run_model("blocks_sum_product", NULL, "blocks_sum_product");
    if (!c)
        return;
    const double times[] = {0, 0.5, 1, 2};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i], sn = 1 + 2 * sin(3 * t + 0.5);
        CHECK_CLOSE(at(c, "s1[1]", t), -2, 0, 1e-12);
        CHECK_CLOSE(at(c, "s1[2]", t), -1, 0, 1e-12);
        CHECK_CLOSE(at(c, "s1[3]", t), 0, 0, 1e-12);
        CHECK_CLOSE(at(c, "s2", t), sn - t, 0, 1e-12);
        CHECK_CLOSE(at(c, "p1[1]", t), 0.5, 0, 1e-12);
        CHECK_CLOSE(at(c, "p1[2]", t), 1.0, 0, 1e-12);
        CHECK_CLOSE(at(c, "p1[3]", t), 1.5, 0, 1e-12);
        CHECK_CLOSE(at(c, "p2", t), t * sn / 2, 0, 1e-12);
        CHECK_CLOSE(at(c, "p3[1]", t), 1.0, 0, 1e-12);
        CHECK_CLOSE(at(c, "p3[2]", t), 0.5, 0, 1e-12);
        CHECK_CLOSE(at(c, "p3[3]", t), 1.0 / 3.0, 0, 1e-12);
        CHECK_CLOSE(at(c, "ramp", t), t * t / 2, 0, 1e-7);
    }
    bs_csv_free(c);
}

/* mux [t; 5 6; sin t], then demux by widths [1, 2, 1] and into halves:
   every piece is the element it came from.  Algebraic: 1e-12 absolute;
   the integrator that keeps the solver busy: 1e-7. */
void test_blocks_mux_demux(void)
{
    bs_csv *c = run_model("blocks_mux_demux", NULL, "blocks_mux_demux");
    if (!c)
        return;
    CHECK(bs_csv_cols(c) == 1 + 4 + 4 + 4 + 1);
    const double times[] = {0, 0.3, 1, 2};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        double t = times[i], s = sin(t);
        CHECK_CLOSE(at(c, "mx[1]", t), t, 0, 1e-12);
        CHECK_CLOSE(at(c, "mx[2]", t), 5, 0, 1e-12);
        CHECK_CLOSE(at(c, "mx[3]", t), 6, 0, 1e-12);
        CHECK_CLOSE(at(c, "mx[4]", t), s, 0, 1e-12);
        CHECK_CLOSE(at(c, "dm.out1", t), t, 0, 1e-12);
        CHECK_CLOSE(at(c, "dm.out2[1]", t), 5, 0, 1e-12);
        CHECK_CLOSE(at(c, "dm.out2[2]", t), 6, 0, 1e-12);
        CHECK_CLOSE(at(c, "dm.out3", t), s, 0, 1e-12);
        CHECK_CLOSE(at(c, "de.out1[1]", t), t, 0, 1e-12);
        CHECK_CLOSE(at(c, "de.out1[2]", t), 5, 0, 1e-12);
        CHECK_CLOSE(at(c, "de.out2[1]", t), 6, 0, 1e-12);
        CHECK_CLOSE(at(c, "de.out2[2]", t), s, 0, 1e-12);
        CHECK_CLOSE(at(c, "it", t), t, 0, 1e-7);
    }
    bs_csv_free(c);
}

/* ---- Parameter checks ------------------------------------------------------------ */

/* Load a malformed model; it must fail at line:column with this message. */
static void expect_load_error(const char *name, int line, int column, const char *message)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/models/%s.yaml", bs_test_srcdir, name);
    bs_error err;
    bs_error_clear(&err);
    bs_model *m = bs_model_load(path, NULL, 0, &err);
    if (m) {
        bs_test_fail(__FILE__, __LINE__, "%s loaded, but should fail", name);
        bs_model_free(m);
        return;
    }
    if (err.line != line || err.column != column || strcmp(err.message, message) != 0)
        bs_test_fail(__FILE__, __LINE__, "%s: got %d:%d: %s\n  want %d:%d: %s", name,
                     err.line, err.column, err.message, line, column, message);
}

void test_blocks_bad_params(void)
{
    expect_load_error("blocks_bad_tf", 10, 10,
                      "block 'g' (transfer_function): improper transfer function: "
                      "numerator degree 3 exceeds denominator degree 2");
    expect_load_error("blocks_bad_sum", 12, 12,
                      "block 'total' (sum): signs: '*' is not '+', '-' or '|'");
    expect_load_error("blocks_bad_ss", 11, 8,
                      "block 'ss' (state_space): B is 3x1 but A is 2x2: B needs 2 rows");
}
