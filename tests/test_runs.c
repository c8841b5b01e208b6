/*
 * test_runs.c -- one model, many runs: runs on two threads at once equal
 * the same runs one after the other, bit for bit; ten thousand re-runs
 * with changed parameters neither leak nor grow; a diagram built by C
 * calls equals the same diagram read from YAML; results stay in memory
 * when the run writes no file.
 */
#include <malloc.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "test.h"
#include "util.h"

/* Under AddressSanitizer the heap is ASan's: ask its runtime (declared
   here, as gcc ships no header for it). */
#if defined(__SANITIZE_ADDRESS__)
#define ASAN_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ASAN_BUILD 1
#endif
#endif
#ifdef ASAN_BUILD
size_t __sanitizer_get_current_allocated_bytes(void);
#endif

/* Bytes the program holds on the heap now (ASan keeps its own count). */
static size_t heap_in_use(void)
{
#ifdef ASAN_BUILD
    return __sanitizer_get_current_allocated_bytes();
#else
    struct mallinfo2 mi = mallinfo2();
    return mi.uordblks + mi.hblkhd;
#endif
}

/* ---- Two threads ------------------------------------------------------------- */

typedef struct {
    const bs_model *m;
    bs_results *r;
    int rc;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    bs_error err;
    j->rc = bs_model_run(j->m, &opt, &j->r, &err);
    return NULL;
}

/* Tables and counters of two results must match bit for bit. */
static void check_identical(const bs_results *a, const bs_results *b)
{
    CHECK(bs_results_table_count(a) == bs_results_table_count(b));
    CHECK(bs_results_table_count(a) >= 2);  /* the scope and the PSD */
    for (int i = 0; i < bs_results_table_count(a) && i < bs_results_table_count(b); i++) {
        const bs_table *x = bs_results_table(a, i), *y = bs_results_table(b, i);
        CHECK(bs_table_rows(x) == bs_table_rows(y));
        CHECK(bs_table_columns(x) == bs_table_columns(y));
        CHECK(bs_table_rows(x) > 100);
        if (bs_table_rows(x) == bs_table_rows(y) && bs_table_columns(x) == bs_table_columns(y))
            CHECK(memcmp(bs_table_data(x), bs_table_data(y), (size_t)bs_table_rows(x) *
                         (size_t)bs_table_columns(x) * sizeof(double)) == 0);
    }
    CHECK(memcmp(bs_results_stats(a), bs_results_stats(b), sizeof(bs_solver_stats)) == 0);
}

/* models/example.yaml has a scope and a PSD (FFTW plans: its planner is
   not thread-safe, so the PSD block serialises planning). */
void test_runs_two_threads(void)
{
    bs_model *m = bs_test_load("models/example.yaml", NULL);
    if (!m)
        return;
    bs_error err;
    bs_override stiff = {"c", "1.5"};
    bs_model *m2 = bs_model_with_overrides(m, &stiff, 1, &err);
    CHECK(m2 != NULL);
    if (!m2) {
        bs_model_free(m);
        return;
    }
    /* one model twice, and two models of one diagram, at once */
    job par[3] = {{m, NULL, 0}, {m, NULL, 0}, {m2, NULL, 0}};
    pthread_t th[3];
    for (int i = 0; i < 3; i++)
        CHECK(pthread_create(&th[i], NULL, run_job, &par[i]) == 0);
    for (int i = 0; i < 3; i++)
        pthread_join(th[i], NULL);
    job seq[2] = {{m, NULL, 0}, {m2, NULL, 0}};
    run_job(&seq[0]);
    run_job(&seq[1]);
    for (int i = 0; i < 3; i++)
        CHECK(par[i].rc == 0);
    CHECK(seq[0].rc == 0 && seq[1].rc == 0);
    if (par[0].r && par[1].r && par[2].r && seq[0].r && seq[1].r) {
        check_identical(par[0].r, seq[0].r);
        check_identical(par[1].r, seq[0].r);
        check_identical(par[2].r, seq[1].r);
        /* and each is its own damping's run: x(10) of x'' + c x' + 4 x = 0
           from x(0) = 1 for c = 0.4 and c = 1.5 (0.079 and -3.7e-4; the
           model's rtol is 1e-8) */
        double f0 = NAN, f2 = NAN;
        CHECK(bs_results_get(par[0].r, "scope", "x", "final", &f0) == 0);
        CHECK(bs_results_get(par[2].r, "scope", "x", "final", &f2) == 0);
        for (int k = 0; k < 2; k++) {
            double sigma = k ? 0.75 : 0.2, wd = sqrt(4 - sigma * sigma);
            double want = exp(-10 * sigma) * (cos(10 * wd) + sigma / wd * sin(10 * wd));
            CHECK_CLOSE(k ? f2 : f0, want, 0, 1e-6);
        }
    }
    for (int i = 0; i < 3; i++)
        bs_results_free(par[i].r);
    bs_results_free(seq[0].r);
    bs_results_free(seq[1].r);
    bs_model_free(m2);
    bs_model_free(m);
}

/* ---- Ten thousand re-runs ---------------------------------------------------------- */

/* y = 1 - exp(-t/tau) for the lag 1/(tau s + 1) under a unit step. */
static int rerun(const bs_model *base, double tau, double *final)
{
    char text[40];
    snprintf(text, sizeof text, "%.17g", tau);
    bs_override ov = {"tau", text};
    bs_error err;
    bs_model *m = bs_model_with_overrides(base, &ov, 1, &err);
    if (!m)
        return -1;
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    opt.stop_time = 1;
    bs_results *r = NULL;
    int rc = bs_model_run(m, &opt, &r, &err);
    if (rc == 0 && bs_results_get(r, "sc", "lag", "final", final) != 0)
        rc = -1;
    bs_results_free(r);
    bs_model_free(m);
    return rc;
}

void test_runs_ten_thousand(void)
{
    bs_model *base = bs_test_load("tests/models/blocks_lag.yaml", NULL);
    if (!base)
        return;
    int failures = 0;
    double worst = 0, final;
    size_t after_warmup = 0;
    for (int i = 0; i < 10000; i++) {
        double tau = 0.2 + 0.8 * (i % 97) / 96.0;
        if (rerun(base, tau, &final) != 0)
            failures++;
        else
            worst = fmax(worst, fabs(final - (1 - exp(-1 / tau))));
        if (i == 99)
            after_warmup = heap_in_use();
    }
    size_t at_end = heap_in_use();
    CHECK(failures == 0);
    CHECK(worst < 1e-7);   /* the model's rtol is 1e-10: every run is a real run */
    /* no growth: what 9900 more runs hold beyond the first hundred */
    if (at_end > after_warmup + 16384)
        bs_test_fail(__FILE__, __LINE__, "the heap grew by %zu bytes over 9900 re-runs",
                     at_end - after_warmup);
    bs_model_free(base);
}

/* ---- Built from C calls ------------------------------------------------------------- */

/* The damped mass-spring of models/example.yaml, built by C calls: the
   same numbers as the file. */
void test_runs_diagram_from_c(void)
{
    bs_error err;
    bs_diagram *d = bs_diagram_new("built in C");
    int rc = 0;
    const char *params[][2] = {{"m", "1"}, {"c", "0.4"}, {"k", "4"}};
    for (int i = 0; i < 3 && !rc; i++)
        rc = bs_diagram_add_parameter(d, params[i][0], params[i][1], &err);
    const char *sim[][2] = {{"stop", "10"}, {"output_interval", "0.01"}, {"rtol", "1e-8"},
                            {"atol", "1e-10"}};
    for (int i = 0; i < 4 && !rc; i++)
        rc = bs_diagram_set_simulation(d, sim[i][0], sim[i][1], &err);
    const char *blocks[][2] = {{"accel", "sum"}, {"spring", "gain"}, {"damper", "gain"},
                               {"v", "integrator"}, {"x", "integrator"}, {"scope", "scope"}};
    for (int i = 0; i < 6 && !rc; i++)
        rc = bs_diagram_add_block(d, blocks[i][0], blocks[i][1], &err);
    const char *values[][3] = {{"accel", "signs", "\"--\""}, {"spring", "gain", "k/m"},
                               {"damper", "gain", "c/m"}, {"x", "x0", "1"}};
    for (int i = 0; i < 4 && !rc; i++)
        rc = bs_diagram_set_block_parameter(d, values[i][0], values[i][1], values[i][2], &err);
    const char *wires[][2] = {{"accel", "v"}, {"v", "x"}, {"v", "damper"}, {"x", "spring"},
                              {"x", "scope"}, {"spring", "accel.1"}, {"damper", "accel.2"}};
    for (int i = 0; i < 7 && !rc; i++)
        rc = bs_diagram_connect(d, wires[i][0], wires[i][1], &err);
    CHECK(rc == 0);
    bs_model *built = rc == 0 ? bs_model_build(d, NULL, 0, &err) : NULL;
    bs_diagram_free(d);                /* the model holds it */
    bs_model *read = bs_test_load("models/example.yaml", NULL);
    CHECK(built != NULL);
    if (built && read) {
        job a = {built, NULL, 0}, b = {read, NULL, 0};
        run_job(&a);
        run_job(&b);
        CHECK(a.rc == 0 && b.rc == 0);
        const bs_table *ta = a.r ? bs_results_find_table(a.r, "scope") : NULL;
        const bs_table *tb = b.r ? bs_results_find_table(b.r, "scope") : NULL;
        CHECK(ta && tb);
        if (ta && tb) {
            CHECK(bs_table_rows(ta) == 1001 && bs_table_rows(tb) == 1001);
            CHECK(bs_table_rows(ta) == bs_table_rows(tb) &&
                  memcmp(bs_table_data(ta), bs_table_data(tb),
                         (size_t)bs_table_rows(ta) * 2 * sizeof(double)) == 0);
            CHECK_STR(bs_table_label(ta, 1), "x");
            CHECK_STR(bs_table_unit(ta, 0), "s");
        }
        /* no file was written: results in memory only */
        CHECK(a.r && bs_results_file_count(a.r) == 0);
        bs_results_free(a.r);
        bs_results_free(b.r);
    }
    bs_model_free(built);
    bs_model_free(read);
}

/* A mistake in a C-built diagram is reported like one in a file. */
void test_runs_diagram_from_c_errors(void)
{
    bs_error err;
    bs_diagram *d = bs_diagram_new("built in C");
    CHECK(bs_diagram_add_block(d, "g", "gian", &err) == 0);  /* found at build time */
    CHECK(bs_diagram_set_block_parameter(d, "nothere", "gain", "2", &err) == BS_E_MODEL);
    CHECK_STR(err.message, "no block named 'nothere'");
    CHECK(bs_diagram_set_block_parameter(d, "g", "gain", "[1, 2", &err) == BS_E_MODEL);
    CHECK(strstr(err.message, "YAML syntax error") != NULL);
    bs_model *m = bs_model_build(d, NULL, 0, &err);
    CHECK(m == NULL);
    CHECK(strstr(err.message, "unknown block type 'gian' (did you mean 'gain'?)") != NULL);
    bs_model_free(m);
    bs_diagram_free(d);
}

/* A parameter with a range: its value, range, unit and doc through the
   API; an override may leave the range (a sweep past a slider's end),
   the file's own value may not (tests/bad/param_range.yaml). */
void test_runs_parameter_ranges(void)
{
    bs_error err;
    const char *text = "parameters:\n"
                       "  k: {value: 4, min: 1, max: 10, unit: N/m}\n"
                       "  c: {value: 0.4, min: 0, max: k/2, unit: \"N s/m\", doc: damping}\n"
                       "  m: 2\n"
                       "blocks:\n  g: {type: gain, gain: k*c/m}\n  u: {type: constant}\n"
                       "  s: {type: scope}\n"
                       "connections:\n  - {from: u, to: g}\n  - {from: g, to: s}\n";
    bs_diagram *d = bs_diagram_parse("ranges.yaml", text, strlen(text), &err);
    CHECK(d != NULL);
    if (!d)
        return;
    bs_model *m = bs_model_build(d, NULL, 0, &err);
    CHECK(m != NULL);
    if (m) {
        double v = NAN, lo = NAN, hi = NAN;
        const char *unit = NULL, *doc = NULL;
        CHECK(bs_model_parameter_info(m, 1, &v, &lo, &hi, &unit, &doc) == 0);
        CHECK(v == 0.4 && lo == 0 && hi == 2);    /* max k/2 evaluated: 2 */
        CHECK_STR(unit, "N s/m");
        CHECK_STR(doc, "damping");
        CHECK(bs_model_parameter_info(m, 2, &v, &lo, &hi, &unit, &doc) == 0);
        CHECK(v == 2 && isnan(lo) && isnan(hi) && unit == NULL && doc == NULL);
        CHECK(bs_model_parameter_info(m, 3, &v, NULL, NULL, NULL, NULL) == -1);
        CHECK_STR(bs_diagram_parameter_expression(d, 0), "4");   /* the form's value */
        CHECK_STR(bs_diagram_parameter_expression(d, 2), "2");   /* the plain form */
        CHECK(bs_diagram_parameter_expression(d, 3) == NULL);
        const double *g = bs_model_block_numbers(m, "g", "gain", NULL, NULL);
        CHECK(g && *g == 4 * 0.4 / 2);
        bs_override wide = {"k", "20"};           /* past the range: allowed */
        bs_model *m2 = bs_model_with_overrides(m, &wide, 1, &err);
        CHECK(m2 != NULL);
        if (m2) {
            g = bs_model_block_numbers(m2, "g", "gain", NULL, NULL);
            CHECK(g && *g == 20 * 0.4 / 2);
            CHECK(bs_model_parameter_info(m2, 1, NULL, NULL, &hi, NULL, NULL) == 0 && hi == 10);
        }
        bs_model_free(m2);
    }
    bs_model_free(m);
    bs_diagram_free(d);
}
