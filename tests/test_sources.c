/*
 * test_sources.c -- the sources of issue 8 against closed forms and
 * independent truth: ramp, pulse, chirp, lookup_table, from_csv,
 * white_noise, road_bump and road_iso8608.
 *
 * The models are tests/models/sources_*.yaml, run in memory.
 * Tolerances: 1e-12 where the test computes what the block computes in
 * another order (a ramp, a chirp's phase, a table's line); 1e-8 on
 * integrals the solver makes at rtol 1e-10 (every corner a time event
 * or a zero crossing, so no step straddles one: a smeared corner would be
 * off by 1e-3 or more); 0 or 1e-14 on event times, which are computed
 * from whole numbers and must not drift; statistical bounds (stated at
 * each) for the noise and the random road.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "json_read.h"
#include "test.h"
#include "util.h"

static const double pi = 3.14159265358979323846;

/* Column `label` of table `block`, with its stride and row count. */
static const double *column(const bs_results *r, const char *block, const char *label,
                            int *stride, long *rows, int *col)
{
    const bs_table *t = r ? bs_results_find_table(r, block) : NULL;
    *col = t ? bs_table_column(t, label) : -1;
    if (*col < 0) {
        bs_test_fail(__FILE__, __LINE__, "no column '%s' in table '%s'", label, block);
        *rows = 0;
        return NULL;
    }
    *stride = bs_table_columns(t);
    *rows = bs_table_rows(t);
    return bs_table_data(t);
}

/* The largest |column - want(t)| over the table's rows. */
static double worst_error(const bs_results *r, const char *block, const char *label,
                          double (*want)(double))
{
    int stride = 0, col;
    long rows;
    const double *d = column(r, block, label, &stride, &rows, &col);
    double worst = d ? 0 : INFINITY;
    for (long i = 0; d && i < rows; i++)
        worst = fmax(worst, fabs(d[i * stride + col] - want(d[i * stride])));
    return worst;
}

/* ---- ramp, pulse, chirp ---------------------------------------------------- */

static double ramp(double t) { return t < 0.5 ? 1 : 1 + 2 * (t - 0.5); }

/* chirp 2 sin(0.3 + 2 pi P(tau)) + 0.1, tau = t - 0.5, f 0.5 -> 2 Hz over 2 s */
static double chirp_phase(double t)
{
    double tau = t - 0.5, f0 = 0.5, f1 = 2, T = 2;
    if (tau < 0)
        return f0 * tau;
    if (tau <= T)
        return f0 * tau + (f1 - f0) * tau * tau / (2 * T);
    return (f0 + f1) * T / 2 + f1 * (tau - T);
}
static double chirp(double t) { return 0.1 + 2 * sin(0.3 + 2 * pi * chirp_phase(t)); }

/* ramp (slope 2 from 1 at t = 0.5), pulses p (3 for 0.25 of each 0.3 s
   from 0.1) and q (0.5 - 1 for 0.2 s of each 0.7 s), and a chirp, on
   [0, 3]: values against the closed forms (1e-12), the integrals
   against 3 + (2.5)^2 = 9.25 (1e-7), 10 pulses x 0.075 s x 3 = 2.25 and
   1.5 - 5 x 0.2 = 0.5 (1e-8), and every edge at exactly its time. */
void test_sources_edges(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_edges.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(worst_error(r, "sc", "r", ramp), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "c", chirp), 0, 0, 1e-12);
    /* 2.4e-8 off: the restarts at the 26 edges of the run each cost a
       local error of the growing integral (a corner smeared over one
       step of 0.01 would be 1e-4 off) */
    CHECK_CLOSE(RESULT(r, "sc", "ir", "final"), 9.25, 0, 1e-7);
    CHECK_CLOSE(RESULT(r, "sc", "ip", "final"), 2.25, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "iq", "final"), 0.5, 0, 1e-8);
    /* the ramp's corner, and the chirp's two, are time events */
    CHECK(bs_test_event_count(r, "r", -1, 0) == 1 && bs_test_event_time(r, "r", -1, 0, 0) == 0.5);
    CHECK(bs_test_event_count(r, "c", -1, 0) == 2);
    CHECK(bs_test_event_time(r, "c", -1, 0, 0) == 0.5 && bs_test_event_time(r, "c", -1, 0, 1) == 2.5);
    /* p: rises at 0.1 + 0.3 k, falls 0.075 later, k = 0 .. 9 */
    CHECK(bs_test_event_count(r, "p", -1, 0) == 20);
    for (int k = 0; k < 10; k++) {
        CHECK_CLOSE(bs_test_event_time(r, "p", -1, 0, 2 * k), 0.1 + 0.3 * k, 0, 1e-15);
        CHECK_CLOSE(bs_test_event_time(r, "p", -1, 0, 2 * k + 1), 0.1 + 0.3 * k + 0.075, 0,
                    1e-15);
    }
    /* q is on from the start: its first event is the fall at 0.2 */
    CHECK_CLOSE(bs_test_event_time(r, "q", -1, 0, 0), 0.2, 0, 1e-15);
    CHECK(TABLE_AT(r, "sc", "q", 0.1) == -0.5 && TABLE_AT(r, "sc", "q", 0.3) == 0.5);
    CHECK(TABLE_AT(r, "sc", "p", 0.09) == 0 && TABLE_AT(r, "sc", "p", 0.1) == 3);
    CHECK(TABLE_AT(r, "sc", "p", 0.17) == 3 && TABLE_AT(r, "sc", "p", 0.18) == 0);
    bs_results_free(r);
}

/* 10^4 periods of 0.1 s: edge j is at 0.05 + k 0.1 (+ 0.03), each within
   one rounding error of that product (no drift: adding up periods would
   be 1e-10 off by the end), and the duty cycle's integral is exact. */
void test_sources_pulse_no_drift(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_pulse_long.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    long n = bs_test_event_count(r, "p", -1, 0);
    CHECK(n == 20001);
    double worst = 0;
    for (long j = 0; j < n; j++) {
        double want = 0.05 + (double)(j / 2) * 0.1 + (j % 2 ? 0.3 * 0.1 : 0);
        worst = fmax(worst, fabs(bs_test_event_time(r, "p", -1, 0, j) - want));
    }
    CHECK_CLOSE(worst, 0, 0, 2.5e-13);   /* 2 ulp of 1000 */
    bs_results_free(r);
}

/* The same edges as the command line reports them: blocksim run --json
   lists p's 20 time events, each at 0.1 + 0.3 k or 0.075 after it, read
   back from the JSON (written to round-trip: 1e-15). */
void test_sources_pulse_json(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run tests/models/sources_edges.yaml --json --out '%s/%s'",
             bs_test_tmpdir, "sources-json");
    CHECK(bs_test_cli(args, "sources_json") == 0);
    jv *root = JPARSE(bs_test_text("sources_json", "out"));
    const jv *events = JKIND(root, JV_ARRAY, "events");
    int k = 0;
    for (int i = 0; events && i < events->n; i++) {
        const jv *e = jv_at(events, i);
        const char *block = JSTR(e, "block");
        if (!block || strcmp(block, "p") != 0)
            continue;
        CHECK_STR(JSTR(e, "direction"), "time");
        double want = 0.1 + 0.3 * (k / 2) + (k % 2 ? 0.075 : 0);
        CHECK_CLOSE(JNUM(e, "t"), want, 0, 1e-15);
        k++;
    }
    CHECK(k == 20);
    jv_free(root);
}

/* ---- lookup_table ---------------------------------------------------------- */

/* the two tables of sources_lookup.yaml, by hand */
static double clipped(double u)
{
    if (u < -0.5)
        return -1;
    if (u < 0)
        return -1 + (u + 0.5) * 2;
    if (u < 0.5)
        return u * 4;
    return 2;
}
static double clipped_of_sin(double t) { return clipped(sin(t)); }
static double straight_of_sin(double t) { return 2 * sin(t); }
static double bent_of_sin(double t) { return sin(t) < 0 ? 2 * sin(t) : 4 * sin(t); }

/* sin t through the tables over one period: values against the hand
   interpolation (1e-12), the integrals against the closed forms
   2 pi/3 + 4 - 2 sqrt 3 (clip), 0 (linear extrapolation: 2 sin t) and
   4 x 2 - 2 x 2 = 4 (linear, three breakpoints: 2u below 0, 4u above), 1e-8,
   and each breakpoint crossed a zero crossing at its time (pi/6, 5 pi/6,
   pi, 7 pi/6, 11 pi/6 for the clipped table: 1e-9). */
void test_sources_lookup(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_lookup.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(worst_error(r, "sc", "clipped", clipped_of_sin), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "straight", straight_of_sin), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "bent", bent_of_sin), 0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "i_bent", "final"), 4, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "i_clipped", "final"), 2 * pi / 3 + 4 - 2 * sqrt(3), 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "i_straight", "final"), 0, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "straight", "min"), -2, 0, 1e-4);   /* extrapolated below 0 */
    const double at[] = {pi / 6, 5 * pi / 6, pi, 7 * pi / 6, 11 * pi / 6};
    CHECK(bs_test_event_count(r, "clipped", -2, 0) >= 5);
    for (int i = 0; i < 5; i++)
        CHECK_CLOSE(bs_test_event_time(r, "clipped", -2, 0, i), at[i], 0, 1e-9);
    bs_results_free(r);
}

/* ---- from_csv -------------------------------------------------------------- */

/* tests/models/sources_series.csv: (t, height) */
static const double series_t[] = {0, 0.5, 1.25, 2, 3}, series_v[] = {1, 2, -1, 0.5, 0.5};

static double series_linear(double t)
{
    if (t <= series_t[0])
        return series_v[0];
    for (int i = 0; i < 4; i++)
        if (t < series_t[i + 1])
            return series_v[i] + (series_v[i + 1] - series_v[i]) * (t - series_t[i]) /
                                     (series_t[i + 1] - series_t[i]);
    return series_v[4];
}

static double series_hold(double t)
{
    int i = 0;
    while (i < 4 && t >= series_t[i + 1])
        i++;
    return series_v[i];
}

/* The file's values linear and held (1e-12 against the hand
   interpolation), the integrals of both against the trapezoids'
   1.9375 and the rectangles' 2.25 (1e-8), the rate integrated back to
   the value, and each sample time a time event. */
void test_sources_csv(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_csv.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(worst_error(r, "sc", "lin.value", series_linear), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "held", series_hold), 0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "i_lin", "final"), 1.9375, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "i_held", "final"), 2.25, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "i_rate", "final"), 0.5, 0, 1e-8);  /* 1 + v(4) - v(0) */
    CHECK_CLOSE(TABLE_AT(r, "sc", "lin.rate", 1.0), -4, 0, 1e-12);  /* (-1 - 2)/0.75 */
    for (int i = 1; i < 5; i++)
        CHECK(bs_test_event_time(r, "held", -1, 0, i - 1) == series_t[i]);
    bs_results_free(r);
}

/* A profile in metres along the road at 5 m/s: the samples at x/5 s
   (0, 0.4, 1, 2 s), linear between them, in the file's mm. */
void test_sources_csv_distance(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_road_csv.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(TABLE_AT(r, "sc", "road", 0.2), 2.5, 0, 1e-12);
    CHECK_CLOSE(TABLE_AT(r, "sc", "road", 0.4), 5, 0, 1e-12);
    CHECK_CLOSE(TABLE_AT(r, "sc", "road", 0.7), -2.5, 0, 1e-12);
    CHECK_CLOSE(TABLE_AT(r, "sc", "road", 1.5), -5, 0, 1e-12);
    CHECK_CLOSE(TABLE_AT(r, "sc", "road", 2.5), 0, 0, 1e-12);
    CHECK(bs_test_event_time(r, "road", -1, 0, 0) == 0.4);
    CHECK(bs_test_event_time(r, "road", -1, 0, 1) == 1.0);
    bs_results_free(r);
}

/* ---- white_noise ----------------------------------------------------------- */

/* psd 0.02 held 0.01 s, 10^5 values: the same seed twice is the same
   table bit for bit, another seed another; the values' mean within 4
   standard errors of 0 (4 sqrt(2/10^5) = 0.018) and their variance
   within 4 of psd/T = 2 (4 x 2 sqrt(2/10^5) = 0.036); the spectrum
   sampled at 1/T flat at 2 psd = 0.04: its mean over the bins within 2%
   and every bin within 40% (Welch over 199 Hann segments: 7% a bin). */
void test_sources_white_noise(void)
{
    int rc, rc2, rc3;
    bs_error err;
    const char *const other[] = {"seed=9", NULL};
    bs_results *a = bs_test_run_memory("tests/models/sources_noise.yaml", NULL, &rc, &err);
    bs_results *b = bs_test_run_memory("tests/models/sources_noise.yaml", NULL, &rc2, &err);
    bs_results *c = bs_test_run_memory("tests/models/sources_noise.yaml", other, &rc3, &err);
    CHECK(rc == 0 && rc2 == 0 && rc3 == 0);
    const bs_table *ta = a ? bs_results_find_table(a, "sc") : NULL;
    const bs_table *tb = b ? bs_results_find_table(b, "sc") : NULL;
    const bs_table *tc = c ? bs_results_find_table(c, "sc") : NULL;
    CHECK(ta && tb && tc);
    if (ta && tb && tc) {
        size_t bytes = (size_t)bs_table_rows(ta) * bs_table_columns(ta) * sizeof(double);
        CHECK(bs_table_rows(ta) == 200001 && bs_table_rows(tb) == bs_table_rows(ta));
        CHECK(memcmp(bs_table_data(ta), bs_table_data(tb), bytes) == 0);
        CHECK(memcmp(bs_table_data(ta), bs_table_data(tc), bytes) != 0);
        /* the held values: every other row (t = k T) */
        const double *d = bs_table_data(ta);
        double sum = 0, sum2 = 0;
        long n = 0, held_ok = 1;
        for (long i = 0; i + 1 < bs_table_rows(ta); i += 2, n++) {
            sum += d[2 * i + 1];
            sum2 += d[2 * i + 1] * d[2 * i + 1];
            held_ok &= d[2 * i + 1] == d[2 * (i + 1) + 1];   /* held over T/2 */
        }
        double mean = sum / n, variance = sum2 / n - mean * mean;
        CHECK(n == 100000 && held_ok);
        CHECK_CLOSE(mean, 0, 0, 0.018);
        CHECK_CLOSE(variance, 2, 0, 0.036);
    }
    const bs_table *sp = a ? bs_results_find_table(a, "spectrum") : NULL;
    int col = sp ? bs_table_column(sp, "n") : -1;
    CHECK(col > 0);
    if (col > 0) {
        const double *d = bs_table_data(sp);
        int stride = bs_table_columns(sp);
        long rows = bs_table_rows(sp);
        double sum = 0, worst = 0;
        for (long i = 1; i + 1 < rows; i++) {   /* not DC, not Nyquist */
            sum += d[i * stride + col];
            worst = fmax(worst, fabs(d[i * stride + col] / 0.04 - 1));
        }
        CHECK_CLOSE(sum / (double)(rows - 2), 0.04, 0.02, 0);
        CHECK(worst < 0.4);
    }
    bs_results_free(a);
    bs_results_free(b);
    bs_results_free(c);
}

/* ---- Sources that start at t0, or long after it ---------------------------- */

static double from_t0_ramp(double t) { return 1 + 2 * t; }
static double from_t0_chirp(double t)
{
    return sin(2 * pi * (t <= 1 ? t + t * t : 2 + 3 * (t - 1)));
}
static double late_series(double t)
{
    if (t < 0.5)
        return 2;
    if (t < 1)
        return 2 + 4 * (t - 0.5);
    if (t < 1.5)
        return 4 - 6 * (t - 1);
    return 1;
}

/* tests/models/sources_from_t0.yaml: a ramp and a chirp starting at t0
   follow their closed forms from the first row (1e-12; no event turns
   them on, init must); a pulse train three periods away rises first at
   its delay, 1 s, then every 0.3 s, falling 0.15 s after each rise
   (1e-15, computed from the whole numbers; the first edge found from a period number below 0); a series
   whose first sample is at 0.5 s is its first value before that. */
void test_sources_from_t0(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_from_t0.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(worst_error(r, "sc", "r", from_t0_ramp), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "c", from_t0_chirp), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "f", late_series), 0, 0, 1e-12);
    /* rises at 1, 1.3, 1.6, 1.9 and falls at 1.15, 1.45, 1.75 (2.05 is past the stop) */
    CHECK(bs_test_event_count(r, "p", -1, 0) == 7);
    for (int j = 0; j < 7; j++)
        CHECK_CLOSE(bs_test_event_time(r, "p", -1, 0, j), 1 + 0.3 * (j / 2) + (j % 2 ? 0.15 : 0),
                    0, 1e-15);
    CHECK(TABLE_AT(r, "sc", "p", 0.99) == 0 && TABLE_AT(r, "sc", "p", 1.0) == 1);
    CHECK(TABLE_AT(r, "sc", "p", 1.2) == 0 && TABLE_AT(r, "sc", "p", 1.3) == 1);
    bs_results_free(r);
}

/* ---- white_noise's values -------------------------------------------------- */

/* splitmix64 as its authors write it: a state advanced by the golden
   gamma, each output the finaliser of the new state. */
static uint64_t splitmix_next(uint64_t *state)
{
    uint64_t z = (*state += UINT64_C(0x9e3779b97f4a7c15));
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

/* Number n of the stream of `seed` (block.h: splitmix64 seeded with
   splitmix64's first output from the seed), stepped to, as a uniform in
   (0, 1) from its top 53 bits. */
static double stream_uniform(uint64_t seed, uint64_t n)
{
    uint64_t first = seed, state, z = 0;
    state = splitmix_next(&first);
    for (uint64_t i = 0; i <= n; i++)
        z = splitmix_next(&state);
    return ldexp((double)(z >> 11) + 0.5, -53);
}

/* tests/models/sources_noise_values.yaml: every recorded value is
   0.25 + sqrt(0.5 / 0.1) N_k, k the hit (row / 2: held over T/2), N_k =
   sqrt(-2 ln U_2k') cos(2 pi U_2k'+1) with k' = 2k (hit k >= 0 is number
   2k), the uniforms from the splitmix64 above (1e-12).  The generator is
   checked first against splitmix64's published first output for seed 0,
   0xe220a8397b1dcdaf. */
void test_sources_noise_values(void)
{
    uint64_t zero = 0;
    CHECK(splitmix_next(&zero) == UINT64_C(0xe220a8397b1dcdaf));
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_noise_values.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    int stride = 0, col;
    long rows;
    const double *d = column(r, "sc", "n", &stride, &rows, &col);
    CHECK(rows == 201);
    double worst = d ? 0 : INFINITY;
    for (long i = 0; d && i < rows; i++) {
        uint64_t number = 2 * (uint64_t)(i / 2);
        double u1 = stream_uniform(12345, 2 * number), u2 = stream_uniform(12345, 2 * number + 1);
        double want = 0.25 + sqrt(0.5 / 0.1) * sqrt(-2 * log(u1)) * cos(2 * pi * u2);
        worst = fmax(worst, fabs(d[i * stride + col] - want));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-12);
    bs_results_free(r);
}

/* ---- road_bump ------------------------------------------------------------- */

/* half sine 0.1 m x 2 m from 1 m ahead at 5 m/s; cosine 0.06 x 1.5 from 4 m */
static double half_sine(double t)
{
    double s = 5 * t - 1;
    return s < 0 || s > 2 ? 0 : 0.1 * sin(pi * s / 2);
}
static double rounded(double t)
{
    double s = 5 * t - 4;
    return s < 0 || s > 1.5 ? 0 : 0.03 * (1 - cos(2 * pi * s / 1.5));
}

/* Heights against the closed forms (1e-12); the areas over V: 2 h L /
   (pi V) = 0.0254647909 for the half sine, h L / (2 V) = 0.009 for the
   cosine (1e-10); each rate integrated back to its height (the peak h
   and the end 0, 1e-8); the wheel meets and leaves the bumps exactly at
   d/V and (d + L)/V, time events. */
void test_sources_bump(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_bump.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    CHECK_CLOSE(worst_error(r, "sc", "half.height", half_sine), 0, 0, 1e-12);
    CHECK_CLOSE(worst_error(r, "sc", "round.height", rounded), 0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "half_area", "final"), 2 * 0.1 * 2 / (pi * 5), 0, 1e-10);
    CHECK_CLOSE(RESULT(r, "sc", "round_area", "final"), 0.06 * 1.5 / (2 * 5), 0, 1e-10);
    CHECK_CLOSE(RESULT(r, "sc", "half_from_rate", "max"), 0.1, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "half_from_rate", "final"), 0, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "round_from_rate", "max"), 0.06, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "round_from_rate", "final"), 0, 0, 1e-8);
    CHECK_CLOSE(RESULT(r, "sc", "half.rate", "max"), pi * 0.1 * 5 / 2, 0, 1e-12);
    CHECK(bs_test_event_count(r, "half", -1, 0) == 2 && bs_test_event_count(r, "round", -1, 0) == 2);
    CHECK(bs_test_event_time(r, "half", -1, 0, 0) == 1.0 / 5);
    CHECK(bs_test_event_time(r, "half", -1, 0, 1) == 3.0 / 5);
    CHECK(bs_test_event_time(r, "round", -1, 0, 0) == 4.0 / 5);
    CHECK(bs_test_event_time(r, "round", -1, 0, 1) == 5.5 / 5);
    bs_results_free(r);
}

/* ---- road_iso8608 ---------------------------------------------------------- */

/* Class C (Gd(n0) = 256e-6 m^3) at V = 50 km/h for 600 s.  In time the
   one-sided PSD is G(f) = Gd(f/V)/V.  The Welch estimate (58 Hann
   segments of 4096 samples at 200 Hz: a Gaussian road's estimate
   scatters by 1/sqrt(58 / 1.05) = 13% a bin) against it over n = 0.02 ..
   2.5 cycles/m: every bin within 4 of those (54%), the mean ratio over
   the 706 bins (about 350 independent ones) within 3 of theirs (2%).
   The profile's rms against sqrt of the integral of Gd over the band,
   Gd(n0) n0^2 (1/n_min - 1/n_max) (0.5%: the harmonics every 1.2e-4
   cycles/m are a Riemann sum of it), and the height the scope saw
   against the profile's (the run covers the profile once: 1%, the
   interpolation and the grid).  Then a short run: the rate integrated
   back to the height, 1e-8; run again, the same table bit for bit, and
   with another seed another. */
void test_sources_iso8608(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/sources_iso8608.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double V = 50 / 3.6, gd0 = 256e-6, n0 = 0.1;
    const bs_table *sp = r ? bs_results_find_table(r, "spectrum") : NULL;
    int col = sp ? bs_table_column(sp, "road.height") : -1;
    CHECK(col > 0);
    if (col > 0) {
        const double *d = bs_table_data(sp);
        int stride = bs_table_columns(sp);
        double sum = 0, lo = INFINITY, hi = 0;
        long bins = 0;
        for (long i = 0; i < bs_table_rows(sp); i++) {
            double n = d[i * stride] / V;
            if (n < 0.02 || n > 2.5)
                continue;
            double ratio = d[i * stride + col] / (gd0 * pow(n / n0, -2) / V);
            sum += ratio;
            lo = fmin(lo, ratio);
            hi = fmax(hi, ratio);
            bins++;
        }
        CHECK(bins > 700);
        CHECK_CLOSE(sum / (double)bins, 1, 0.02, 0);
        CHECK(lo > 0.46 && hi < 1.54);
        printf("    PSD / ISO 8608 over %ld bins: mean %.4f, min %.3f, max %.3f\n", bins,
               sum / (double)bins, lo, hi);
    }
    double want_rms = sqrt(gd0 * n0 * n0 * (1 / 0.011 - 1 / 2.83));
    double rms = RESULT(r, "road", NULL, "rms");
    CHECK_CLOSE(rms, want_rms, 0.005, 0);
    int stride = 0, hc;
    long rows;
    const double *h = column(r, "sc", "road.height", &stride, &rows, &hc);
    double sum2 = 0;
    for (long i = 0; h && i + 1 < rows; i++)
        sum2 += h[i * stride + hc] * h[i * stride + hc];
    CHECK_CLOSE(sqrt(sum2 / (double)(rows - 1)), rms, 0.01, 0);
    printf("    rms %.6f m (profile), %.6f m (integral of Gd), %.6f m (the wheel's)\n", rms,
           want_rms, sqrt(sum2 / (double)(rows - 1)));
    bs_results_free(r);

    r = bs_test_run_memory("tests/models/sources_iso8608_rate.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "road.height", &stride, &rows, &hc);
    double worst = d ? 0 : INFINITY;
    for (long i = 0; d && i < rows; i++)
        worst = fmax(worst, fabs(d[i * stride + hc] - d[hc] - d[i * stride + hc + 1]));
    CHECK_CLOSE(worst, 0, 0, 1e-8);
    /* the same seed: the same road bit for bit; another seed: another */
    const char *const other[] = {"seed=4", NULL};
    int rc2, rc3;
    bs_results *same = bs_test_run_memory("tests/models/sources_iso8608_rate.yaml", NULL, &rc2,
                                          &err);
    bs_results *another = bs_test_run_memory("tests/models/sources_iso8608_rate.yaml", other,
                                             &rc3, &err);
    CHECK(rc2 == 0 && rc3 == 0);
    const bs_table *ta = r ? bs_results_find_table(r, "sc") : NULL;
    const bs_table *tb = same ? bs_results_find_table(same, "sc") : NULL;
    const bs_table *tc = another ? bs_results_find_table(another, "sc") : NULL;
    CHECK(ta && tb && tc);
    if (ta && tb && tc) {
        size_t bytes = (size_t)bs_table_rows(ta) * bs_table_columns(ta) * sizeof(double);
        CHECK(bs_table_rows(tb) == bs_table_rows(ta) && bs_table_rows(tc) == bs_table_rows(ta));
        CHECK(memcmp(bs_table_data(ta), bs_table_data(tb), bytes) == 0);
        CHECK(memcmp(bs_table_data(ta), bs_table_data(tc), bytes) != 0);
    }
    bs_results_free(same);
    bs_results_free(another);
    bs_results_free(r);
}

/* ---- The student models: the suspension over a bump and a random road ------ */

/* The largest difference between column `label` of table `block` in two
   runs, at the times of a's rows (b's grid may be finer: a's times must
   be among b's). */
static double worst_between(const bs_results *a, const char *block_a, const char *label_a,
                            const bs_results *b, const char *block_b, const char *label_b)
{
    int sa = 0, sb = 0, ca, cb;
    long ra, rb;
    const double *da = column(a, block_a, label_a, &sa, &ra, &ca);
    const double *db = column(b, block_b, label_b, &sb, &rb, &cb);
    if (!da || !db || ra < 2)
        return INFINITY;
    double worst = 0;
    long j = 0;
    for (long i = 0; i < ra; i++) {
        double t = da[i * sa];
        while (j < rb && db[j * sb] < t - 1e-9)
            j++;
        if (j == rb || fabs(db[j * sb] - t) > 1e-9)
            return INFINITY;
        worst = fmax(worst, fabs(da[i * sa + ca] - db[j * sb + cb]));
    }
    return worst;
}

/* models/suspension_bump.yaml (the rear road the front one through two
   transport delays) against the same car with the rear wheel on a
   road_bump of its own d + l1 + l2 ahead (a swap): bounce and pitch
   within 1e-6 mm and mrad over the 8 s (1.3e-7 here, of peaks near
   14); the bump's edges at d/V and (d + L)/V, the rear wheel's tau =
   (l1 + l2)/V later. */
void test_suspension_bump(void)
{
    bs_results *a = NULL, *b = NULL;
    int rc = bs_test_run("models/suspension_bump.yaml", NULL, "bump_delay", &a);
    int rc2 = bs_test_run_with("models/suspension_bump.yaml",
                               "tests/models/suspension_bump_rear.yaml", NULL, "bump_rear", &b);
    CHECK(rc == 0 && rc2 == 0);
    double dx = worst_between(a, "bounce", "x [mm]", b, "bounce", "x [mm]");
    double dtheta = worst_between(a, "pitch", "theta [mrad]", b, "pitch", "theta [mrad]");
    CHECK_CLOSE(dx, 0, 0, 1e-6);
    CHECK_CLOSE(dtheta, 0, 0, 1e-6);
    printf("    delay against a second bump: %.2g mm, %.2g mrad apart; peaks %.4f mm, "
           "%.4f mrad\n", dx, dtheta, RESULT(a, "bounce", "x [mm]", "max"),
           RESULT(a, "pitch", "theta [mrad]", "max"));
    double v = 20 / 3.6, tau = 2.5 / v;
    CHECK_CLOSE(bs_test_event_time(a, "y1", -1, 0, 0), 1 / v, 0, 1e-15);
    CHECK_CLOSE(bs_test_event_time(a, "y1", -1, 0, 1), 2 / v, 0, 1e-15);
    CHECK_CLOSE(bs_test_event_time(a, "y2dot", -1, 0, 1), 1 / v + tau, 0, 1e-12);
    CHECK_CLOSE(bs_test_event_time(a, "y2dot", -1, 0, 2), 2 / v + tau, 0, 1e-12);
    CHECK_CLOSE(bs_test_event_time(b, "rear_road", -1, 0, 0), 3.5 / v, 0, 1e-15);
    /* both wheels back on the flat: the body comes back to rest */
    CHECK_CLOSE(RESULT(a, "bounce", "x [mm]", "final"), 0, 0, 1e-3);
    bs_results_free(a);
    bs_results_free(b);
}

/* The swap models/swaps/speed_bump.yaml on models/suspension.yaml: Figure
   8 (transfer functions, the bump's height) and Figure 11 (equations of
   motion, its height and rate) agree within 1e-6, and Figure 11 agrees
   with models/suspension_bump.yaml at its 1 ms grid within 1e-6. */
void test_swap_speed_bump(void)
{
    bs_results *a = NULL, *b = NULL;
    int rc = bs_test_run_with("models/suspension.yaml", "models/swaps/speed_bump.yaml", NULL,
                              "swap_bump", &a);
    int rc2 = bs_test_run("models/suspension_bump.yaml", NULL, "swap_bump_ref", &b);
    CHECK(rc == 0 && rc2 == 0);
    CHECK_CLOSE(worst_between(a, "fig8_bounce", "fig8_x [mm]", a, "fig11_bounce",
                              "fig11_x [mm]"), 0, 0, 1e-6);
    CHECK_CLOSE(worst_between(a, "fig8_pitch", "fig8_theta [mrad]", a, "fig11_pitch",
                              "fig11_theta [mrad]"), 0, 0, 1e-6);
    CHECK_CLOSE(worst_between(b, "bounce", "x [mm]", a, "fig11_bounce", "fig11_x [mm]"), 0, 0,
                1e-6);
    CHECK_CLOSE(worst_between(b, "pitch", "theta [mrad]", a, "fig11_pitch",
                              "fig11_theta [mrad]"), 0, 0, 1e-6);
    CHECK(bs_results_t_end(a) == 8);
    bs_results_free(a);
    bs_results_free(b);
}

/* The car's response at f Hz to the road with the rear wheel tau behind
   the front: bounce *x and pitch *theta per metre of road, from the
   equations of motion (models/suspension.yaml's) solved at s = j 2 pi f
   by Cramer's rule. */
static void car_response(double f, double tau, double x[2], double th[2])
{
    const double m = 2000, J = 2500, k1 = 30000, k2 = 30000, c1 = 3000, c2 = 3000, l1 = 1,
                 l2 = 1.5;
    double w = 2 * pi * f;
    /* complex numbers as (re, im) pairs, to keep the test in plain C */
    double a1[2] = {k1, c1 * w}, a2[2] = {k2, c2 * w};
    double e[2] = {cos(w * tau), -sin(w * tau)};
    double a2e[2] = {a2[0] * e[0] - a2[1] * e[1], a2[0] * e[1] + a2[1] * e[0]};
    double M11[2] = {-m * w * w + a1[0] + a2[0], a1[1] + a2[1]};
    double M12[2] = {-l1 * a1[0] + l2 * a2[0], -l1 * a1[1] + l2 * a2[1]};
    double M22[2] = {-J * w * w + l1 * l1 * a1[0] + l2 * l2 * a2[0],
                     l1 * l1 * a1[1] + l2 * l2 * a2[1]};
    double b1[2] = {a1[0] + a2e[0], a1[1] + a2e[1]};
    double b2[2] = {-l1 * a1[0] + l2 * a2e[0], -l1 * a1[1] + l2 * a2e[1]};
#define MUL(p, q) {p[0] * q[0] - p[1] * q[1], p[0] * q[1] + p[1] * q[0]}
    double d1[2] = MUL(M11, M22), d2[2] = MUL(M12, M12);
    double det[2] = {d1[0] - d2[0], d1[1] - d2[1]};
    double n1a[2] = MUL(b1, M22), n1b[2] = MUL(M12, b2);
    double n2a[2] = MUL(M11, b2), n2b[2] = MUL(M12, b1);
#undef MUL
    double nx[2] = {n1a[0] - n1b[0], n1a[1] - n1b[1]};
    double nt[2] = {n2a[0] - n2b[0], n2a[1] - n2b[1]};
    double dd = det[0] * det[0] + det[1] * det[1];
    x[0] = (nx[0] * det[0] + nx[1] * det[1]) / dd;
    x[1] = (nx[1] * det[0] - nx[0] * det[1]) / dd;
    th[0] = (nt[0] * det[0] + nt[1] * det[1]) / dd;
    th[1] = (nt[1] * det[0] - nt[0] * det[1]) / dd;
}

/* models/suspension_random_road.yaml: class C at 50 km/h for 300 s.  The
   rms of bounce and pitch (the scopes, over the whole run) against the
   frequency-domain integral of |H(j 2 pi f)|^2 G(f), G(f) = Gd(f/V)/V,
   over the band (midpoint rule on 2 10^5 log-spaced points, converged
   to 1e-6).  For a Gaussian road of this band over 300 s the rms of a
   run scatters by about 1/sqrt(2 B T), B ~ 1 Hz the body's band: 4%;
   the road here has each harmonic's variance exactly (random phases
   only), so a run that covers the profile once is off by its start
   transient only (0.3% and 0.01% here): 3% holds both.  The bounce PSD
   (Welch) against |H|^2 G, its mean ratio over 0.3 .. 5 Hz within 10%. */
void test_suspension_random_road(void)
{
    int rc;
    bs_error err;
    bs_results *r = bs_test_run_memory("models/suspension_random_road.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double V = 50 / 3.6, tau = 2.5 / V, gd0 = 256e-6, n0 = 0.1;
    const double n_min = 0.011, n_max = 2.83;
    const int steps = 200000;
    double var_x = 0, var_th = 0, step = log(n_max / n_min) / steps;
    for (int i = 0; i < steps; i++) {
        double n = n_min * exp((i + 0.5) * step), dn = n * step;
        double hx[2], ht[2];
        car_response(n * V, tau, hx, ht);
        double gd = gd0 * pow(n / n0, -2);
        var_x += (hx[0] * hx[0] + hx[1] * hx[1]) * gd * dn;
        var_th += (ht[0] * ht[0] + ht[1] * ht[1]) * gd * dn;
    }
    double rms_x = RESULT(r, "bounce", "x [mm]", "rms");
    double rms_th = RESULT(r, "pitch", "theta [mrad]", "rms");
    CHECK_CLOSE(rms_x, 1e3 * sqrt(var_x), 0.03, 0);
    CHECK_CLOSE(rms_th, 1e3 * sqrt(var_th), 0.03, 0);
    printf("    rms bounce %.4f mm (integral %.4f), pitch %.4f mrad (integral %.4f)\n", rms_x,
           1e3 * sqrt(var_x), rms_th, 1e3 * sqrt(var_th));
    const bs_table *sp = r ? bs_results_find_table(r, "bounce_psd") : NULL;
    int col = sp ? bs_table_column(sp, "x [m^2/Hz]") : -1;
    CHECK(col > 0);
    if (col > 0) {
        const double *d = bs_table_data(sp);
        int stride = bs_table_columns(sp);
        double sum = 0;
        long bins = 0;
        for (long i = 0; i < bs_table_rows(sp); i++) {
            double f = d[i * stride], hx[2], ht[2];
            if (f < 0.3 || f > 5)
                continue;
            car_response(f, tau, hx, ht);
            sum += d[i * stride + col] /
                   ((hx[0] * hx[0] + hx[1] * hx[1]) * gd0 * pow(f / V / n0, -2) / V);
            bins++;
        }
        CHECK(bins > 90);
        CHECK_CLOSE(sum / (double)bins, 1, 0.1, 0);
        printf("    bounce PSD / (|H|^2 G) over %ld bins from 0.3 to 5 Hz: %.4f\n", bins,
               sum / (double)bins);
    }
    bs_results_free(r);
}
