/*
 * test_sweep.c -- `blocksim sweep`, run as a program: values, ties and
 * the Cartesian product; metrics against the closed form of a driven
 * oscillator; --jobs and --shard/--merge giving the same table; bad
 * arguments refused (status 2) before anything runs.
 *
 * The model (tests/models/sweep_oscillator.yaml) is m x'' + c x' + k x =
 * A sin(w t): its steady amplitude is A / sqrt((k - m w^2)^2 + (c w)^2),
 * which the scope's sampled amplitude meets within 1e-4 relative (the
 * model's comment gives the error budget).
 */
#define _DEFAULT_SOURCE        /* realpath */

#include <dirent.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "json_read.h"
#include "test.h"
#include "util.h"

#define MODEL "tests/models/sweep_oscillator.yaml"

/* tmpdir/name (static buffer; one at a time) */
static const char *tmp_path(const char *name)
{
    static char buf[2][2048];
    static int which;
    which ^= 1;
    snprintf(buf[which], sizeof buf[which], "%s/%s", bs_test_tmpdir, name);
    return buf[which];
}

/* The whole of a file (malloc'd, NUL-terminated), or NULL. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    int ch;
    while ((ch = fgetc(f)) != EOF) {
        if (n + 1 >= cap) {
            cap = cap ? 2 * cap : 4096;
            buf = realloc(buf, cap);
        }
        buf[n++] = (char)ch;
    }
    fclose(f);
    if (!buf)
        buf = calloc(1, 1);
    else
        buf[n] = 0;
    return buf;
}

static int contains(const char *path, const char *needle)
{
    char *text = slurp(path);
    int found = text && strstr(text, needle);
    if (!found)
        fprintf(stderr, "    %s does not contain \"%s\"%s%s\n", path, needle,
                text ? ":\n" : "", text ? text : "");
    free(text);
    return found;
}

static int same_file(const char *a, const char *b)
{
    char *x = slurp(a), *y = slurp(b);
    int same = x && y && strcmp(x, y) == 0;
    if (!same)
        fprintf(stderr, "    %s and %s differ\n", a, b);
    free(x);
    free(y);
    return same;
}

static double steady_amplitude(double m, double c, double k, double A, double w)
{
    return A / hypot(k - m * w * w, c * w);
}

/* c over a list: the table's columns, and amplitudes from the closed form. */
void test_sweep_closed_form(void)
{
    char args[2048];
    snprintf(args, sizeof args, "sweep " MODEL " --param c=0.5,1,2 --metric amplitude:position "
             "--metric peak:position --metric final:both.v --csv '%s'", tmp_path("closed.csv"));
    CHECK(bs_test_cli(args, "closed") == 0);
    bs_csv *t = bs_csv_read(tmp_path("closed.csv"));
    if (!t)
        return;
    CHECK(bs_csv_cols(t) == 7);
    CHECK_STR(bs_csv_name(t, 0), "index");
    CHECK_STR(bs_csv_name(t, 1), "variants");
    CHECK_STR(bs_csv_name(t, 2), "c");
    CHECK_STR(bs_csv_name(t, 3), "amplitude:position");
    CHECK_STR(bs_csv_name(t, 4), "peak:position");
    CHECK_STR(bs_csv_name(t, 5), "final:both.v");
    CHECK_STR(bs_csv_name(t, 6), "status");
    CHECK(bs_csv_rows(t) == 3);
    const double c[] = {0.5, 1, 2};
    for (int i = 0; i < 3 && i < bs_csv_rows(t); i++) {
        CHECK(bs_csv_get(t, i, 0) == i);
        CHECK(bs_csv_get(t, i, 1) == 3);
        CHECK(bs_csv_get(t, i, 2) == c[i]);
        CHECK_CLOSE(bs_csv_get(t, i, 3), steady_amplitude(1, c[i], 4, 1, 3), 1e-4, 0);
    }
    bs_csv_free(t);
    /* peak is max(|min|, |max|) and final the last value, as the run reports them */
    bs_results *r = NULL;
    const char *const ov[] = {"c=1", NULL};
    CHECK(bs_test_run(MODEL, ov, "sweep_c1", &r) == 0);
    double lo = NAN, hi = NAN, v = NAN;
    CHECK(bs_results_get(r, "position", "x", "min", &lo) == 0);
    CHECK(bs_results_get(r, "position", "x", "max", &hi) == 0);
    CHECK(bs_results_get(r, "both", "v", "final", &v) == 0);
    bs_results_free(r);
    t = bs_csv_read(tmp_path("closed.csv"));
    CHECK(bs_csv_get(t, 1, 4) == fmax(fabs(lo), fabs(hi)));
    CHECK(bs_csv_get(t, 1, 5) == v);
    bs_csv_free(t);
    CHECK(contains(tmp_path("closed.out"), "complete"));
}

/* Ranges end exactly on their stop; linspace has its count. */
void test_sweep_ranges(void)
{
    char args[2048];
    snprintf(args, sizeof args, "sweep " MODEL " --param c=0.1:0.1:0.3 --param 'A=linspace(1,2,5)' "
             "--metric final:position --stop-time 0.5 --csv '%s'", tmp_path("ranges.csv"));
    CHECK(bs_test_cli(args, "ranges") == 0);
    bs_csv *t = bs_csv_read(tmp_path("ranges.csv"));
    if (!t)
        return;
    CHECK(bs_csv_rows(t) == 15);
    /* the first --param varies slowest */
    CHECK(bs_csv_get(t, 0, 2) == 0.1 && bs_csv_get(t, 0, 3) == 1.0);
    CHECK(bs_csv_get(t, 1, 2) == 0.1 && bs_csv_get(t, 1, 3) == 1.25);
    CHECK(bs_csv_get(t, 4, 3) == 2.0);
    CHECK(bs_csv_get(t, 5, 2) == 0.2);
    CHECK(bs_csv_get(t, 14, 2) == 0.3 && bs_csv_get(t, 14, 3) == 2.0);
    bs_csv_free(t);
    /* a descending range, and one value */
    snprintf(args, sizeof args, "sweep " MODEL " --param c=2:-0.5:1 --param A=3:1:3 "
             "--metric final:position --stop-time 0.5 --csv '%s'", tmp_path("down.csv"));
    CHECK(bs_test_cli(args, "down") == 0);
    t = bs_csv_read(tmp_path("down.csv"));
    CHECK(bs_csv_rows(t) == 3);
    CHECK(bs_csv_get(t, 2, 2) == 1.0);
    bs_csv_free(t);
}

/* Two swept parameters and a tie: k = 2 + 2 A in every variant. */
void test_sweep_product_and_tie(void)
{
    char args[2048];
    snprintf(args, sizeof args, "sweep " MODEL " --param c=1,2 --tie k=2+2*A --param A=1,2,3 "
             "--metric amplitude:position --json --csv '%s'", tmp_path("tie.csv"));
    CHECK(bs_test_cli(args, "tie") == 0);
    bs_csv *t = bs_csv_read(tmp_path("tie.csv"));
    if (!t)
        return;
    CHECK_STR(bs_csv_name(t, 2), "c");
    CHECK_STR(bs_csv_name(t, 3), "A");
    CHECK_STR(bs_csv_name(t, 4), "k");
    CHECK(bs_csv_rows(t) == 6);
    for (int i = 0; i < bs_csv_rows(t); i++) {
        double c = bs_csv_get(t, i, 2), A = bs_csv_get(t, i, 3), k = bs_csv_get(t, i, 4);
        CHECK(c == (i < 3 ? 1 : 2));
        CHECK(A == 1 + i % 3);
        CHECK(k == 2 + 2 * A);
        CHECK_CLOSE(bs_csv_get(t, i, 5), steady_amplitude(1, c, k, A, 3), 1e-4, 0);
    }
    bs_csv_free(t);
    /* the JSON says the same, read whole: the keys of cmd_sweep.c's header */
    char *text = slurp(tmp_path("tie.out"));
    jv *root = JPARSE(text);
    free(text);
    CHECK_STR(JSTR(root, "model"), MODEL);
    CHECK(JNUM(root, "variants") == 6);
    const jv *names = JKIND(root, JV_ARRAY, "parameters"), *rows = JKIND(root, JV_ARRAY, "rows");
    CHECK(names && names->n == 3 && rows && rows->n == 6);
    static const char *const order[3] = {"c", "A", "k"};   /* swept, then tied */
    for (int i = 0; names && i < names->n && i < 3; i++)
        CHECK_STR(names->items[i]->kind == JV_STRING ? names->items[i]->string : NULL, order[i]);
    const jv *metrics = JKIND(root, JV_ARRAY, "metrics");
    CHECK(metrics && metrics->n == 1);
    CHECK_STR(jv_at(metrics, 0) ? jv_at(metrics, 0)->string : NULL, "amplitude:position");
    for (int i = 0; rows && i < rows->n; i++) {
        const jv *row = rows->items[i];
        double c = JNUM(row, "parameters", "c"), A = JNUM(row, "parameters", "A");
        CHECK(JNUM(row, "index") == i);
        CHECK(c == (i < 3 ? 1 : 2) && A == 1 + i % 3);
        CHECK(JNUM(row, "parameters", "k") == 2 + 2 * A);
        CHECK_CLOSE(JNUM(row, "metrics", "amplitude:position"),
                    steady_amplitude(1, c, 2 + 2 * A, A, 3), 1e-4, 0);
        CHECK_STR(JSTR(row, "status"), "complete");
        CHECK(JKIND(row, JV_NULL, "message") != NULL);
    }
    jv_free(root);
}

/* The numbers do not depend on how many variants run at once. */
void test_sweep_jobs(void)
{
    char args[2048];
    for (int jobs = 1; jobs <= 2; jobs++) {
        char name[64];
        snprintf(name, sizeof name, "jobs%d.csv", jobs);
        snprintf(args, sizeof args, "sweep " MODEL " --param c=0.5:0.5:2 "
                 "--metric amplitude:position --metric rms:both.v --jobs %d --csv '%s'", jobs,
                 tmp_path(name));
        CHECK(bs_test_cli(args, name) == 0);
    }
    CHECK(same_file(tmp_path("jobs1.csv"), tmp_path("jobs2.csv")));
}

/* Three shards merged are the unsharded table, byte for byte; a merge
   with a shard missing or given twice is refused. */
void test_sweep_shard_merge(void)
{
    const char *sweep = "sweep " MODEL " --param c=0.5,1,2,4 --param A=1,2 "
                        "--metric amplitude:position --stop-time 40";
    char args[8192];
    snprintf(args, sizeof args, "%s --csv '%s'", sweep, tmp_path("whole.csv"));
    CHECK(bs_test_cli(args, "whole") == 0);
    for (int k = 1; k <= 3; k++) {
        char name[64];
        snprintf(name, sizeof name, "shard%d.csv", k);
        snprintf(args, sizeof args, "%s --shard %d/3 --csv '%s'", sweep, k, tmp_path(name));
        CHECK(bs_test_cli(args, name) == 0);
    }
    bs_csv *t = bs_csv_read(tmp_path("shard2.csv"));
    CHECK(bs_csv_rows(t) == 3);          /* variants 1, 4, 7 of 8 */
    CHECK(bs_csv_get(t, 0, 0) == 1 && bs_csv_get(t, 1, 0) == 4 && bs_csv_get(t, 2, 0) == 7);
    CHECK(bs_csv_get(t, 2, 1) == 8);
    bs_csv_free(t);
    char s1[1024], s2[1024], s3[1024];
    snprintf(s1, sizeof s1, "%s", tmp_path("shard1.csv"));
    snprintf(s2, sizeof s2, "%s", tmp_path("shard2.csv"));
    snprintf(s3, sizeof s3, "%s", tmp_path("shard3.csv"));
    snprintf(args, sizeof args, "sweep --merge '%s' '%s' '%s' --csv '%s'", s3, s1, s2,
             tmp_path("merged.csv"));
    CHECK(bs_test_cli(args, "merge") == 0);
    CHECK(same_file(tmp_path("whole.csv"), tmp_path("merged.csv")));
    CHECK(same_file(tmp_path("whole.out"), tmp_path("merge.out")));

    snprintf(args, sizeof args, "sweep --merge '%s' '%s'", s1, s3);
    CHECK(bs_test_cli(args, "merge_missing") == 2);
    CHECK(contains(tmp_path("merge_missing.err"), "variant 1 of 8 is missing"));
    snprintf(args, sizeof args, "sweep --merge '%s' '%s' '%s' '%s'", s1, s2, s3, s2);
    CHECK(bs_test_cli(args, "merge_twice") == 2);
    CHECK(contains(tmp_path("merge_twice.err"), "variant 1 appears twice"));
    snprintf(args, sizeof args, "sweep --merge '%s/" MODEL "'", bs_test_srcdir);
    CHECK(bs_test_cli(args, "merge_bad") == 2);
    CHECK(contains(tmp_path("merge_bad.err"), "not a sweep table"));

    /* each number read back is checked, and the message names file and line */
    static const struct {
        const char *row, *message;   /* message: after "FILE: line 3: " */
    } bad_rows[] = {
        {"1,99999999999,1,2,complete",
         "the variant count '99999999999' is not a whole number from 1 to 1000000"},
        {"1,3abc,1,2,complete", "the variant count '3abc' is not a whole number"},
        {"1,0,1,2,complete", "the variant count '0' is not a whole number"},
        {"1,3,1,2,complete", "the variant count 3 differs from the 2 before it"},
        {"-1,2,1,2,complete", "the index '-1' is not a whole number from 0 to 1"},
        {"2,2,1,2,complete", "the index '2' is not a whole number from 0 to 1"},
        {"1x,2,1,2,complete", "the index '1x' is not a whole number"},
        {"1,2,abc,2,complete", "parameter 'c': 'abc' is not a finite number"},
        {"1,2,3abc,2,complete", "parameter 'c': '3abc' is not a finite number"},
        {"1,2,inf,2,complete", "parameter 'c': 'inf' is not a finite number"},
        {"1,2,,2,complete", "parameter 'c': '' is not a finite number"},
        {"1,2,1,2x,complete", "metric 'amplitude:position': '2x' is neither a finite number"},
        {"1,2,1,nan,complete", "metric 'amplitude:position': 'nan' is neither a finite number"},
    };
    for (size_t i = 0; i < sizeof bad_rows / sizeof bad_rows[0]; i++) {
        char name[64], tag[32], expect[2048], file[1024];
        snprintf(name, sizeof name, "bad_row%zu.csv", i);
        snprintf(tag, sizeof tag, "merge_row%zu", i);
        snprintf(file, sizeof file, "%s", tmp_path(name));
        FILE *f = fopen(file, "w");
        CHECK(f != NULL);
        if (!f)
            continue;
        fprintf(f, "index,variants,c,amplitude:position,status\n0,2,1,2,complete\n%s\n",
                bad_rows[i].row);
        fclose(f);
        snprintf(args, sizeof args, "sweep --merge '%s'", file);
        int status = bs_test_cli(args, tag);
        if (status != 2)
            bs_test_fail(__FILE__, __LINE__, "row '%s': exit status %d, want 2", bad_rows[i].row,
                         status);
        snprintf(expect, sizeof expect, "%s: line 3: %s", file, bad_rows[i].message);
        snprintf(name, sizeof name, "%s.err", tag);
        CHECK(contains(tmp_path(name), expect));
    }
    /* an empty metric is how the writer writes one not available: accepted */
    FILE *f = fopen(tmp_path("empty_metric.csv"), "w");
    CHECK(f != NULL);
    if (f) {
        fputs("index,variants,c,amplitude:position,status\n0,2,1,,complete\n"
              "1,2,-2.5e-07,1e+300,complete\n", f);
        fclose(f);
        snprintf(args, sizeof args, "sweep --merge '%s'", tmp_path("empty_metric.csv"));
        CHECK(bs_test_cli(args, "merge_empty_metric") == 0);
    }
}

/* A variant that cannot load or run fails its row, not the sweep. */
void test_sweep_failed_variant(void)
{
    char args[2048];
    snprintf(args, sizeof args, "sweep " MODEL " --param m=1,0 --metric amplitude:position "
             "--stop-time 1 --csv '%s'", tmp_path("failed.csv"));
    CHECK(bs_test_cli(args, "failed") == 1);
    bs_csv *t = bs_csv_read(tmp_path("failed.csv"));
    CHECK(bs_csv_rows(t) == 2);
    CHECK(bs_csv_get(t, 0, 3) > 0);
    bs_csv_free(t);
    /* the failed row: no metric, the status quoted (it has a comma) */
    CHECK(contains(tmp_path("failed.csv"), ",complete\n1,2,0,,\"failed: "
                   "tests/models/sweep_oscillator.yaml:23:31: block 'accel', parameter 'gain': "
                   "division by zero\"\n"));
    CHECK(contains(tmp_path("failed.out"), "  failed: tests/models/sweep_oscillator.yaml:23:31"));
}

/* --out keeps each variant's files. */
void test_sweep_keep_outputs(void)
{
    char args[2048], dir[1024];
    snprintf(dir, sizeof dir, "%s", tmp_path("kept"));
    snprintf(args, sizeof args, "sweep " MODEL " --param c=1,2 --metric final:position "
             "--stop-time 1 --out '%s'", dir);
    CHECK(bs_test_cli(args, "kept") == 0);
    char path[2048];
    struct stat st;
    snprintf(path, sizeof path, "%s/variant-000/position.csv", dir);
    CHECK(stat(path, &st) == 0);
    snprintf(path, sizeof path, "%s/variant-001/both.csv", dir);
    CHECK(stat(path, &st) == 0);
}

/* Run "blocksim ARGS" with an empty directory of its own as the working
   directory; the number of entries it leaves there. */
static int entries_left(const char *dir, const char *args)
{
    char blocksim[4096], srcdir[4096], cmd[16384];
    CHECK(realpath(bs_test_blocksim, blocksim) && realpath(bs_test_srcdir, srcdir));
    CHECK(mkdir(dir, 0777) == 0);
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s '%s/%s' --param c=1,2 --metric final:position "
             "--stop-time 1 >/dev/null 2>&1", dir, blocksim, args, srcdir, MODEL);
    int st = system(cmd);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    int n = 0;
    DIR *d = opendir(dir);
    for (struct dirent *e; d && (e = readdir(d)) != NULL;)
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    if (d)
        closedir(d);
    return n;
}

/* A sweep keeps its variants in memory: by default it writes no file at
   all (not even to out/), and --keep-outputs writes each variant's files
   into out/variant-NNN. */
void test_sweep_writes_nothing(void)
{
    CHECK(entries_left(tmp_path("quiet"), "sweep") == 0);
    CHECK(entries_left(tmp_path("keeping"), "sweep --keep-outputs") == 1);
    char path[2048];
    struct stat st;
    snprintf(path, sizeof path, "%s/out/variant-001/position.csv", tmp_path("keeping"));
    CHECK(stat(path, &st) == 0);
}

/* Every label a scope writes into its CSV header is a signal a metric
   can name (the sweep checks names before running, by the scope's rule);
   a unit joins the metric's key. */
void test_sweep_signal_labels(void)
{
    CHECK(bs_test_run("tests/models/sweep_labels.yaml", NULL, "sweep_labels", NULL) == 0);
    const char *const scopes[] = {"plain", "wide", "named", "scaled", "scaled_named"};
    for (int s = 0; s < 5; s++) {
        char file[256];
        snprintf(file, sizeof file, "%s.csv", scopes[s]);
        bs_csv *t = bs_csv_read(bs_test_out("sweep_labels", file));
        CHECK(bs_csv_cols(t) >= 2);          /* t and at least one signal */
        for (int col = 1; t && col < bs_csv_cols(t); col++) {
            char args[2048];
            snprintf(args, sizeof args, "sweep tests/models/sweep_labels.yaml --param a=1 "
                     "--metric 'final:%s.%s' --csv '%s'", scopes[s], bs_csv_name(t, col),
                     tmp_path("label.csv"));
            if (bs_test_cli(args, "label") != 0)
                bs_test_fail(__FILE__, __LINE__, "signal '%s' of scope '%s' refused",
                             bs_csv_name(t, col), scopes[s]);
        }
        bs_csv_free(t);
    }
    char args[2048];
    snprintf(args, sizeof args, "sweep tests/models/sweep_labels.yaml --param a=1,3 "
             "--metric max:scaled --metric max:scaled_named.pos --csv '%s'",
             tmp_path("units.csv"));
    CHECK(bs_test_cli(args, "units") == 0);
    bs_csv *t = bs_csv_read(tmp_path("units.csv"));
    CHECK_STR(bs_csv_name(t, 3), "max:scaled [mm]");
    CHECK_STR(bs_csv_name(t, 4), "max:scaled_named.pos [m]");
    /* a sin(t) over [0, 1] peaks at t = 1: a = 3 gives 3 sin 1 m, 1000 times that in
       the scope scaled to mm (the largest of the scaled samples is the scaled
       largest: rounding is monotonic) */
    CHECK(bs_csv_rows(t) == 2);
    CHECK_CLOSE(bs_csv_get(t, 1, 4), 3 * sin(1.0), 1e-12, 0);
    CHECK(bs_csv_get(t, 1, 3) == 1000 * bs_csv_get(t, 1, 4));
    bs_csv_free(t);
}

/* Each bad argument: status 2, the message, and no output directory. */
void test_sweep_bad_arguments(void)
{
    static const struct {
        const char *args, *message;
    } cases[] = {
        {"--param cc=1 --metric amplitude:position",
         "--param cc: the model has no parameter 'cc' (did you mean 'c'?)"},
        {"--param c=1 --tie kk=c --metric amplitude:position",
         "--tie kk: the model has no parameter 'kk' (did you mean 'k'?)"},
        {"--param c=1 --tie k=2*cx --metric amplitude:position", "--tie k=2*cx: unknown name 'cx'"},
        {"--param c=1 --metric amplitude:positon",
         "the model has no block 'positon' (did you mean 'position'?)"},
        {"--param c=1 --metric amplitude:x", "block 'x' (integrator) reports no signals"},
        {"--param c=1 --metric amplitude:both", "scope 'both' has 2 signals (x, v): name one"},
        {"--param c=1 --metric amplitude:both.q",
         "scope 'both' has no signal 'q' (its signals: x, v)"},
        {"--param c=1 --metric ampl:position", "--metric ampl:position: expected KIND:BLOCK"},
        {"--param c=1:0:2 --metric amplitude:position", "--param c=1:0:2: bad range"},
        {"--param c=2:1:1 --metric amplitude:position", "--param c=2:1:1: bad range"},
        {"--param c=1:2 --metric amplitude:position", "--param c=1:2: bad range"},
        {"--param c=1,,2 --metric amplitude:position", "--param c: '' is not a number"},
        {"--param 'c=linspace(1,2,0)' --metric amplitude:position", "the count must be"},
        {"--param c=1 --metric amplitude:position --shard 0/2", "--shard 0/2: bad shard"},
        {"--param c=1 --metric amplitude:position --shard 3/2", "--shard 3/2: bad shard"},
        {"--param c=1 --metric amplitude:position --shard two", "--shard two: bad shard"},
        {"--param c=1 --metric amplitude:position --jobs 0", "--jobs 0: expected a whole number"},
        {"--param c=1 --param c=2 --metric amplitude:position", "parameter 'c' is given twice"},
        {"--param c=1 -p c=2 --metric amplitude:position", "-p c: 'c' is swept or tied"},
        {"--metric amplitude:position", "give at least one --param"},
        {"--param c=1", "give at least one --metric"},
        {"--param c=1 --metric amplitude:position --frobnicate 1", "unknown option '--frobnicate'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char args[2048], dir[1024], tag[32];
        struct stat st;
        snprintf(tag, sizeof tag, "bad%zu", i);
        snprintf(dir, sizeof dir, "%s", tmp_path(tag));
        snprintf(args, sizeof args, "sweep " MODEL " %s --out '%s'", cases[i].args, dir);
        int status = bs_test_cli(args, tag);
        if (status != 2)
            bs_test_fail(__FILE__, __LINE__, "'%s': exit status %d, want 2", cases[i].args, status);
        char err[1024];
        snprintf(err, sizeof err, "%s.err", tag);
        CHECK(contains(tmp_path(err), cases[i].message));
        CHECK(stat(dir, &st) != 0);     /* nothing ran */
    }
    CHECK(bs_test_cli("sweep --help", "sweep_help") == 0);
    CHECK(contains(tmp_path("sweep_help.out"), "usage: blocksim sweep MODEL"));
}

/* Every metric kind against its closed form (tests/models/sweep_sine.yaml:
   b + A sin(2 pi t), the extrema on grid points): amplitude, peak (the
   larger of |min| and |max|: b = -3 makes it |min|), rms, final, min and
   max, for A = 1, 2 and b = 0.25, -3.  1e-12, the sampling being exact
   (the sine's own values at the grid times). */
void test_sweep_metrics(void)
{
    char args[2048];
    snprintf(args, sizeof args, "sweep tests/models/sweep_sine.yaml --param A=1,2 "
             "--param b=0.25,-3 --metric amplitude:sc --metric peak:sc --metric rms:sc "
             "--metric final:sc --metric min:sc --metric max:sc --csv '%s'",
             tmp_path("metrics.csv"));
    CHECK(bs_test_cli(args, "metrics") == 0);
    bs_csv *t = bs_csv_read(tmp_path("metrics.csv"));
    static const char *const columns[] = {"index", "variants", "A", "b", "amplitude:sc",
                                          "peak:sc", "rms:sc", "final:sc", "min:sc", "max:sc",
                                          "status"};
    CHECK(bs_csv_cols(t) == 11);
    for (int c = 0; c < 11 && c < bs_csv_cols(t); c++)
        CHECK_STR(bs_csv_name(t, c), columns[c]);
    CHECK(bs_csv_rows(t) == 4);
    for (int i = 0; i < bs_csv_rows(t) && bs_csv_cols(t) == 11; i++) {
        double A = bs_csv_get(t, i, 2), b = bs_csv_get(t, i, 3);
        CHECK(A == (i < 2 ? 1 : 2) && b == (i % 2 ? -3 : 0.25));
        CHECK_CLOSE(bs_csv_get(t, i, 4), A, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(t, i, 5), fmax(fabs(b - A), fabs(b + A)), 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(t, i, 6), sqrt((400 * (b * b + A * A / 2) + b * b) / 401), 1e-12,
                    0);
        CHECK_CLOSE(bs_csv_get(t, i, 7), b, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(t, i, 8), b - A, 0, 1e-12);
        CHECK_CLOSE(bs_csv_get(t, i, 9), b + A, 0, 1e-12);
    }
    bs_csv_free(t);
    /* the readable table: a header of the same names but the variant
       count, a row per variant */
    char *out = slurp(tmp_path("metrics.out"));
    char *save = NULL, *line = out ? strtok_r(out, "\n", &save) : NULL;
    char word[64];
    int n = 0;
    for (const char *p = line; p && sscanf(p, "%63s", word) == 1; n++) {
        CHECK_STR(word, n < 10 ? columns[n ? n + 1 : 0] : "(too many)");
        p = strstr(p, word) + strlen(word);
    }
    CHECK(n == 10);
    for (int i = 0; i < 4; i++) {
        line = strtok_r(NULL, "\n", &save);
        int index = -1;
        CHECK(line && sscanf(line, "%d", &index) == 1 && index == i);
        CHECK(line && strlen(line) > 8 && strcmp(line + strlen(line) - 8, "complete") == 0);
    }
    CHECK(strtok_r(NULL, "\n", &save) == NULL);
    free(out);
}
