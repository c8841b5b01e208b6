/*
 * road_iso8608.c -- a random road of an ISO 8608 class: the height and
 * rate under a wheel driven over it at speed V.
 *
 * ISO 8608 (Mechanical vibration -- Road surface profiles -- Reporting of
 * measured data) classifies roads by the one-sided displacement PSD of
 * their profile, fitted as
 *     Gd(n) = Gd(n0) (n / n0)^-w,   n0 = 0.1 cycles/m, w = 2,
 * n the spatial frequency (cycles/m), Gd in m^2/(cycles/m) = m^3.  Its
 * class table gives Gd(n0) in 10^-6 m^3, each class a factor 4 (two
 * factors 2) wide, by its lower limit, geometric mean and upper limit:
 *     A      -     16     32        E   2048   4096   8192
 *     B     32     64    128        F   8192  16384  32768
 *     C    128    256    512        G  32768  65536 131072
 *     D    512   1024   2048        H 131072 262144      -
 * `class` takes the geometric mean (C: 256e-6 m^3); `roughness` gives
 * Gd(n0) itself.  The band defaults to 0.011 .. 2.83 cycles/m (wavelengths
 * 91 m down to 0.35 m), the band the class fit is commonly quoted over;
 * the standard's notes suggest 0.01 cycles/m as the lowest worth
 * measuring for on-road vehicles, and up to 10 cycles/m.
 *
 * How the profile is made (once, in init): a sum of harmonics with
 * random phases (as in Agostinacchio, Ciampa and Olita, "The vibrations
 * induced by surface irregularities in road pavements -- a Matlab
 * approach", European Transport Research Review 6, 2014),
 *     z(x) = sum_k A_k cos(2 pi n_k x + phi_k),
 *     n_k = k / Lp,  A_k = sqrt(2 Gd(n_k) dn),  dn = 1 / Lp,
 * over every n_k in [n_min, n_max], phi_k = 2 pi bs_random_uniform(seed, k).
 * Lp is the profile's length (the distance the run covers, unless given),
 * N = Lp / spacing samples; one inverse real FFT (FFTW, opened by the
 * first init, blocksim/library.h) gives z at the N samples, a second one
 * (the coefficients times i 2 pi n_k) its exact slope dz/dx there.  Each
 * harmonic carries exactly Gd(n_k) dn of variance, so the periodogram of
 * the whole profile is Gd at every n_k; a shorter window's estimate
 * scatters about it as any PSD estimate of a random signal does.
 *
 * The wheel is at x = offset + V (t - t0) (wrapped: the profile repeats
 * every Lp, so a rear wheel at offset -(l1 + l2), same seed, meets
 * exactly what the front wheel met (l1 + l2)/V earlier, from the first
 * instant).  The default length follows the run's stop time: give
 * `length` to drive runs of different lengths over one road.  Between samples z is the cubic Hermite interpolant of the
 * values and slopes (error ~ (2 pi n spacing)^4 / 384 of a harmonic's
 * amplitude: 1e-3 at n_max with the default spacing), so the height is
 * continuously differentiable; output 2 (`rate`) is V times its
 * derivative, consistent with output 1 (`height`).  The same seed, class,
 * length and spacing give the same road, bit for bit.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>

#include "blocksim/block.h"

enum { P_CLASS, P_ROUGHNESS, P_SPEED, P_SEED, P_LENGTH, P_SPACING, P_N_MIN, P_N_MAX,
       P_WAVINESS, P_OFFSET };

static const bs_param_spec params[] = {
    {"class", BS_P_STRING, "C", 0, "ISO 8608 road class A..H (its geometric mean Gd(n0))",
     "A|B|C|D|E|F|G|H"},
    {"roughness", BS_P_NUMBER, NULL, 0, "Gd(n0) in m^3 at n0 = 0.1 cycles/m, instead of a class"},
    {"speed", BS_P_NUMBER, NULL, 1, "the wheel's speed V (m/s, > 0)"},
    {"seed", BS_P_NUMBER, "0", 0, "which road: a whole number from 0 to 2^53"},
    {"length", BS_P_NUMBER, NULL, 0, "the profile's length Lp (m; default: the distance the run "
     "covers); it repeats after that"},
    {"spacing", BS_P_NUMBER, "0.05", 0, "distance between profile samples (m)"},
    {"n_min", BS_P_NUMBER, "0.011", 0, "lowest spatial frequency in the profile (cycles/m)"},
    {"n_max", BS_P_NUMBER, "2.83", 0, "highest spatial frequency (cycles/m, at most "
     "1/(4 spacing))"},
    {"waviness", BS_P_NUMBER, "2", 0, "the exponent w of Gd(n) = Gd(n0) (n/n0)^-w"},
    {"offset", BS_P_NUMBER, "0", 0, "the wheel's position on the profile at the start (m)"},
    {0}
};

/* ISO 8608's classes: the geometric mean of Gd(n0), 10^-6 m^3 (above). */
static const double class_mean[] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
static const double n0 = 0.1;                 /* cycles/m                     */
static const double two_pi = 6.283185307179586476925286766559;

typedef struct {
    long n;                    /* samples, N                                 */
    double spacing, length;    /* h and Lp = N h (m)                         */
    double *z, *slope;         /* z and dz/dx at x = j h                     */
    double rms;                /* the profile's rms height, sqrt(sum A^2/2)  */
    long harmonics;            /* how many n_k fell in the band              */
} road;

/* FFTW, opened by the first init (blocksim/library.h); fftw3.h gives the types */
static struct {
    __typeof__(fftw_malloc) *malloc;                  /* aligned buffers        */
    __typeof__(fftw_free) *free;                      /* and their release      */
    __typeof__(fftw_plan_dft_c2r_1d) *plan_c2r;       /* an inverse real plan   */
    __typeof__(fftw_execute_dft_c2r) *execute_c2r;    /* it, on given arrays    */
    __typeof__(fftw_destroy_plan) *destroy_plan;      /* a plan's release       */
} fftw;

static const bs_dl_symbol fftw_symbols[] = {
    {"fftw_malloc", &fftw.malloc},
    {"fftw_free", &fftw.free},
    {"fftw_plan_dft_c2r_1d", &fftw.plan_c2r},
    {"fftw_execute_dft_c2r", &fftw.execute_c2r},
    {"fftw_destroy_plan", &fftw.destroy_plan},
    {NULL, NULL}
};

static bs_dl_library fftw_library = {
    .soname = BS_FFTW_SONAME, .package = BS_FFTW_PACKAGE,
    .purpose = "the ISO 8608 road's profile (FFTW)", .symbols = fftw_symbols,
};

/* ---- Setup ----------------------------------------------------------------- */

static int positive(bs_setup *s, int which, const char *what)
{
    const bs_value *v = bs_setup_param(s, which);
    if (v->n && !(v->num > 0 && isfinite(v->num)))
        return bs_setup_error(s, v, "%s must be positive, not %g", what, v->num);
    return 0;
}

static int setup(bs_setup *s)
{
    const bs_value *cls = bs_setup_param(s, P_CLASS), *rough = bs_setup_param(s, P_ROUGHNESS);
    const bs_value *seed = bs_setup_param(s, P_SEED), *spacing = bs_setup_param(s, P_SPACING);
    const bs_value *n_min = bs_setup_param(s, P_N_MIN), *n_max = bs_setup_param(s, P_N_MAX);
    const bs_value *w = bs_setup_param(s, P_WAVINESS), *off = bs_setup_param(s, P_OFFSET);
    if (rough->n && cls->given)
        return bs_setup_error(s, rough, "give a class or a roughness Gd(n0), not both");
    if (positive(s, P_ROUGHNESS, "roughness (m^3)") || positive(s, P_SPEED, "speed (m/s)") ||
        positive(s, P_LENGTH, "length (m)") || positive(s, P_SPACING, "spacing (m)") ||
        positive(s, P_N_MIN, "n_min (cycles/m)"))
        return -1;
    if (!(seed->num >= 0 && seed->num <= 0x1p53 && seed->num == floor(seed->num)))
        return bs_setup_error(s, seed, "seed must be a whole number from 0 to 2^53, not %g",
                              seed->num);
    if (!(n_max->num > n_min->num && n_max->num <= 0.25 / spacing->num))
        return bs_setup_error(s, n_max, "n_max must be above n_min (%g) and at most "
                              "1/(4 spacing) = %g cycles/m (four samples to its wavelength), "
                              "not %g", n_min->num, 0.25 / spacing->num, n_max->num);
    if (!isfinite(w->num))
        return bs_setup_error(s, w, "waviness must be a finite number, not %g", w->num);
    if (!isfinite(off->num))
        return bs_setup_error(s, off, "offset must be a finite number (m), not %g", off->num);
    if (bs_setup_ports(s, 0, 2) < 0)
        return -1;
    bs_setup_output_name(s, 0, "height");
    bs_setup_output_name(s, 1, "rate");
    return 0;
}

/* ---- Init: the profile ----------------------------------------------------- */

static void release(bs_ctx *c)
{
    road *r = c->data;
    if (r) {
        free(r->z);
        free(r);
    }
    c->data = NULL;
}

/* The harmonics' coefficients X_k = (A_k / 2) e^(i phi_k) (times
   i 2 pi n_k for the slope), so that FFTW's unnormalised inverse
   transform, z_j = sum_k X_k e^(2 pi i j k / N) over k and its mirror,
   is sum_k A_k cos(2 pi n_k x_j + phi_k). */
static void coefficients(const bs_ctx *c, const road *r, double gd0, int slope,
                         fftw_complex *X, double *variance, long *count)
{
    const bs_value *p = c->p;
    unsigned long long seed = (unsigned long long)p[P_SEED].num;
    double dn = 1.0 / r->length;
    *variance = 0.0;
    *count = 0;
    for (long k = 0; k <= r->n / 2; k++) {
        double n = (double)k * dn;
        X[k][0] = X[k][1] = 0.0;
        if (k == 0 || 2 * k == r->n || n < p[P_N_MIN].num || n > p[P_N_MAX].num)
            continue;
        double gd = gd0 * pow(n / n0, -p[P_WAVINESS].num);
        double a = sqrt(2.0 * gd * dn), phi = two_pi * bs_random_uniform(seed, (unsigned long long)k);
        double re = 0.5 * a * cos(phi), im = 0.5 * a * sin(phi);
        if (slope) {                                  /* times i 2 pi n */
            double w = two_pi * n, t = re;
            re = -w * im;
            im = w * t;
        }
        X[k][0] = re;
        X[k][1] = im;
        *variance += 0.5 * a * a;
        (*count)++;
    }
}

static int init(bs_ctx *c)
{
    const bs_value *p = c->p;
    double V = p[P_SPEED].num, h = p[P_SPACING].num;
    double length = p[P_LENGTH].n ? p[P_LENGTH].num : V * (bs_run_t1(c) - bs_run_t0(c));
    double samples = ceil(length / h - 1e-9);
    if (samples < 4)
        samples = 4;
    if (samples > 1e9)
        return bs_block_error(c, "a profile of %.3g m at %g m spacing is %.3g samples: make it "
                              "shorter or coarser", length, h, samples);
    long n = (long)samples;
    char what[96];
    snprintf(what, sizeof what, "a road profile of %ld samples", n);
    if (bs_run_reserve(c, (double)n * 4 * sizeof(double), what))
        return -1;
    bs_error err;
    if (bs_dl_open(&fftw_library, &err))
        return bs_block_error(c, "%s", err.message);
    road *r = calloc(1, sizeof *r);
    if (!r)
        return bs_block_error(c, "out of memory");
    c->data = r;
    r->n = n;
    r->spacing = h;
    r->length = (double)n * h;
    r->z = malloc(2 * (size_t)n * sizeof *r->z);
    fftw_complex *X = fftw.malloc(((size_t)n / 2 + 1) * sizeof *X);
    double *out = fftw.malloc((size_t)n * sizeof *out);
    if (!r->z || !X || !out) {
        fftw.free(X);
        fftw.free(out);
        release(c);
        return bs_block_error(c, "out of memory for the road profile");
    }
    r->slope = r->z + n;
    bs_dl_serial_begin();
    fftw_plan plan = fftw.plan_c2r((int)n, X, out, FFTW_ESTIMATE);
    bs_dl_serial_end();
    double gd0 = p[P_ROUGHNESS].n ? p[P_ROUGHNESS].num : 1e-6 * class_mean[p[P_CLASS].str[0] - 'A'];
    double variance;
    for (int pass = 0; plan && pass < 2; pass++) {     /* heights, then slopes */
        coefficients(c, r, gd0, pass, X, &variance, &r->harmonics);
        fftw.execute_c2r(plan, X, out);
        memcpy(pass ? r->slope : r->z, out, (size_t)n * sizeof *out);
    }
    if (plan) {
        bs_dl_serial_begin();
        fftw.destroy_plan(plan);
        bs_dl_serial_end();
    }
    fftw.free(X);
    fftw.free(out);
    if (!plan) {
        release(c);
        return bs_block_error(c, "FFTW could not plan a transform of %ld samples", n);
    }
    if (r->harmonics == 0) {
        double lowest = 1.0 / r->length;
        release(c);
        return bs_block_error(c, "no harmonic of a %g m profile (every %g cycles/m) falls in "
                              "[n_min, n_max] = [%g, %g]: make it longer", (double)n * h,
                              lowest, p[P_N_MIN].num, p[P_N_MAX].num);
    }
    r->rms = sqrt(variance);
    return 0;
}

/* ---- Run: interpolation ---------------------------------------------------- */

static void output(bs_ctx *c)
{
    const road *r = c->data;
    double V = c->p[P_SPEED].num, h = r->spacing;
    double x = fmod(c->p[P_OFFSET].num + V * (c->t - bs_run_t0(c)), r->length);
    if (x < 0)
        x += r->length;
    long j = (long)(x / h);
    if (j >= r->n)                 /* x a rounding error below Lp */
        j = r->n - 1;
    long k = j + 1 == r->n ? 0 : j + 1;
    double u = x / h - (double)j, u2 = u * u, u3 = u2 * u;
    double z0 = r->z[j], z1 = r->z[k], s0 = h * r->slope[j], s1 = h * r->slope[k];
    c->y[0][0] = (2 * u3 - 3 * u2 + 1) * z0 + (u3 - 2 * u2 + u) * s0 + (3 * u2 - 2 * u3) * z1 +
                 (u3 - u2) * s1;
    c->y[1][0] = V / h * ((6 * u2 - 6 * u) * (z0 - z1) + (3 * u2 - 4 * u + 1) * s0 +
                          (3 * u2 - 2 * u) * s1);
}

static int finish(bs_ctx *c)
{
    const road *r = c->data;
    bs_report(c, NULL, "rms", r->rms);
    bs_report(c, NULL, "length", r->length);
    bs_report(c, NULL, "harmonics", (double)r->harmonics);
    return 0;
}

const bs_block_type bs_road_iso8608_block = {
    .name = "road_iso8608",
    .summary = "random road of an ISO 8608 class (A..H or Gd(n0)) at speed V: height and rate, "
               "made once with FFTW",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .init = init,
    .output = output,
    .finish = finish,
    .release = release,
    .linear = 1,       /* no inputs, no states: affine in (x, u) */
};
