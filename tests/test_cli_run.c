/*
 * test_cli_run.c -- `blocksim run` and `blocksim check` as a user runs
 * them: --json read by a strict JSON reader (json_read.c) and every
 * documented field checked, -p, --stop-time, --stats, --out, the printed
 * schedule, and the exit statuses 1 (a file) and 2 (a model).
 *
 * The numbers come from closed forms: models/example.yaml is
 * m x'' + c x' + k x = 0 from x(0) = 1 (m = 1, c = 0.4, k = 4), solved
 * with rtol 1e-8, atol 1e-10, so its samples are within ~1e-8 of the
 * closed form; the tolerances below are 1e-6 absolute for values and
 * 1e-6 relative for spectra built from them.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "json_read.h"
#include "test.h"
#include "util.h"

static const double two_pi = 6.283185307179586476925286766559;

/* x(t) of models/example.yaml with damping c (m = 1, k = 4), x'(0) = 0. */
static double free_x(double c, double t)
{
    double sigma = c / 2, wd = sqrt(4 - sigma * sigma);
    return exp(-sigma * t) * (cos(wd * t) + sigma / wd * sin(wd * t));
}

/* tmpdir/name (static buffer, two in turn). */
static const char *tmp(const char *name)
{
    static char buf[2][2048];
    static int which;
    which ^= 1;
    snprintf(buf[which], sizeof buf[which], "%s/%s", bs_test_tmpdir, name);
    return buf[which];
}

/* The summary a scope must report for samples v[0..n) at t[0..n): final,
   min, max, and over the last `fraction` of the span the amplitude,
   center and rms (the definitions of the README and blocks/scope.c). */
typedef struct {
    double final, min, max, amplitude, center, rms;
} summary;

static summary summarize(const double *t, const double *v, int n, double fraction)
{
    summary s = {v[n - 1], INFINITY, -INFINITY, 0, 0, 0};
    double from = t[n - 1] - fraction * (t[n - 1] - t[0]) - 1e-9, lo = INFINITY, hi = -INFINITY,
           sq = 0;
    int in = 0;
    for (int i = 0; i < n; i++) {
        s.min = fmin(s.min, v[i]);
        s.max = fmax(s.max, v[i]);
        if (t[i] >= from) {
            lo = fmin(lo, v[i]);
            hi = fmax(hi, v[i]);
            sq += v[i] * v[i];
            in++;
        }
    }
    s.amplitude = (hi - lo) / 2;
    s.center = (hi + lo) / 2;
    s.rms = sqrt(sq / in);
    return s;
}

static void check_summary(const jv *signal, const summary *want, double tol, int line)
{
    static const char *const keys[] = {"final", "min", "max", "amplitude", "rms", "center"};
    const double values[] = {want->final, want->min, want->max, want->amplitude, want->rms,
                             want->center};
    if (!signal || signal->kind != JV_OBJECT || signal->n != 6) {
        bs_test_fail(__FILE__, line, "a scope signal must have the 6 keys of the README");
        return;
    }
    for (int k = 0; k < 6; k++) {
        double got = jv_number_at(signal, __FILE__, line, keys[k], (const char *)NULL);
        if (!(fabs(got - values[k]) <= tol * fmax(1, fabs(values[k]))))
            bs_test_fail(__FILE__, line, "%s = %.12g, want %.12g", keys[k], got, values[k]);
    }
}

/* The JSON's "files" of a block: exactly [path]. */
static void check_files(const jv *block, const char *path, int line)
{
    const jv *files = jv_get(block, "files");
    if (!files || files->kind != JV_ARRAY || files->n != 1 || files->items[0]->kind != JV_STRING ||
        strcmp(files->items[0]->string, path) != 0)
        bs_test_fail(__FILE__, line, "files must be [\"%s\"]", path);
}

/* The stats object: the README's keys (in its order), whole numbers but
   last_step and the solver's name, and what the dense solver -- `auto`
   picks it below 100 states -- implies: CVODE's own difference quotients,
   n right-hand sides per Jacobian for n states.  No event, root or
   restart in these models.  The structure's nonzeros lie between the
   partials that are not zero by construction (given) and n^2; its
   colours are `colours`: columns sharing a row cannot share a colour. */
static void check_stats(const jv *root, int n_states, int nonzeros, int colours, int line)
{
    static const char *const keys[] = {"steps", "rhs_evals", "rhs_evals_jacobian",
                                       "jacobian_evals", "linear_setups", "error_test_fails",
                                       "nonlinear_iters", "convergence_fails", "events",
                                       "root_evals", "restarts", "last_step", "linear_solver",
                                       "jacobian_nonzeros", "jacobian_colours"};
    const jv *stats = jv_get(root, "stats");
    if (!stats || stats->kind != JV_OBJECT || stats->n != 15) {
        bs_test_fail(__FILE__, line, "stats must be an object of the README's 15 keys");
        return;
    }
    for (int k = 0; k < 15; k++) {
        if (strcmp(stats->keys[k], keys[k]) != 0)
            bs_test_fail(__FILE__, line, "stats key %d is '%s', want '%s'", k, stats->keys[k],
                         keys[k]);
        if (k == 11 || k == 12)
            continue;
        double v = jv_number_at(stats, __FILE__, line, keys[k], (const char *)NULL);
        if (!(v >= 0 && v == floor(v)))
            bs_test_fail(__FILE__, line, "stats.%s = %g is not a count", keys[k], v);
    }
    double steps = JNUM(stats, "steps"), jac = JNUM(stats, "jacobian_evals");
    CHECK(steps > 0 && jac > 0);
    CHECK_STR(JSTR(stats, "linear_solver"), "dense");
    CHECK(JNUM(stats, "rhs_evals_jacobian") == n_states * jac);
    CHECK(JNUM(stats, "rhs_evals") >= steps);
    CHECK(JNUM(stats, "nonlinear_iters") >= steps);
    CHECK(JNUM(stats, "linear_setups") >= jac);
    CHECK(JNUM(stats, "last_step") > 0);
    CHECK(JNUM(stats, "events") == 0 && JNUM(stats, "root_evals") == 0 &&
          JNUM(stats, "restarts") == 0);
    double nz = JNUM(stats, "jacobian_nonzeros");
    CHECK(nz >= nonzeros && nz <= n_states * n_states);
    CHECK(JNUM(stats, "jacobian_colours") == colours);
}

/* ---- --json ---------------------------------------------------------------------- */

/* A complete run: every key of the README's object, the scope's values
   against the closed form on the 0.01 s grid, the spectrum's against
   direct DFT sums of the closed form's samples (100 Hz over [0, 10):
   the peak bin, the vertex through its neighbours' log densities, and
   mean_square = the mean of x^2, by Parseval). */
void test_cli_run_json(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run models/example.yaml --json --out '%s'", tmp("cli-json"));
    CHECK(bs_test_cli(args, "json") == 0);
    CHECK_STR(bs_test_text("json", "err"), "");
    jv *root = JPARSE(bs_test_text("json", "out"));
    if (!root)
        return;
    CHECK(root->kind == JV_OBJECT && root->n == 7);   /* no "error", no "stopped_by" */
    CHECK_STR(JSTR(root, "model"), "models/example.yaml");
    CHECK_STR(JSTR(root, "status"), "complete");
    CHECK(JNUM(root, "t_end") == 10);
    CHECK(jv_get(root, "error") == NULL);
    const jv *warnings = JKIND(root, JV_ARRAY, "warnings");
    CHECK(warnings && warnings->n == 0);
    const jv *events = JKIND(root, JV_ARRAY, "events");
    CHECK(events && events->n == 0);          /* no event in a free oscillator */
    CHECK(jv_get(root, "stopped_by") == NULL);
    const jv *blocks = JKIND(root, JV_OBJECT, "blocks");
    CHECK(blocks && blocks->n == 2);     /* the two blocks that report: scope, spectrum */

    const jv *scope = jv_get(blocks, "scope");
    CHECK_STR(JSTR(scope, "type"), "scope");
    check_files(scope, tmp("cli-json/scope.csv"), __LINE__);
    const jv *values = JKIND(scope, JV_OBJECT, "values");
    CHECK(values && values->n == 0);
    const jv *signals = JKIND(scope, JV_OBJECT, "signals");
    CHECK(signals && signals->n == 1);
    static double t[1001], x[1001];
    for (int i = 0; i <= 1000; i++) {
        t[i] = i * 0.01;
        x[i] = free_x(0.4, t[i]);
    }
    summary want = summarize(t, x, 1001, 0.25);
    check_summary(jv_get(signals, "x"), &want, 1e-6, __LINE__);

    const jv *spectrum = jv_get(blocks, "spectrum");
    CHECK_STR(JSTR(spectrum, "type"), "psd");
    check_files(spectrum, tmp("cli-json/spectrum.csv"), __LINE__);
    values = JKIND(spectrum, JV_OBJECT, "values");
    CHECK(values && values->n == 0);
    const jv *psd = jv_find(spectrum, "signals", "x", NULL);
    CHECK(psd && psd->kind == JV_OBJECT && psd->n == 7);
    double p[12], mean_x2 = 0;
    for (int k = 0; k < 1000; k++)
        mean_x2 += x[k] * x[k] / 1000;   /* the samples at k/100 s are the grid's */
    int peak = 1;
    for (int k = 0; k < 12; k++) {        /* 2 |X_k|^2 / (fs N), near the peak */
        double re = 0, im = 0;
        for (int i = 0; i < 1000; i++) {
            re += x[i] * cos(two_pi * (double)((k * i) % 1000) / 1000);
            im -= x[i] * sin(two_pi * (double)((k * i) % 1000) / 1000);
        }
        p[k] = 2 * (re * re + im * im) / (100.0 * 1000);
        if (k > 1 && p[k] > p[peak])
            peak = k;
    }
    CHECK(peak == 3);                     /* wd = 1.99 rad/s = 0.317 Hz: bin 3 of 0.1 Hz */
    double a = log(p[peak - 1]), b = log(p[peak]), g = log(p[peak + 1]);
    double vertex = 0.1 * (peak + 0.5 * (a - g) / (a - 2 * b + g));
    CHECK_CLOSE(JNUM(psd, "peak_hz"), 0.1 * peak, 1e-12, 0);
    CHECK_CLOSE(JNUM(psd, "peak_rad_s"), two_pi * 0.1 * peak, 1e-12, 0);
    CHECK_CLOSE(JNUM(psd, "peak_interp_hz"), vertex, 1e-6, 0);
    CHECK_CLOSE(JNUM(psd, "peak_interp_rad_s"), two_pi * vertex, 1e-6, 0);
    CHECK_CLOSE(JNUM(psd, "resolution_hz"), 0.1, 1e-12, 0);
    CHECK_CLOSE(JNUM(psd, "resolution_rad_s"), two_pi * 0.1, 1e-12, 0);
    CHECK_CLOSE(JNUM(psd, "mean_square"), mean_x2, 1e-6, 0);
    check_stats(root, 2, 3, 2, __LINE__);   /* v' on v and x, x' on v */
    jv_free(root);
}

/* A failed run: "status": "partial", "error" the solver's message, t_end
   the last output time reached, the partial file, exit status 1; the
   scope's values those of what was computed (x = 1/(1 - t) up to 0.99:
   the window [0.7425, 0.99] starts at the grid point 0.75). */
void test_cli_run_json_partial(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run tests/models/engine_blowup.yaml --json --out '%s'",
             tmp("cli-json-partial"));
    CHECK(bs_test_cli(args, "json_partial") == 1);
    jv *root = JPARSE(bs_test_text("json_partial", "out"));
    if (!root)
        return;
    CHECK_STR(JSTR(root, "status"), "partial");
    CHECK(JNUM(root, "t_end") == 0.99);
    const char *error = JSTR(root, "error");
    CHECK(strncmp(error, "the solver failed at t = 0.99", 29) == 0);
    CHECK(strstr(error, ": CV_TOO_MUCH_WORK: ") != NULL);
    const jv *sc = jv_find(root, "blocks", "sc", NULL);
    check_files(sc, tmp("cli-json-partial/sc.partial.csv"), __LINE__);
    summary want = {.final = 1 / (1 - 0.99), .min = 1, .max = 1 / (1 - 0.99),
                    .amplitude = (100 - 4) / 2.0, .center = (100 + 4) / 2.0};
    double sq = 0;
    for (int i = 75; i <= 99; i++)
        sq += 1 / ((1 - i / 100.0) * (1 - i / 100.0));
    want.rms = sqrt(sq / 25);
    /* the solution's relative error grows as it nears the pole (seen: 6e-6
       at t = 0.99, the model's rtol being 1e-9): 2e-5; a window one sample
       off moves the rms by 2 % */
    check_summary(jv_find(sc, "signals", "x", NULL), &want, 2e-5, __LINE__);
    check_stats(root, 1, 1, 1, __LINE__);   /* x' = x^2 */
    jv_free(root);

    /* a block that refuses to start: the model's error with its mark, exit 2 */
    snprintf(args, sizeof args, "run tests/models/engine_badpsd.yaml --json --out '%s'",
             tmp("cli-json-badpsd"));
    CHECK(bs_test_cli(args, "json_badpsd") == 2);
    root = JPARSE(bs_test_text("json_badpsd", "out"));
    CHECK_STR(JSTR(root, "status"), "partial");
    CHECK(JNUM(root, "t_end") == 0);
    CHECK_STR(JSTR(root, "error"), "tests/models/engine_badpsd.yaml:7:3: block 'p' (psd): no "
                                   "samples to analyse: start 5 is not before the stop time 1");
    jv_free(root);
}

/* Values that are not finite are null (1/0 into a scope: final, min, max
   and rms are infinite, amplitude and center NaN), beside finite ones;
   the model's warning (a block wired to nothing) is in "warnings" with
   its mark, and on stderr. */
void test_cli_run_json_null(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run tests/models/cli_nonfinite.yaml --json --out '%s'",
             tmp("cli-json-null"));
    CHECK(bs_test_cli(args, "json_null") == 0);
    CHECK_STR(bs_test_text("json_null", "err"), "warning: tests/models/cli_nonfinite.yaml:10:3: "
              "block 'lonely' is connected to nothing\n");
    jv *root = JPARSE(bs_test_text("json_null", "out"));
    if (!root)
        return;
    CHECK_STR(JSTR(root, "status"), "complete");
    const jv *inv = jv_find(root, "blocks", "sc", "signals", "inv", NULL);
    CHECK(inv && inv->kind == JV_OBJECT && inv->n == 6);
    for (int k = 0; inv && k < inv->n; k++)
        if (inv->items[k]->kind != JV_NULL)
            bs_test_fail(__FILE__, __LINE__, "signals.inv.%s is not null", inv->keys[k]);
    CHECK(JNUM(root, "blocks", "sc", "signals", "one", "final") == 1);
    CHECK(JNUM(root, "blocks", "sc", "signals", "one", "amplitude") == 0);
    const jv *w = JKIND(root, JV_ARRAY, "warnings");
    CHECK(w && w->n == 1);
    CHECK_STR(w && w->n == 1 && w->items[0]->kind == JV_STRING ? w->items[0]->string : NULL,
              "tests/models/cli_nonfinite.yaml:10:3: block 'lonely' is connected to nothing");
    CHECK(JNUM(root, "stats", "steps") == 0);      /* no states: no solver */
    jv_free(root);
}

/* ---- Options ----------------------------------------------------------------------- */

/* -p and --stop-time on the command line: c = 3 m/2 = 1.5 to t = 2.5 gives the
   closed form with that damping (-0.074 at 2.5, where 0.4's is 0.099;
   0.051 at 1, against -0.26), 251 rows; --stats prints the same
   counters as --json has. */
void test_cli_run_options(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run models/example.yaml -p 'c=3*m/2' --param k=4 --stop-time "
             "2.5 --json --out '%s'", tmp("cli-opts"));   /* c: an expression of m, above it */
    CHECK(bs_test_cli(args, "opts") == 0);
    jv *root = JPARSE(bs_test_text("opts", "out"));
    CHECK(JNUM(root, "t_end") == 2.5);
    CHECK_CLOSE(JNUM(root, "blocks", "scope", "signals", "x", "final"), free_x(1.5, 2.5), 0,
                1e-6);
    double steps = JNUM(root, "stats", "steps");
    jv_free(root);
    bs_csv *c = bs_csv_read(tmp("cli-opts/scope.csv"));
    CHECK(bs_csv_rows(c) == 251);
    CHECK_CLOSE(bs_csv_get(c, 250, 0), 2.5, 0, 1e-12);
    CHECK_CLOSE(bs_csv_get(c, 100, 1), free_x(1.5, 1.0), 0, 1e-6);
    bs_csv_free(c);

    /* --stats in the text summary: the same run, the same counters */
    snprintf(args, sizeof args, "run models/example.yaml -p c=1.5 --stop-time 2.5 --stats "
             "--out '%s'", tmp("cli-opts"));
    CHECK(bs_test_cli(args, "opts_stats") == 0);
    const char *out = bs_test_text("opts_stats", "out");
    CHECK(strncmp(out, "models/example.yaml: complete, t = 2.5\n", 39) == 0);
    const char *line = strstr(out, "\nsolver statistics\n  steps ");
    CHECK(line != NULL);
    if (line)
        CHECK(strtod(line + strlen("\nsolver statistics\n  steps "), NULL) == steps);
    /* the text summary: per block its files, a header of keys and a row per
       signal, the numbers to 7 digits */
    const char *block = strstr(out, "\nscope 'scope'  -> ");
    CHECK(block != NULL);
    const char *row = block ? strstr(block, "\n  signal ") : NULL;
    char keys[6][32];
    CHECK(row && sscanf(row, " signal %31s %31s %31s %31s %31s %31s", keys[0], keys[1], keys[2],
                        keys[3], keys[4], keys[5]) == 6);
    static const char *const order[6] = {"final", "min", "max", "amplitude", "rms", "center"};
    for (int k = 0; row && k < 6; k++)
        CHECK_STR(keys[k], order[k]);
    const char *x = row ? strstr(row, "\n  x ") : NULL;
    double final = NAN;
    CHECK(x && sscanf(x, " x %lf", &final) == 1);
    CHECK_CLOSE(final, free_x(1.5, 2.5), 0, 1e-6);
    /* an override may use only the parameters above it (k is below c) */
    CHECK(bs_test_cli("run models/example.yaml -p 'c=3*k/8' --out /nonexistent", "opts_order") ==
          2);
    CHECK_STR(bs_test_text("opts_order", "err"), "models/example.yaml: parameter override "
              "c=3*k/8: unknown name 'k' (at character 3)\n");
    /* the value of a bad -p is refused before anything runs */
    snprintf(args, sizeof args, "run models/example.yaml -p m=0 --out '%s'", tmp("cli-opts-bad"));
    CHECK(bs_test_cli(args, "opts_bad") == 2);
    CHECK_STR(bs_test_text("opts_bad", "err"),
              "models/example.yaml:17:13: block 'spring', parameter 'gain': division by zero\n");
    struct stat st;
    CHECK(stat(tmp("cli-opts-bad"), &st) != 0);
}

/* check: "MODEL: ok", the header (7 blocks, 2 states -- the integrators
   -- and 5 signal values, one per output of the 5 blocks with one), and
   every block once, after every block that feeds it through a direct-
   feedthrough input; then the parameters and their values.  check -p
   changes the model checked. */
void test_cli_check_schedule(void)
{
    CHECK(bs_test_cli("check models/example.yaml", "check_schedule") == 0);
    char *text = strdup(bs_test_text("check_schedule", "out"));
    char *save = NULL, *line = strtok_r(text, "\n", &save);
    CHECK_STR(line, "models/example.yaml: ok");
    line = strtok_r(NULL, "\n", &save);
    CHECK_STR(line, "7 blocks, 2 continuous states, 5 signal values");
    static const char *const blocks[] = {"accel", "spring", "damper", "v", "x", "scope",
                                         "spectrum"};
    int position[7], n = 0;
    for (int i = 0; i < 7; i++)
        position[i] = -1;
    char scheduled[7][32];
    while ((line = strtok_r(NULL, "\n", &save)) != NULL && n < 7) {
        int k = 0;
        char name[32] = "", type[32] = "";
        if (sscanf(line, "%d %31s %31s", &k, name, type) != 3 || k != n + 1) {
            bs_test_fail(__FILE__, __LINE__, "schedule line %d: '%s'", n + 1, line);
            break;
        }
        snprintf(scheduled[n], sizeof scheduled[n], "%s", name);
        for (int i = 0; i < 7; i++)
            if (strcmp(blocks[i], name) == 0)
                position[i] = n;
        /* each input "port<-driver.port[w]": a feedthrough driver comes first */
        for (const char *in = strstr(line, "<-"); in; in = strstr(in + 2, "<-")) {
            char driver[32] = "";
            sscanf(in + 2, "%31[^.]", driver);
            const char *end = strpbrk(in + 2, ",\n");
            int through = !(strstr(in, "(no feedthrough)") &&
                            (!end || strstr(in, "(no feedthrough)") < end));
            int before = 0;
            for (int j = 0; j < n; j++)
                before |= strcmp(scheduled[j], driver) == 0;
            if (through && !before)
                bs_test_fail(__FILE__, __LINE__, "'%s' is scheduled before its driver '%s'",
                             name, driver);
        }
        int integrator = strcmp(type, "integrator") == 0;
        CHECK(integrator == (strstr(line, "(no feedthrough)  states: 1") != NULL));
        n++;
    }
    CHECK(n == 7);
    /* then the parameters, with their values */
    CHECK_STR(line, "3 parameters");
    static const char *const param_names[3] = {"m", "c", "k"};
    static const double param_values[3] = {1, 0.4, 4};
    for (int i = 0; i < 3; i++) {
        line = strtok_r(NULL, "\n", &save);
        char name[32] = "";
        double value = NAN;
        CHECK(line && sscanf(line, "%31s %lf", name, &value) == 2);
        CHECK_STR(name, param_names[i]);
        CHECK(value == param_values[i]);
    }
    CHECK(strtok_r(NULL, "\n", &save) == NULL);
    for (int i = 0; i < 7; i++)
        if (position[i] < 0)
            bs_test_fail(__FILE__, __LINE__, "block '%s' is not in the schedule", blocks[i]);
    free(text);
    /* check -p: the overridden model is the one checked */
    CHECK(bs_test_cli("check models/example.yaml -p m=0", "check_p") == 2);
    CHECK_STR(bs_test_text("check_p", "err"),
              "models/example.yaml:17:13: block 'spring', parameter 'gain': division by zero\n");
    CHECK_STR(bs_test_text("check_p", "out"), "");
    CHECK(bs_test_cli("check models/example.yaml -p m=2", "check_p2") == 0);
    CHECK(strncmp(bs_test_text("check_p2", "out"), "models/example.yaml: ok\n", 24) == 0);
}

/* ---- Exit status 1: files ----------------------------------------------------------------- */

/* An output directory that cannot be made (under a regular file), and a
   CSV that cannot be renamed into place (a directory holds its name):
   the run failed, exit status 1, the message says what and where. */
void test_cli_file_failure(void)
{
    FILE *f = fopen(tmp("plain-file"), "w");
    CHECK(f != NULL);
    if (f)
        fclose(f);
    char args[2048], want[2048];
    snprintf(args, sizeof args, "run models/example.yaml --out '%s/sub'", tmp("plain-file"));
    CHECK(bs_test_cli(args, "file_mkdir") == 1);
    snprintf(want, sizeof want, "models/example.yaml: cannot create output directory '%s/sub'\n",
             tmp("plain-file"));
    CHECK_STR(bs_test_text("file_mkdir", "err"), want);

    CHECK(mkdir(tmp("blocked"), 0777) == 0 && mkdir(tmp("blocked/scope.csv"), 0777) == 0 &&
          mkdir(tmp("blocked/scope.csv/keep"), 0777) == 0);
    snprintf(args, sizeof args, "run models/example.yaml --out '%s'", tmp("blocked"));
    CHECK(bs_test_cli(args, "file_rename") == 1);
    snprintf(want, sizeof want, "models/example.yaml:27:3: block 'scope' (scope): cannot rename "
             "into '%s/scope.csv': Is a directory\n", tmp("blocked"));
    CHECK_STR(bs_test_text("file_rename", "err"), want);
    struct stat st;          /* the other sink's file is whole, and no temporary is left */
    CHECK(stat(tmp("blocked/spectrum.csv"), &st) == 0);
    CHECK(stat(tmp("blocked/scope.csv/keep"), &st) == 0);
}

/* ---- The reader itself ---------------------------------------------------------------- */

/* The JSON reader the tests above rely on: what RFC 8259 allows it
   reads (escapes, surrogate pairs, exponents, nesting), what it does not
   it refuses -- so a writer that slipped would fail those tests. */
void test_cli_json_reader(void)
{
    jv *v = jv_parse(" {\"a\": [1, -2.5e-3, 0, true, false, null], \"b\": {\"c\": \"\\u00e9\\n"
                     "\\ud83d\\ude00\\\"\"}, \"\": 1E+2} ", NULL, 0);
    CHECK(v && v->kind == JV_OBJECT && v->n == 3);
    const jv *a = jv_get(v, "a");
    CHECK(a && a->kind == JV_ARRAY && a->n == 6);
    CHECK(jv_at(a, 1) && jv_at(a, 1)->number == -2.5e-3);
    CHECK(jv_at(a, 3) && jv_at(a, 3)->kind == JV_BOOL && jv_at(a, 3)->boolean == 1);
    CHECK(jv_at(a, 5) && jv_at(a, 5)->kind == JV_NULL);
    CHECK(jv_at(a, 6) == NULL);
    CHECK_STR(JSTR(v, "b", "c"), "\xc3\xa9\n\xf0\x9f\x98\x80\"");
    CHECK(JNUM(v, "") == 100);
    jv_free(v);
    static const char *const refused[] = {
        "", "{", "[1,]", "{\"a\": 1,}", "{\"a\": 1, \"a\": 2}", "NaN", "[nan]", "[Infinity]",
        "01", "1.", ".5", "-", "1e", "+1", "\"abc", "'a'", "{a: 1}", "[1] x", "[1][2]",
        "\"\\x\"", "\"\\ud800\"", "\"a\nb\"", "{\"a\" 1}", "tru", "[1 2]",
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        char err[128];
        v = jv_parse(refused[i], err, sizeof err);
        if (v || !err[0])
            bs_test_fail(__FILE__, __LINE__, "'%s' was read as JSON", refused[i]);
        jv_free(v);
    }
}

/* ---- Events -------------------------------------------------------------------------- */

/* "events" lists every event handled: a step at t = 0.5 is one time event
   (its block, no function, "time") and one solver restart; a step at the
   start time starts in its final value, so nothing happens -- no event,
   no restart. */
void test_cli_run_json_events(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run tests/models/blocks_step_corner.yaml --json --out '%s'",
             tmp("cli-events"));
    CHECK(bs_test_cli(args, "json_events") == 0);
    jv *root = JPARSE(bs_test_text("json_events", "out"));
    const jv *events = JKIND(root, JV_ARRAY, "events");
    CHECK(events && events->n == 1);
    const jv *e = jv_at(events, 0);
    CHECK(e && e->kind == JV_OBJECT && e->n == 4);
    CHECK(JNUM(e, "t") == 0.5);
    CHECK_STR(JSTR(e, "block"), "u");
    CHECK(JKIND(e, JV_NULL, "function") != NULL);
    CHECK_STR(JSTR(e, "direction"), "time");
    CHECK(JNUM(root, "stats", "events") == 1 && JNUM(root, "stats", "restarts") == 1);
    jv_free(root);
    snprintf(args, sizeof args, "run tests/models/blocks_lag.yaml --json --out '%s'",
             tmp("cli-events-t0"));
    CHECK(bs_test_cli(args, "json_events_t0") == 0);
    root = JPARSE(bs_test_text("json_events_t0", "out"));
    events = JKIND(root, JV_ARRAY, "events");
    CHECK(events && events->n == 0);
    CHECK(JNUM(root, "stats", "events") == 0 && JNUM(root, "stats", "restarts") == 0);
    jv_free(root);
}
