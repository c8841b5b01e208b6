/*
 * psd.c -- power spectral density of each input element (FFTW3).
 *
 * The block samples its input every 1/fs seconds (fs = sample_rate, Hz)
 * and keeps the samples in [start, stop): a record of duration D gives
 * N = D fs samples, so the bins fall on multiples of 1/D Hz.  start
 * defaults to the run's start time, stop to its stop time; a stop later
 * than the run's end is the run's end (a shortened run analyses what it
 * has).  A sample at the stop time itself is not in the record, so a
 * record [0, 20) at 1000 Hz is exactly 20000 samples.  The buffer
 * is preallocated and the FFTW plan made (FFTW_ESTIMATE) in init; sample()
 * only copies numbers, and finish() runs the transforms.  FFTW itself is
 * opened by the first psd block's init (blocksim/library.h): a model without one
 * never loads it.
 *
 * Definition.  For samples x[0..L-1] (after removing their mean when
 * detrend = "mean"), a window w (periodic, as for spectral analysis:
 * hann 0.5 - 0.5 cos(2 pi n/L), hamming 0.54 - 0.46 cos(2 pi n/L),
 * blackman 0.42 - 0.5 cos(2 pi n/L) + 0.08 cos(4 pi n/L), rectangular 1),
 * U = sum w[n]^2, and X_k the DFT of x w zero-padded to M = nfft points:
 *
 *   P(f_k) = c_k |X_k|^2 / (fs U),   f_k = k fs / M  (Hz),  k = 0..M/2,
 *   c_k = 1 for k = 0 and for k = M/2 when M is even, c_k = 2 otherwise.
 *
 * P is one-sided, in (signal unit)^2 / Hz, and sum_k P(f_k) fs/M equals
 * sum (x w)^2 / U: the mean square of x for the rectangular window
 * (Parseval, exactly), an estimate of it for the others.
 *   periodogram  one transform of the whole record (L = N, M = nfft or N).
 *   welch        segments of L = `segment` samples starting every
 *                L - floor(overlap L) samples, as many as fit; P is the
 *                mean of their periodograms (M = nfft or L).  segment and
 *                overlap only matter here.
 *
 * Output: a table in the run's results (written as FILE, default
 * "<block>.csv", when the run writes files), columns f_hz, omega_rad_s,
 * then one density column per input element named by its label, in
 * unit^2/Hz when the input's `unit` is given.  Results per
 * element: "peak_hz"/"peak_rad_s", the bin of the largest density with
 * k >= 1 (k = 0 only when the rest is below 1e-24 of it: a constant);
 * "peak_interp_hz"/"peak_interp_rad_s", the vertex of a parabola through
 * the log density of that bin and its neighbours (the bin itself when a
 * neighbour is below 1e-12 of it, or above it -- bin 0 can be, since the
 * peak is sought from k = 1, and the vertex would then leave the bin);
 * "resolution_hz"/
 * "resolution_rad_s" = fs/M; "mean_square" = sum P fs/M.
 */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "blocksim/block.h"

enum { P_SAMPLE_RATE, P_METHOD, P_WINDOW, P_SEGMENT, P_OVERLAP, P_NFFT, P_DETREND,
       P_FILE, P_START, P_STOP, P_UNIT };

static const bs_param_spec params[] = {
    {"sample_rate", BS_P_NUMBER, "100", 0, "sampling rate fs (Hz)"},
    {"method", BS_P_STRING, "periodogram", 0, "periodogram (one transform) or welch (segments)",
     "periodogram|welch"},
    {"window", BS_P_STRING, "rectangular", 0, "rectangular, hann, hamming or blackman",
     "rectangular|hann|hamming|blackman"},
    {"segment", BS_P_NUMBER, "256", 0, "welch: samples per segment (>= 8)"},
    {"overlap", BS_P_NUMBER, "0.5", 0, "welch: overlap of segments, a fraction in [0, 1)"},
    {"nfft", BS_P_NUMBER, NULL, 0, "zero-pad each transform to this length (default: no padding)"},
    {"detrend", BS_P_STRING, "none", 0, "none, or mean: subtract each segment's mean",
     "none|mean"},
    {"file", BS_P_STRING, NULL, 0, "output CSV file (default: <block name>.csv)"},
    {"start", BS_P_NUMBER, NULL, 0, "ignore samples before this time (default: the start time)"},
    {"stop", BS_P_NUMBER, NULL, 0, "ignore samples from this time on (default: the stop time)"},
    {"unit", BS_P_STRING, NULL, 0, "unit of the input: the densities are in unit^2/Hz"},
    {0}
};

enum { M_PERIODOGRAM, M_WELCH };
enum { W_RECTANGULAR, W_HANN, W_HAMMING, W_BLACKMAN };
enum { D_NONE, D_MEAN };
static const char *const method_names[] = {"periodogram", "welch", NULL};
static const char *const window_names[] = {"rectangular", "hann", "hamming", "blackman", NULL};
static const char *const detrend_names[] = {"none", "mean", NULL};

static const double two_pi = 6.283185307179586476925286766559;

typedef struct {
    int method, window_type, detrend; /* M_*, W_*, D_*                      */
    double fs;                 /* sample rate (Hz)                          */
    double t_from, t_to;       /* record times [start, stop), less a hair   */
    int width;                 /* input elements: one spectrum each         */
    long capacity;             /* samples preallocated per element          */
    long n;                    /* samples recorded                          */
    double *samples;           /* width x capacity, one element per row     */
    long nfft;                 /* transform length M (the plan's)           */
    long array_size;           /* doubles in `in` and `weights`; M <= it    */
    double *in;                /* FFTW input: windowed, zero-padded samples */
    fftw_complex *out;         /* FFTW output: array_size/2 + 1 bins        */
    double *weights;           /* window values for one transform           */
    double *density;           /* width x (array_size/2 + 1)                */
    fftw_plan plan;            /* r2c of length nfft, in -> out             */
    char file[256];            /* output file name (claimed in init)        */
} psd;

/* FFTW, opened by the first init (blocksim/library.h); fftw3.h gives the types */
static struct {
    __typeof__(fftw_malloc) *malloc;               /* SIMD-aligned buffers      */
    __typeof__(fftw_free) *free;                   /* and their release         */
    __typeof__(fftw_plan_dft_r2c_1d) *plan_r2c;    /* a real-to-complex plan    */
    __typeof__(fftw_execute) *execute;             /* one transform of a plan   */
    __typeof__(fftw_destroy_plan) *destroy_plan;   /* a plan's release          */
} fftw;

static const bs_dl_symbol fftw_symbols[] = {
    {"fftw_malloc", &fftw.malloc},
    {"fftw_free", &fftw.free},
    {"fftw_plan_dft_r2c_1d", &fftw.plan_r2c},
    {"fftw_execute", &fftw.execute},
    {"fftw_destroy_plan", &fftw.destroy_plan},
    {NULL, NULL}
};

static bs_dl_library fftw_library = {
    .soname = BS_FFTW_SONAME, .package = BS_FFTW_PACKAGE,
    .purpose = "the psd block's transforms (FFTW)", .symbols = fftw_symbols,
};

/* FFTW's planner is not thread-safe (fftw_execute is): runs of a model on
   several threads, and every other user of FFTW, plan and destroy plans
   one at a time, under the loader's one lock for such calls. */
static fftw_plan plan_r2c(long n, double *in, fftw_complex *out)
{
    bs_dl_serial_begin();
    fftw_plan p = fftw.plan_r2c((int)n, in, out, FFTW_ESTIMATE);
    bs_dl_serial_end();
    return p;
}

static void destroy_plan(fftw_plan p)
{
    bs_dl_serial_begin();
    fftw.destroy_plan(p);
    bs_dl_serial_end();
}

/* ---- Setup: check the parameters ----------------------------------------- */

static int lookup(const char *const *names, const char *s)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(names[i], s) == 0)
            return i;
    return -1;
}

static int is_count(double v, double least)
{
    return v >= least && v <= INT_MAX && v == floor(v);
}

static int setup(bs_setup *s)
{
    const bs_value *rate = bs_setup_param(s, P_SAMPLE_RATE);
    const bs_value *method = bs_setup_param(s, P_METHOD);
    const bs_value *window = bs_setup_param(s, P_WINDOW);
    const bs_value *segment = bs_setup_param(s, P_SEGMENT);
    const bs_value *overlap = bs_setup_param(s, P_OVERLAP);
    const bs_value *nfft = bs_setup_param(s, P_NFFT);
    const bs_value *detrend = bs_setup_param(s, P_DETREND);
    const bs_value *file = bs_setup_param(s, P_FILE);
    const bs_value *start = bs_setup_param(s, P_START);
    const bs_value *stop = bs_setup_param(s, P_STOP);
    if (!(rate->num > 0 && isfinite(rate->num)))
        return bs_setup_error(s, rate, "sample_rate must be positive (Hz), not %g", rate->num);
    if (lookup(method_names, method->str) < 0)
        return bs_setup_error(s, method, "unknown method \"%s\": use periodogram or welch",
                              method->str);
    if (lookup(window_names, window->str) < 0)
        return bs_setup_error(s, window, "unknown window \"%s\": use rectangular, hann, "
                              "hamming or blackman", window->str);
    if (!is_count(segment->num, 8))
        return bs_setup_error(s, segment, "segment must be a whole number of samples >= 8, "
                              "not %g", segment->num);
    if (!(overlap->num >= 0 && overlap->num < 1))
        return bs_setup_error(s, overlap, "overlap must be a fraction in [0, 1), not %g",
                              overlap->num);
    if (nfft->n && !is_count(nfft->num, 1))
        return bs_setup_error(s, nfft, "nfft must be a whole number of samples >= 1, not %g",
                              nfft->num);
    if (nfft->n && lookup(method_names, method->str) == M_WELCH && nfft->num < segment->num)
        return bs_setup_error(s, nfft, "nfft %g is shorter than the segment (%g): "
                              "it can only zero-pad", nfft->num, segment->num);
    if (lookup(detrend_names, detrend->str) < 0)
        return bs_setup_error(s, detrend, "unknown detrend \"%s\": use none or mean",
                              detrend->str);
    if (file->str && file->str[0] == '\0')
        return bs_setup_error(s, file, "file must not be empty");
    if (start->n && !isfinite(start->num))
        return bs_setup_error(s, start, "start must be a finite time, not %g", start->num);
    if (stop->n && !isfinite(stop->num))
        return bs_setup_error(s, stop, "stop must be a finite time, not %g", stop->num);
    if (start->n && stop->n && !(stop->num > start->num))
        return bs_setup_error(s, stop, "stop %g must be after start %g", stop->num, start->num);
    if (bs_setup_ports(s, 1, 0) < 0)
        return -1;
    bs_setup_input_name(s, 0, "in");
    bs_setup_sample_period(s, 1.0 / rate->num);
    return 0;
}

/* ---- Init: buffers and the plan ------------------------------------------ */

static void release(bs_ctx *c)
{
    psd *d = c->data;
    if (!d)
        return;
    if (d->plan)
        destroy_plan(d->plan);
    fftw.free(d->in);
    fftw.free(d->out);
    free(d->weights);
    free(d->density);
    free(d->samples);
    free(d);
    c->data = NULL;
}

static int fail(bs_ctx *c, const char *what)
{
    release(c);
    return bs_block_error(c, "%s", what);
}

static int init(bs_ctx *c)
{
    const bs_value *p = c->p;
    double fs = p[P_SAMPLE_RATE].num;
    int method = lookup(method_names, p[P_METHOD].str);
    long capacity = bs_run_max_samples(c);

    /* The samples fall at t0 + k/fs: expect those in [start, stop). */
    double t0 = bs_run_t0(c), t1 = bs_run_t1(c);
    double start = p[P_START].n ? p[P_START].num : t0;
    double stop = p[P_STOP].n ? fmin(p[P_STOP].num, t1) : t1;
    double first = start > t0 ? ceil((start - t0) * fs - 1e-6) : 0;
    double end = fmin(ceil((stop - t0) * fs - 1e-6), (double)capacity);
    long expected = end > first ? (long)(end - first) : 0;
    long length = method == M_WELCH ? (long)p[P_SEGMENT].num : expected;
    long nfft = p[P_NFFT].n ? (long)p[P_NFFT].num : length;
    if (expected == 0)
        return bs_block_error(c, "no samples to analyse: start %g is not before the "
                              "stop time %g", start, stop);
    if (expected < length)
        return bs_block_error(c, "segment %ld is longer than the record (%ld samples "
                              "from %g to %g)", length, expected, start, stop);
    if (nfft < length)
        return bs_block_error(c, "nfft %ld is shorter than the record (%ld samples "
                              "from %g to %g): it can only zero-pad", nfft, length, start, stop);
    if (nfft > INT_MAX)
        return bs_block_error(c, "a transform of %ld samples is too long", nfft);
    /* every buffer below: samples, the transform's input, window, output
       (complex) and one density per signal -- as the scope, a mistake
       rather than a recording when it passes 2 GiB */
    double array = method == M_PERIODOGRAM && capacity > nfft ? capacity : nfft;
    double bytes = ((double)capacity * c->uw[0] + 2 * array +
                    (array / 2 + 1) * (2 + c->uw[0])) * sizeof(double);
    char what[96];
    snprintf(what, sizeof what, "%ld samples of %d signals and their transforms", capacity,
             c->uw[0]);
    if (bs_run_reserve(c, bytes, what))
        return -1;

    bs_error err;
    if (bs_dl_open(&fftw_library, &err))
        return bs_block_error(c, "%s", err.message);
    psd *d = calloc(1, sizeof *d);
    if (!d)
        return bs_block_error(c, "out of memory");
    c->data = d;
    d->method = method;
    d->window_type = lookup(window_names, p[P_WINDOW].str);
    d->detrend = lookup(detrend_names, p[P_DETREND].str);
    d->fs = fs;
    d->t_from = start - 1e-6 / fs;          /* a hair, against rounding in t */
    d->t_to = stop - 1e-6 / fs;
    d->width = c->uw[0];
    d->capacity = capacity;
    d->nfft = nfft;
    /* A periodogram of a record of another length than expected (an
       interrupted run) is replanned in finish: its arrays hold the buffer. */
    d->array_size = method == M_PERIODOGRAM && capacity > nfft ? capacity : nfft;
    size_t bins = (size_t)d->array_size / 2 + 1;
    d->samples = malloc((size_t)capacity * (size_t)d->width * sizeof *d->samples);
    d->in = fftw.malloc((size_t)d->array_size * sizeof *d->in);
    d->out = fftw.malloc(bins * sizeof *d->out);
    d->weights = malloc((size_t)d->array_size * sizeof *d->weights);
    d->density = malloc(bins * (size_t)d->width * sizeof *d->density);
    if (!d->samples || !d->in || !d->out || !d->weights || !d->density)
        return fail(c, "out of memory for the spectrum buffers");
    d->plan = plan_r2c(nfft, d->in, d->out);
    if (!d->plan)
        return fail(c, "FFTW could not plan the transform");
    const char *file = p[P_FILE].str;
    int len = file ? snprintf(d->file, sizeof d->file, "%s", file)
                   : snprintf(d->file, sizeof d->file, "%s.csv", bs_block_name(c));
    if (len < 0 || len >= (int)sizeof d->file)
        return fail(c, "output file name is too long");
    return bs_file_claim(c, d->file);
}

static void sample(bs_ctx *c)
{
    psd *d = c->data;
    if (c->t < d->t_from || c->t >= d->t_to || d->n >= d->capacity)
        return;
    for (int j = 0; j < d->width; j++)
        d->samples[j * d->capacity + d->n] = c->u[0][j];
    d->n++;
}

/* ---- Finish: transforms, file, results ----------------------------------- */

static double window_value(int window, long i, long length)
{
    double a = two_pi * (double)i / (double)length;
    switch (window) {
    case W_HANN:     return 0.5 - 0.5 * cos(a);
    case W_HAMMING:  return 0.54 - 0.46 * cos(a);
    case W_BLACKMAN: return 0.42 - 0.5 * cos(a) + 0.08 * cos(2.0 * a);
    default:         return 1.0;
    }
}

/* density[0..nfft/2] of the samples x: the mean periodogram of `count`
   segments of `length` samples, `step` apart (u = sum of window^2). */
static void spectrum(psd *d, const double *x, long length, long step, long count,
                     double u, double *density)
{
    long bins = d->nfft / 2 + 1;
    for (long k = 0; k < bins; k++)
        density[k] = 0.0;
    for (long s = 0; s < count; s++) {
        const double *seg = x + s * step;
        double mean = 0.0;
        if (d->detrend == D_MEAN) {
            for (long i = 0; i < length; i++)
                mean += seg[i];
            mean /= (double)length;
        }
        for (long i = 0; i < length; i++)
            d->in[i] = (seg[i] - mean) * d->weights[i];
        for (long i = length; i < d->nfft; i++)
            d->in[i] = 0.0;
        fftw.execute(d->plan);
        for (long k = 0; k < bins; k++)
            density[k] += d->out[k][0] * d->out[k][0] + d->out[k][1] * d->out[k][1];
    }
    /* One-sided: every bin but DC (and Nyquist, for even M) stands for
       itself and its negative-frequency mirror. */
    double scale = 1.0 / (d->fs * u * (double)count);
    for (long k = 0; k < bins; k++)
        density[k] *= (k == 0 || 2 * k == d->nfft) ? scale : 2.0 * scale;
}

/* The label of element k: its driver's name (bs_input_label), for the
   CSV column and the results alike, and as the signal_label slot. */
static int signal_label(const bs_ctx *c, int k, char *buf, size_t size)
{
    if (k < 0 || k >= c->uw[0])
        return -1;
    bs_input_label(c, 0, k, buf, size);
    return 0;
}

static void report_element(bs_ctx *c, const psd *d, const double *density, const char *label)
{
    long bins = d->nfft / 2 + 1;
    double df = d->fs / (double)d->nfft;
    long peak = bins > 1 ? 1 : 0;
    for (long k = 2; k < bins; k++)
        if (density[k] > density[peak])
            peak = k;
    if (peak > 0 && !(density[peak] > 1e-24 * density[0]))
        peak = 0;                           /* nothing but DC: a constant */
    double where = (double)peak;
    if (peak >= 1 && peak + 1 < bins && density[peak - 1] > 1e-12 * density[peak]
        && density[peak + 1] > 1e-12 * density[peak]
        && density[peak - 1] <= density[peak]) {            /* else: on its bin */
        double a = log(density[peak - 1]), b = log(density[peak]), g = log(density[peak + 1]);
        double curvature = a - 2.0 * b + g;
        if (curvature < 0)
            where += 0.5 * (a - g) / curvature;
    }
    double mean_square = 0.0;
    for (long k = 0; k < bins; k++)
        mean_square += density[k] * df;
    double peak_hz = (double)peak * d->fs / (double)d->nfft;
    bs_report(c, label, "peak_hz", peak_hz);
    bs_report(c, label, "peak_rad_s", two_pi * peak_hz);
    bs_report(c, label, "peak_interp_hz", where * df);
    bs_report(c, label, "peak_interp_rad_s", two_pi * where * df);
    bs_report(c, label, "resolution_hz", df);
    bs_report(c, label, "resolution_rad_s", two_pi * df);
    bs_report(c, label, "mean_square", mean_square);
}

static int finish(bs_ctx *c)
{
    psd *d = c->data;
    char label[256];
    long length = d->method == M_WELCH ? (long)c->p[P_SEGMENT].num : d->n;
    long step = length - (long)floor(c->p[P_OVERLAP].num * (double)length);
    if (step < 1)
        step = 1;
    long count = length > 0 && d->n >= length ? 1 + (d->n - length) / step : 0;
    if (d->method == M_PERIODOGRAM && count > 0 && length != d->nfft) {
        if (c->p[P_NFFT].n && length > d->nfft)
            return bs_block_error(c, "the record has %ld samples, more than nfft (%ld)",
                                  length, d->nfft);
        if (!c->p[P_NFFT].n) {          /* a record of another length than planned */
            destroy_plan(d->plan);
            d->nfft = length;
            d->plan = plan_r2c(d->nfft, d->in, d->out);
            if (!d->plan)
                return bs_block_error(c, "FFTW could not plan a transform of %ld samples",
                                      length);
        }
    }
    double u = 0.0;
    for (long i = 0; i < length && count > 0; i++) {
        d->weights[i] = window_value(d->window_type, i, length);
        u += d->weights[i] * d->weights[i];
    }
    if (!(u > 0))
        count = 0;

    long bins = count > 0 ? d->nfft / 2 + 1 : 0;
    bs_table *t = bs_table_new(c, d->file, 2 + d->width, bins);
    if (!t)
        return -1;
    bs_table_set_column(t, 0, "f_hz", "Hz");
    bs_table_set_column(t, 1, "omega_rad_s", "rad/s");
    const char *unit = c->p[P_UNIT].str;
    char density_unit[80] = "";
    if (unit)
        snprintf(density_unit, sizeof density_unit, "%.60s^2/Hz", unit);
    for (int j = 0; j < d->width; j++) {
        signal_label(c, j, label, sizeof label);
        size_t len = strlen(label);  /* the column says its unit, as a scope's does */
        if (unit && len + sizeof density_unit + 4 <= sizeof label)
            snprintf(label + len, sizeof label - len, " [%.70s]", density_unit);
        if (bs_table_set_column(t, 2 + j, label, density_unit))
            return bs_block_error(c, "out of memory");
    }
    if (count == 0) {
        int quiet = bs_run_partial(c);      /* an interrupted run says so itself */
        if (!quiet && d->method == M_WELCH)
            bs_block_warning(c, "no spectrum: %ld samples recorded, fewer than one "
                             "segment (%ld)", d->n, length);
        else if (!quiet)
            bs_block_warning(c, "no spectrum: no samples recorded");
        return 0;
    }
    for (int j = 0; j < d->width; j++)
        spectrum(d, d->samples + j * d->capacity, length, step, count, u,
                 d->density + j * bins);
    for (long k = 0; k < bins; k++) {
        double *row = bs_table_append(t);
        double hz = (double)k * d->fs / (double)d->nfft;
        row[0] = hz;
        row[1] = two_pi * hz;
        for (int j = 0; j < d->width; j++)
            row[2 + j] = d->density[j * bins + k];
    }
    for (int j = 0; j < d->width; j++) {
        signal_label(c, j, label, sizeof label);
        report_element(c, d, d->density + j * bins, label);
    }
    return 0;
}

const bs_block_type bs_psd_block = {
    .name = "psd",
    .summary = "power spectral density (periodogram or Welch) of each input element, to a CSV",
    .params = params,
    .setup = setup,
    .init = init,
    .sample = sample,
    .finish = finish,
    .release = release,
    .linear = 1,
    .signal_label = signal_label,
};
