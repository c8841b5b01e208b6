/*
 * test_sinks.c -- the scope and psd sinks against values worked out by
 * hand (the models' comments give the numbers).
 *
 * The sources are sines evaluated exactly at the sample times, so the
 * only errors are rounding: the tolerances are 1e-12 for times and
 * frequencies, 1e-9 relative for densities and sums of squares.
 */
#include <math.h>
#include <string.h>
#include <sys/stat.h>

#include "test.h"
#include "util.h"

static const double two_pi = 6.283185307179586476925286766559;


/* ---- A second PSD: direct DFT sums ---------------------------------------- */

/* The estimate the psd block documents (blocks/psd.c), computed here by
   direct sums rather than FFTW: for each segment of `length` samples
   (`step` apart; the whole record for a periodogram), mean removed when
   detrend, times the periodic window w, zero-padded to m points,
   X_k = sum_i x_i w_i e^(-2 pi j k i / m), and
   P_k = c_k mean_seg |X_k|^2 / (fs sum w^2), c_k = 1 at k = 0 and at
   k = m/2 (m even), 2 elsewhere.  The angle is reduced exactly, as
   (k i mod m), so the sums are accurate to a few ulps. */
enum { RECTANGULAR, HANN, HAMMING, BLACKMAN };

typedef struct {
    int window;                /* RECTANGULAR ...                            */
    long length, step;         /* segment length and spacing                 */
    long m;                    /* transform length (>= length)               */
    int detrend;               /* 1: remove each segment's mean              */
} psd_setup;

static double window_at(int window, long i, long length)
{
    double a = two_pi * (double)i / (double)length;
    switch (window) {
    case HANN: return 0.5 - 0.5 * cos(a);
    case HAMMING: return 0.54 - 0.46 * cos(a);
    case BLACKMAN: return 0.42 - 0.5 * cos(a) + 0.08 * cos(2 * a);
    default: return 1.0;
    }
}

/* density[0 .. m/2] of x[0 .. n); returns the number of bins. */
static long direct_psd(const double *x, long n, const psd_setup *p, double fs, double *density)
{
    long bins = p->m / 2 + 1, count = 1 + (n - p->length) / p->step;
    double u = 0;
    for (long i = 0; i < p->length; i++)
        u += window_at(p->window, i, p->length) * window_at(p->window, i, p->length);
    for (long k = 0; k < bins; k++)
        density[k] = 0;
    for (long s = 0; s < count; s++) {
        const double *seg = x + s * p->step;
        double mean = 0;
        for (long i = 0; p->detrend && i < p->length; i++)
            mean += seg[i] / (double)p->length;
        for (long k = 0; k < bins; k++) {
            double re = 0, im = 0;
            for (long i = 0; i < p->length; i++) {
                double v = (seg[i] - mean) * window_at(p->window, i, p->length);
                double a = two_pi * (double)((k * i) % p->m) / (double)p->m;
                re += v * cos(a);
                im -= v * sin(a);
            }
            density[k] += re * re + im * im;
        }
    }
    for (long k = 0; k < bins; k++)
        density[k] *= (k == 0 || 2 * k == p->m ? 1.0 : 2.0) / (fs * u * (double)count);
    return bins;
}

/* The results the block documents, from a density: the peak bin (k >= 1,
   the first of equals), the vertex of the parabola through the log
   densities of it and its neighbours (when both are above 1e-12 of it,
   the left one not above it, and the parabola opens downward), and
   sum P df. */
static void psd_results(const double *density, long bins, double df, double *peak_hz,
                        double *interp_hz, double *mean_square)
{
    long peak = 1;
    for (long k = 2; k < bins; k++)
        if (density[k] > density[peak])
            peak = k;
    double where = (double)peak;
    if (peak + 1 < bins && density[peak - 1] > 1e-12 * density[peak] &&
        density[peak + 1] > 1e-12 * density[peak] && density[peak - 1] <= density[peak]) {
        double a = log(density[peak - 1]), b = log(density[peak]), g = log(density[peak + 1]);
        if (a - 2 * b + g < 0)
            where += 0.5 * (a - g) / (a - 2 * b + g);
    }
    *peak_hz = (double)peak * df;
    *interp_hz = where * df;
    *mean_square = 0;
    for (long k = 0; k < bins; k++)
        *mean_square += density[k] * df;
}

/* Compare column `col` of a psd CSV with the direct density, bin by bin:
   1e-9 relative, and 1e-12 of the largest density absolute (bins that
   are zero in exact arithmetic come out at rounding level). */
static void check_density(const bs_csv *csv, int col, const double *want, long bins, double df,
                          const char *what, int line)
{
    if (bs_csv_rows(csv) != bins) {
        bs_test_fail(__FILE__, line, "%s: %d rows, want %ld", what, bs_csv_rows(csv), bins);
        return;
    }
    double top = 0;
    for (long k = 0; k < bins; k++)
        top = fmax(top, want[k]);
    for (long k = 0; k < bins; k++) {
        double f = bs_csv_get(csv, (int)k, 0), got = bs_csv_get(csv, (int)k, col);
        if (!(fabs(f - (double)k * df) <= 1e-12 * fmax(1, f)) ||
            !(fabs(got - want[k]) <= 1e-9 * want[k] + 1e-12 * top)) {
            bs_test_fail(__FILE__, line, "%s: bin %ld: f = %.12g, P = %.12g; want %.12g, %.12g",
                         what, k, f, got, (double)k * df, want[k]);
            return;
        }
    }
}

/* ---- psd ----------------------------------------------------------------- */

/* 2 sin(2 pi 5 t) + 0.5 at 100 Hz over [0, 10): rectangular periodogram. */
void test_sinks_periodogram(void)
{
    const double A = 2, b = 0.5, fs = 100, n = 1000;
    const double ms = A * A / 2 + b * b;
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/sinks_periodogram.yaml", NULL, "sinks_periodogram", &r) == 0);

    CHECK_CLOSE(RESULT(r, "p", "src", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "p", "src", "peak_rad_s"), two_pi * 5.0, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "p", "src", "resolution_hz"), fs / n, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "p", "src", "resolution_rad_s"), two_pi * fs / n, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "p", "src", "mean_square"), ms, 1e-9, 0);
    /* Zero-padding to 4000 points: bins every 0.025 Hz, same total. */
    CHECK_CLOSE(RESULT(r, "padded", "src", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "padded", "src", "resolution_hz"), fs / 4000, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "padded", "src", "mean_square"), ms, 1e-9, 0);
    /* start: 5 keeps [5, 10): 500 samples, 25 periods. */
    CHECK_CLOSE(RESULT(r, "late", "src", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "late", "src", "resolution_hz"), fs / 500, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "late", "src", "mean_square"), ms, 1e-9, 0);
    /* A width-2 input [1; 3] * src: one spectrum per element. */
    CHECK_CLOSE(RESULT(r, "pair", "g[1]", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "pair", "g[1]", "mean_square"), ms, 1e-9, 0);
    CHECK_CLOSE(RESULT(r, "pair", "g[2]", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "pair", "g[2]", "mean_square"), 9 * ms, 1e-9, 0);

    /* The density itself: A^2 N/(2 fs) at 5 Hz, b^2 N/fs at DC, 0 elsewhere. */
    bs_csv *csv = bs_csv_read(bs_test_out("sinks_periodogram", "p.csv"));
    if (csv) {
        CHECK(bs_csv_cols(csv) == 3);
        CHECK_STR(bs_csv_name(csv, 0), "f_hz");
        CHECK_STR(bs_csv_name(csv, 1), "omega_rad_s");
        CHECK_STR(bs_csv_name(csv, 2), "src");
        CHECK(bs_csv_rows(csv) == 501);
        for (int k = 0; k < bs_csv_rows(csv); k++) {
            double f = k * fs / n;
            double want = k == 0 ? b * b * n / fs : k == 50 ? A * A * n / (2 * fs) : 0.0;
            CHECK_CLOSE(bs_csv_get(csv, k, 0), f, 1e-12, 1e-12);
            CHECK_CLOSE(bs_csv_get(csv, k, 1), two_pi * f, 1e-12, 1e-12);
            CHECK_CLOSE(bs_csv_get(csv, k, 2), want, 1e-9, 1e-12);
        }
        bs_csv_free(csv);
    }
    csv = bs_csv_read(bs_test_out("sinks_periodogram", "padded_psd.csv"));
    if (csv) {
        CHECK(bs_csv_rows(csv) == 2001);
        bs_csv_free(csv);
    }
    csv = bs_csv_read(bs_test_out("sinks_periodogram", "pair.csv"));
    if (csv) {
        CHECK(bs_csv_cols(csv) == 4);
        CHECK_STR(bs_csv_name(csv, 2), "g[1]");
        CHECK_STR(bs_csv_name(csv, 3), "g[2]");
        bs_csv_free(csv);
    }
    bs_results_free(r);
}

/* 2 sin(2 pi 5 t) + bias, Welch with 200-sample segments (bins 0.5 Hz). */
void test_sinks_welch(void)
{
    const double A = 2, b = 0.5, fs = 100, L = 200;
    const char *const windowed[] = {"hann", "hamming", "blackman"};
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/sinks_welch.yaml", NULL, "sinks_welch", &r) == 0);

    for (int i = 0; i < 3; i++) {
        CHECK_CLOSE(RESULT(r, windowed[i], "small", "peak_hz"), 5.0, 0, 1e-12);
        CHECK_CLOSE(RESULT(r, windowed[i], "small", "peak_rad_s"), two_pi * 5.0, 1e-12, 0);
        CHECK_CLOSE(RESULT(r, windowed[i], "small", "mean_square"), A * A / 2 + b * b, 1e-9, 0);
    }
    CHECK_CLOSE(RESULT(r, "hann", "small", "resolution_hz"), fs / L, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "blackman", "small", "resolution_hz"), fs / 800, 1e-12, 0);
    /* Hann's side bins are equal, so the interpolated peak stays put. */
    CHECK_CLOSE(RESULT(r, "hann", "small", "peak_interp_hz"), 5.0, 0, 1e-6);
    /* A bias of 3 would leak into bin 1 above the sine; detrend removes it. */
    CHECK_CLOSE(RESULT(r, "detrended", "large", "peak_hz"), 5.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "detrended", "large", "mean_square"), A * A / 2, 1e-9, 0);

    /* Hann, U = 3L/8: DC b L/2 and bin 1 -b L/4 give P = 2 b^2 L/(3 fs)
       and b^2 L/(3 fs); the sine's bin 10 A L/4 and bins 9, 11 -A L/8
       give A^2 L/(3 fs) and A^2 L/(12 fs). */
    bs_csv *csv = bs_csv_read(bs_test_out("sinks_welch", "hann.csv"));
    if (csv) {
        CHECK(bs_csv_rows(csv) == 101);
        CHECK_CLOSE(bs_csv_at(csv, 2, 0.0), 2 * b * b * L / (3 * fs), 1e-9, 0);
        CHECK_CLOSE(bs_csv_at(csv, 2, 0.5), b * b * L / (3 * fs), 1e-9, 0);
        CHECK_CLOSE(bs_csv_at(csv, 2, 1.0), 0.0, 0, 1e-12);
        CHECK_CLOSE(bs_csv_at(csv, 2, 4.5), A * A * L / (12 * fs), 1e-9, 0);
        CHECK_CLOSE(bs_csv_at(csv, 2, 5.0), A * A * L / (3 * fs), 1e-9, 0);
        CHECK_CLOSE(bs_csv_at(csv, 2, 5.5), A * A * L / (12 * fs), 1e-9, 0);
        CHECK_CLOSE(bs_csv_at(csv, 2, 6.0), 0.0, 0, 1e-12);
        bs_csv_free(csv);
    }
    /* and every estimate, bin by bin, against direct sums (the windows'
       shapes, the segments' overlap, padding, detrending) */
    static const struct {
        const char *block;
        int window;
        long m;
        double bias;
        int detrend;
    } est[] = {{"hann", HANN, 200, 0.5, 0}, {"hamming", HAMMING, 200, 0.5, 0},
               {"blackman", BLACKMAN, 800, 0.5, 0}, {"detrended", HANN, 200, 3, 1}};
    static double x[1000], density[401];
    for (size_t i = 0; i < sizeof est / sizeof est[0]; i++) {
        for (int k = 0; k < 1000; k++)
            x[k] = est[i].bias + A * sin(two_pi * 5 * (k * (1.0 / fs)));
        psd_setup p = {est[i].window, 200, 100, est[i].m, est[i].detrend};
        long bins = direct_psd(x, 1000, &p, fs, density);
        char file[64];
        snprintf(file, sizeof file, "%s.csv", est[i].block);
        csv = bs_csv_read(bs_test_out("sinks_welch", file));
        check_density(csv, 2, density, bins, fs / (double)est[i].m, est[i].block, __LINE__);
        bs_csv_free(csv);
    }
    bs_results_free(r);
}

/* ---- scope --------------------------------------------------------------- */

/* 0.25 + 1.5 sin(2 pi t) and the clock, every 0.0025 s over [0, 4]. */
void test_sinks_scope(void)
{
    const double A = 1.5, b = 0.25, dt = 0.0025;
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/sinks_scope.yaml", NULL, "sinks_scope", &r) == 0);

    bs_csv *csv = bs_csv_read(bs_test_out("sinks_scope", "sc.csv"));
    if (csv) {
        CHECK(bs_csv_cols(csv) == 3);
        CHECK_STR(bs_csv_name(csv, 0), "t");
        CHECK_STR(bs_csv_name(csv, 1), "src");
        CHECK_STR(bs_csv_name(csv, 2), "clk");
        CHECK(bs_csv_rows(csv) == 1601);
        for (int i = 0; i < bs_csv_rows(csv); i++) {
            double t = i * dt;       /* exactly: t0 + k dt, never a sum of steps */
            CHECK(bs_csv_get(csv, i, 0) == t);
            CHECK_CLOSE(bs_csv_get(csv, i, 1), b + A * sin(two_pi * t), 0, 1e-12);
            CHECK_CLOSE(bs_csv_get(csv, i, 2), t, 0, 1e-12);
        }
        bs_csv_free(csv);
    }

    /* The extrema fall on grid points; the window [3, 4] holds 401
       samples: a whole period of 400 (mean square b^2 + A^2/2 exactly,
       by discrete orthogonality) plus t = 4 (value b). */
    CHECK_CLOSE(RESULT(r, "sc", "src", "final"), b, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "src", "min"), b - A, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "src", "max"), b + A, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "src", "amplitude"), A, 0, 1e-6);
    CHECK_CLOSE(RESULT(r, "sc", "src", "rms"),
                sqrt((400 * (b * b + A * A / 2) + b * b) / 401), 1e-9, 0);
    /* The clock: t_j = 3 + j/400, j = 0..400, so mean t^2 =
       9 + 6 mean(j)/400 + mean(j^2)/400^2 with mean(j) = 200 and
       mean(j^2) = 400 * 801 / 6. */
    CHECK_CLOSE(RESULT(r, "sc", "clk", "final"), 4.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "min"), 0.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "max"), 4.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "amplitude"), 0.5, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "sc", "clk", "rms"),
                sqrt(9 + 6 * 200.0 / 400 + (400 * 801 / 6.0) / (400.0 * 400)), 1e-9, 0);
    bs_results_free(r);
}

/* labels and file rename the columns and the output; without them the
   columns are the drivers' names, with [k] for a wide signal. */
void test_sinks_scope_labels(void)
{
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/sinks_scope_labels.yaml", NULL, "sinks_scope_labels", &r) == 0);

    bs_csv *csv = bs_csv_read(bs_test_out("sinks_scope_labels", "named_columns.csv"));
    if (csv) {
        CHECK(bs_csv_cols(csv) == 4);
        CHECK_STR(bs_csv_name(csv, 1), "one");
        CHECK_STR(bs_csv_name(csv, 2), "two");
        CHECK_STR(bs_csv_name(csv, 3), "time");
        CHECK(bs_csv_rows(csv) == 11);
        CHECK_CLOSE(bs_csv_at(csv, 2, 0.5), 2.0, 0, 1e-12);
        CHECK_CLOSE(bs_csv_at(csv, 3, 0.7), 0.7, 0, 1e-12);
        bs_csv_free(csv);
    }
    CHECK_CLOSE(RESULT(r, "named", "one", "final"), 1.0, 0, 1e-12);
    CHECK_CLOSE(RESULT(r, "named", "two", "rms"), 2.0, 1e-12, 0);
    CHECK_CLOSE(RESULT(r, "named", "time", "max"), 1.0, 0, 1e-12);

    csv = bs_csv_read(bs_test_out("sinks_scope_labels", "plain.csv"));
    if (csv) {
        CHECK(bs_csv_cols(csv) == 4);
        CHECK_STR(bs_csv_name(csv, 0), "t");
        CHECK_STR(bs_csv_name(csv, 1), "k[1]");
        CHECK_STR(bs_csv_name(csv, 2), "k[2]");
        CHECK_STR(bs_csv_name(csv, 3), "clk");
        bs_csv_free(csv);
    }
    CHECK_CLOSE(RESULT(r, "plain", "k[2]", "final"), 2.0, 0, 1e-12);
    bs_results_free(r);
}

/* ---- Every estimate, against direct sums ------------------------------------- */

/* tests/models/sinks_spectra.yaml: one signal with energy between bins
   and at the Nyquist frequency, analysed six ways.  Each CSV is the
   direct-sum density to 1e-9; the peak bin is that of the direct density
   (to rounding: a neighbour is 1e-3 away); the interpolated peak is the vertex computed from it (1e-9 of a
   bin), and lies off the bin -- the peak at 5.33 Hz is not symmetric
   about any bin -- between the bin and 5.33 Hz; mean_square is sum P df,
   and for the rectangular periodogram also the mean of x^2 (Parseval,
   whatever the padding: so the Nyquist bin's single weight is checked
   at even and odd transform lengths). */
void test_sinks_spectra(void)
{
    static const struct {
        const char *block;
        int welch, window;
        long segment;
        double overlap;
        long nfft;               /* 0: no padding                              */
        int detrend;
        double start, stop;      /* the record, s                              */
    } cases[] = {
        {"per", 0, RECTANGULAR, 0, 0, 0, 0, 0, 10},
        {"per_odd", 0, RECTANGULAR, 0, 0, 1001, 0, 0, 10},
        {"per_hamming", 0, HAMMING, 0, 0, 2048, 0, 0, 10},
        {"welch_blackman", 1, BLACKMAN, 256, 0.25, 512, 1, 0, 10},
        {"welch_rect", 1, RECTANGULAR, 128, 0.5, 0, 0, 1, 9},
        {"welch_hann", 1, HANN, 100, 0, 0, 0, 0, 10},
    };
    const double fs = 100, f1 = 5.33;
    double x[1000], mean_x2 = 0;
    for (int k = 0; k < 1000; k++) {
        double t = k * (1.0 / fs);
        x[k] = 0.5 + 2 * sin(two_pi * 5.33 * t) + 0.7 * sin(two_pi * 37.1 * t + 0.3) +
               sin(two_pi * 50 * t + two_pi / 4);
        mean_x2 += x[k] * x[k] / 1000;
    }
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/sinks_spectra.yaml", NULL, "sinks_spectra", &r) == 0);
    static double density[2048 / 2 + 1];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        long first = (long)(cases[i].start * fs), n = (long)((cases[i].stop - cases[i].start) * fs);
        psd_setup p = {cases[i].window, cases[i].welch ? cases[i].segment : n, 0, 0,
                       cases[i].detrend};
        p.step = cases[i].welch ? p.length - (long)floor(cases[i].overlap * (double)p.length) : n;
        p.m = cases[i].nfft ? cases[i].nfft : p.length;
        long bins = direct_psd(x + first, n, &p, fs, density);
        double df = fs / (double)p.m, peak, interp, ms;
        psd_results(density, bins, df, &peak, &interp, &ms);
        char file[64];
        snprintf(file, sizeof file, "%s.csv", cases[i].block);
        bs_csv *csv = bs_csv_read(bs_test_out("sinks_spectra", file));
        CHECK(bs_csv_cols(csv) == 3);
        check_density(csv, 2, density, bins, df, cases[i].block, __LINE__);
        bs_csv_free(csv);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "peak_hz"), peak, 1e-14, 0); /* the bin */
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "peak_rad_s"), two_pi * peak, 1e-15, 0);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "peak_interp_hz"), interp, 0, 1e-9 * df);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "peak_interp_rad_s"), two_pi * interp, 0,
                    1e-9 * two_pi * df);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "resolution_hz"), df, 1e-15, 0);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "resolution_rad_s"), two_pi * df, 1e-15, 0);
        CHECK_CLOSE(RESULT(r, cases[i].block, "x", "mean_square"), ms, 1e-9, 0);
        /* off a symmetric peak: the vertex moves from the bin towards 5.33 Hz */
        if (!(fabs(interp - peak) > 0.05 * df && fabs(interp - f1) < fabs(peak - f1)))
            bs_test_fail(__FILE__, __LINE__, "%s: the vertex %.6g Hz is not between the bin "
                         "%.6g Hz and %g Hz", cases[i].block, interp, peak, f1);
        if (!cases[i].welch && cases[i].window == RECTANGULAR)
            CHECK_CLOSE(RESULT(r, cases[i].block, "x", "mean_square"), mean_x2, 1e-9, 0);
    }
    bs_results_free(r);
}

/* ---- Many tables: written in batches, formatted in parallel ------------------- */

/* 70 scopes, each of (k+1) sin t over [0, 2] at 1 ms: more files than one
   batch holds open (64) and enough numbers (280 000) to be formatted on
   several threads (run/files.c).  Every file must hold exactly its own
   scope's numbers (sin t at t = i/1000, times k + 1, is what the blocks
   compute too: the round trip of the shortest form is exact), every
   other one also as .npy, and the results must list the files in the
   order of the tables. */
void test_sinks_many_tables(void)
{
    enum { SCOPES = 70, ROWS = 2001 };
    bs_error err;
    bs_diagram *d = bs_diagram_new("many tables");
    int rc = bs_diagram_set_simulation(d, "stop", "2", &err);
    rc = rc ? rc : bs_diagram_set_simulation(d, "output_interval", "0.001", &err);
    char name[32], value[64], wire[32];
    for (int k = 0; k < SCOPES && !rc; k++) {
        snprintf(name, sizeof name, "src%02d", k);
        snprintf(value, sizeof value, "%d", k + 1);
        rc = bs_diagram_add_block(d, name, "sine", &err);
        rc = rc ? rc : bs_diagram_set_block_parameter(d, name, "amplitude", value, &err);
        snprintf(wire, sizeof wire, "scope%02d", k);
        rc = rc ? rc : bs_diagram_add_block(d, wire, "scope", &err);
        if (!rc && k % 2)
            rc = bs_diagram_set_block_parameter(d, wire, "format", "[csv, npy]", &err);
        rc = rc ? rc : bs_diagram_connect(d, name, wire, &err);
    }
    CHECK(rc == 0);
    bs_model *m = rc == 0 ? bs_model_build(d, NULL, 0, &err) : NULL;
    bs_diagram_free(d);
    CHECK(m != NULL);
    if (!m)
        return;
    bs_run_options opt = bs_test_options("sinks_many_tables");
    bs_results *r = NULL;
    CHECK(bs_model_run(m, &opt, &r, &err) == 0);
    CHECK(r && bs_results_file_count(r) == SCOPES + SCOPES / 2);
    for (int k = 0, i = 0; r && k < SCOPES; k++) {
        const char *by, *path = bs_results_file(r, i++, &by);
        snprintf(wire, sizeof wire, "scope%02d", k);
        CHECK_STR(by, wire);
        snprintf(name, sizeof name, "scope%02d.csv", k);
        CHECK(strstr(path, name) != NULL);
        if (k % 2) {           /* its .npy right after its CSV */
            path = bs_results_file(r, i++, &by);
            CHECK_STR(by, wire);
            snprintf(name, sizeof name, "scope%02d.npy", k);
            CHECK(strstr(path, name) != NULL);
            struct stat st;    /* a header, then the numbers (test_formats reads them) */
            CHECK(stat(bs_test_out("sinks_many_tables", name), &st) == 0 &&
                  st.st_size > ROWS * 2 * 8 && st.st_size < ROWS * 2 * 8 + 4096);
        }
        snprintf(name, sizeof name, "scope%02d.csv", k);
        bs_csv *c = bs_csv_read(bs_test_out("sinks_many_tables", name));
        CHECK(c && bs_csv_rows(c) == ROWS && bs_csv_cols(c) == 2);
        int wrong = 0;
        for (int row = 0; c && row < bs_csv_rows(c); row++) {
            double t = bs_csv_get(c, row, 0);
            wrong += t != row * 0.001 && fabs(t - row * 0.001) > 1e-12;
            wrong += bs_csv_get(c, row, 1) != (k + 1) * sin(t);
        }
        CHECK(wrong == 0);
        bs_csv_free(c);
    }
    /* the same files by block: each scope's own, in the order written */
    int blocks_with_files = 0;
    for (int b = 0; r && b < bs_results_block_count(r); b++) {
        const char *who = bs_results_block(r, b, NULL);
        int k = -1, n = bs_results_block_file_count(r, b);
        if (sscanf(who, "scope%d", &k) != 1)
            continue;
        blocks_with_files++;
        CHECK(n == (k % 2 ? 2 : 1));
        for (int i = 0; i < n; i++) {
            snprintf(value, sizeof value, "/scope%02d.%s", k, i ? "npy" : "csv");
            CHECK(strstr(bs_results_block_file(r, b, i), value) != NULL);
        }
    }
    CHECK(blocks_with_files == SCOPES);
    bs_results_free(r);
    bs_model_free(m);
}
