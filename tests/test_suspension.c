/*
 * test_suspension.c -- the suspension study (models/suspension.yaml, and
 * with the swaps of models/swaps/) against independent reference values.
 *
 * The reference numbers below are copied from ../shared/reference/
 * suspension.json (computed there with exact polynomial arithmetic and a
 * closed-form response, cross-checked by two ODE solvers to ten digits);
 * each constant names its key, so the project builds and passes without
 * that file.  Each test runs one variant of the model once and checks all
 * it can from that run:
 *
 *   transfer_functions  the four Figure 8 blocks' num/den as the engine
 *                       resolves them, vs num.* and den.*; -p c1 moves them
 *   c3000               the default run: steady amplitudes (Figures 8 and
 *                       11), road and mode-1 free responses at t = 1, 2, 5,
 *                       the mode-1 spectrum, Figure 8 = Figure 11 throughout
 *   c1000, c6000        the damping sweep of part g
 *   mode2, partd        the other free responses of parts c and d
 *   state_space         swaps/state_space.yaml: fig8_X_Y1 as a state_space block
 *   asymmetric          the same and Figure 8 = Figure 11 with c1 != c2,
 *                       k1 != k2 and the wheels in phase
 *   kerb                swaps/kerb.yaml: Figure 8 settles where statics says
 *   zero_padded         tests/models/suspension_free.yaml (Figure 3 alone):
 *                       the zero-padded spectral peaks, and the interpolated
 *                       peak of the plain periodogram near them
 *
 * Tolerances: steady amplitudes 1e-4 relative (half peak-to-peak of the
 * 0.5 ms samples of the last quarter of the run: sampling costs ~1e-5);
 * point values 1e-6 relative + 1e-9 absolute (rtol 1e-10 in the model);
 * Figure 8 against Figure 11, two different realisations of the same
 * equations, 1e-7 absolute at every output time; spectra 1e-9 relative
 * (a bin is an exact multiple of 2 pi / 20 s).  Scopes of Figures 8 and
 * 11 record mm and mrad (scale 1000); comparisons are made in m and rad.
 */
#include <math.h>
#include <pthread.h>
#include <string.h>

#include "test.h"
#include "util.h"

#define MODEL "models/suspension.yaml"

/* ---- Reference values (../shared/reference/suspension.json) ------------- */

/* den.s4 .. den.s0 and num.<TF>.s3 .. s0, c1 = c2 = 3000 */
static const double den_ref[5] = {5000000.0, 34500000.0, 401250000.0, 1125000000.0,
                                  5625000000.0};
static const struct {
    const char *block;
    double num[4];
} num_ref[] = {
    {"fig8_X_Y1", {7500000.0, 108750000.0, 675000000.0, 3375000000.0}},       /* num.X/Y1 */
    {"fig8_Theta_Y1", {-6000000.0, -82500000.0, -450000000.0, -2250000000.0}}, /* num.Theta/Y1 */
    {"fig8_X_Y2", {7500000.0, 97500000.0, 450000000.0, 2250000000.0}},         /* num.X/Y2 */
    {"fig8_Theta_Y2", {9000000.0, 112500000.0, 450000000.0, 2250000000.0}},    /* num.Theta/Y2 */
};

/* cNNNN.X_ss_amp_m, cNNNN.Theta_ss_amp_rad */
static const double c1000_x_amp = 4.106565253e-05, c1000_theta_amp = 0.001302319589;
static const double c3000_x_amp = 0.0001185296332, c3000_theta_amp = 0.002196470325;
static const double c6000_x_amp = 0.0003359892889, c6000_theta_amp = 0.003626085957;

/* x(t=T) and theta(t=T) for T = 1, 2, 5 */
static const double times[3] = {1, 2, 5};
typedef struct {
    double x[3], theta[3];
} trajectory;
static const trajectory road_c3000 = {                     /* road_c3000.* */
    {-0.0003110224204, -0.0001485854566, 0.0001147737777},
    {-0.00022859501, -0.002154774727, 0.001248184291}};
static const trajectory free_mode1 = {                     /* free_mode1_paper_ic.* */
    {0.002739088113, 0.1496309843, -0.002494428584},
    {-0.001307111544, -0.07137896472, 0.001189924589}};
static const trajectory free_mode2 = {                     /* free_mode2_paper_ic.* */
    {0.06766018358, 0.007552253792, 9.262370442e-06},
    {0.1134683773, 0.01266643173, 1.551574337e-05}};
static const trajectory free_partd = {                     /* free_partd_ic.* */
    {0.00300169479, 0.001212112847, -1.424232322e-05},
    {0.00499928444, 0.0001396805165, 7.673683588e-06}};

/* psd_modeN_paper_ic.x_peak_periodogram_rad_s, psd.periodogram_resolution_rad_s */
static const double psd_mode1_peak = 5.026548246, psd_mode2_peak = 6.283185307;
/* psd_modeN_paper_ic.x_peak_zero_padded_rad_s */
static const double psd_mode1_padded = 5.067829107, psd_mode2_padded = 6.308196385;
static const double psd_resolution = 0.3141592654;
static const double mode1_wd = 4.967586354, mode2_wd = 6.168110393;   /* modeN.wd */

/* ---- Helpers ------------------------------------------------------------- */

/* Scopes of Figures 8 and 11 record mm / mrad; their columns: */
#define TO_SI 1e-3
#define FIG8_X "fig8_x [mm]"
#define FIG8_THETA "fig8_theta [mrad]"
#define FIG11_X "fig11_x [mm]"
#define FIG11_THETA "fig11_theta [mrad]"


/* Run the model (with a swap file, or NULL) and overrides into tag/; NULL
   results (and a failure) if the run fails. */
static bs_results *run_with(const char *model, const char *swap, const char *const *overrides,
                            const char *tag)
{
    bs_results *r = NULL;
    int rc = bs_test_run_with(model, swap, overrides, tag, &r);
    if (rc != 0) {
        bs_test_fail(__FILE__, __LINE__, "%s (%s): run returned %d", model, tag, rc);
        bs_results_free(r);
        return NULL;
    }
    return r;
}

static bs_results *run(const char *model, const char *const *overrides, const char *tag)
{
    return run_with(model, NULL, overrides, tag);
}

/* Column `name` of file `file` written by run `tag`, loaded whole;
   *col receives its index (-1, and a failure, if absent). */
static bs_csv *column(const char *tag, const char *file, const char *name, int *col)
{
    bs_csv *c = bs_csv_read(bs_test_out(tag, file));
    *col = bs_csv_col(c, name);
    if (c && *col < 0)
        bs_test_fail(__FILE__, __LINE__, "%s/%s has no column \"%s\"", tag, file, name);
    return c;
}

/* x and theta at t = 1, 2, 5 from two scopes, times `scale` (to m, rad). */
static void check_trajectory(const char *tag, const char *x_file, const char *x_col,
                             const char *theta_file, const char *theta_col, double scale,
                             const trajectory *want, int line)
{
    int cx, ct;
    bs_csv *x = column(tag, x_file, x_col, &cx);
    bs_csv *theta = column(tag, theta_file, theta_col, &ct);
    for (int i = 0; i < 3 && cx >= 0 && ct >= 0; i++) {
        double gx = scale * bs_csv_at(x, cx, times[i]);
        double gt = scale * bs_csv_at(theta, ct, times[i]);
        if (!(fabs(gx - want->x[i]) <= 1e-9 + 1e-6 * fabs(want->x[i])))
            bs_test_fail(__FILE__, line, "%s: %s(t=%g) = %.10g, want %.10g", tag, x_col,
                         times[i], gx, want->x[i]);
        if (!(fabs(gt - want->theta[i]) <= 1e-9 + 1e-6 * fabs(want->theta[i])))
            bs_test_fail(__FILE__, line, "%s: %s(t=%g) = %.10g, want %.10g", tag, theta_col,
                         times[i], gt, want->theta[i]);
    }
    bs_csv_free(x);
    bs_csv_free(theta);
}

/* Two scope columns, sample by sample: same times, values within tol
   after scaling to model units. */
static void check_same(const char *tag_a, const char *file_a, const char *col_a,
                       const char *tag_b, const char *file_b, const char *col_b,
                       double tol, int line)
{
    int ca, cb;
    bs_csv *a = column(tag_a, file_a, col_a, &ca);
    bs_csv *b = column(tag_b, file_b, col_b, &cb);
    if (ca >= 0 && cb >= 0) {
        int n = bs_csv_rows(a);
        if (n < 2 || n != bs_csv_rows(b))
            bs_test_fail(__FILE__, line, "%s has %d rows, %s %d", file_a, n, file_b,
                         bs_csv_rows(b));
        double worst = 0;
        int worst_row = 0;
        for (int i = 0; i < n && n == bs_csv_rows(b); i++) {
            if (bs_csv_get(a, i, 0) != bs_csv_get(b, i, 0)) {
                bs_test_fail(__FILE__, line, "row %d: t = %.17g and %.17g", i,
                             bs_csv_get(a, i, 0), bs_csv_get(b, i, 0));
                break;
            }
            double d = TO_SI * fabs(bs_csv_get(a, i, ca) - bs_csv_get(b, i, cb));
            if (!(d <= worst)) {
                worst = d;
                worst_row = i;
            }
        }
        if (!(worst <= tol))
            bs_test_fail(__FILE__, line, "%s vs %s: differ by %.3g at t = %g (tolerance %g)",
                         col_a, col_b, worst, bs_csv_get(a, worst_row, 0), tol);
    }
    bs_csv_free(a);
    bs_csv_free(b);
}

/* Steady amplitudes of Figures 8 and 11, and the two figures sample by
   sample, for one run of the main model. */
static void check_road(const bs_results *r, const char *tag, double x_amp, double theta_amp,
                       int line)
{
    const char *x_scope[2] = {"fig8_bounce", "fig11_bounce"};
    const char *x_col[2] = {FIG8_X, FIG11_X};
    const char *theta_scope[2] = {"fig8_pitch", "fig11_pitch"};
    const char *theta_col[2] = {FIG8_THETA, FIG11_THETA};
    for (int f = 0; f < 2; f++) {
        double gx = TO_SI * bs_test_result(r, x_scope[f], x_col[f], "amplitude", __FILE__, line);
        double gt = TO_SI * bs_test_result(r, theta_scope[f], theta_col[f], "amplitude", __FILE__, line);
        if (!(fabs(gx - x_amp) <= 1e-4 * x_amp))
            bs_test_fail(__FILE__, line, "%s: %s amplitude %.10g m, want %.10g", tag,
                         x_scope[f], gx, x_amp);
        if (!(fabs(gt - theta_amp) <= 1e-4 * theta_amp))
            bs_test_fail(__FILE__, line, "%s: %s amplitude %.10g rad, want %.10g", tag,
                         theta_scope[f], gt, theta_amp);
    }
    check_same(tag, "fig8_bounce.csv", FIG8_X, tag, "fig11_bounce.csv", FIG11_X, 1e-7, line);
    check_same(tag, "fig8_pitch.csv", FIG8_THETA, tag, "fig11_pitch.csv", FIG11_THETA, 1e-7,
               line);
}

/* The periodogram peaks of Figure 3's bounce and pitch over [0, 20) s.
   The reference gives x's; a free response from a mode shape is that
   mode in x and in θ alike, so θ's peak is the same bin. */
static void check_spectrum(const bs_results *r, double peak, int line)
{
    CHECK_CLOSE(bs_test_result(r, "fig3_bounce_psd", "fig3_x", "peak_rad_s", __FILE__, line),
                peak, 1e-9, 0);
    CHECK_CLOSE(bs_test_result(r, "fig3_pitch_psd", "fig3_theta", "peak_rad_s", __FILE__, line),
                peak, 1e-9, 0);
    CHECK_CLOSE(bs_test_result(r, "fig3_bounce_psd", "fig3_x", "resolution_rad_s", __FILE__, line),
                psd_resolution, 1e-9, 0);
    CHECK_CLOSE(bs_test_result(r, "fig3_pitch_psd", "fig3_theta", "resolution_rad_s", __FILE__,
                               line), psd_resolution, 1e-9, 0);
}

/* ---- Part e: the transfer functions as the engine reads them ------------- */

/* The numbers of parameter `key` of block `name`, as the model resolved
   them; *n gets their count. */
typedef struct {
    const double *v;
    int n;
} numbers;

static numbers param(const bs_model *m, const char *name, const char *key, int line)
{
    int rows = 0, cols = 0;
    numbers out = {bs_model_block_numbers(m, name, key, &rows, &cols), 0};
    if (!out.v)
        bs_test_fail(__FILE__, line, "no numbers for %s.%s", name, key);
    out.n = rows * cols;
    return out;
}

/* Cramer's rule written as polynomials in s of the parameters: at the
   paper's values the coefficients are the reference's, exactly (all are
   integers well below 2^53).  With -p c1=1000 they follow: den's s^3
   coefficient m (c2 l2^2 + c1 l1^2) + J (c1 + c2) = 2.55e7, X/Y1's s^3
   coefficient J c1 = 2.5e6, and the slider gain fig11_c1 reads 1000. */
void test_suspension_transfer_functions(void)
{
    bs_model *m = bs_test_load(MODEL, NULL);
    if (!m)
        return;
    for (size_t t = 0; t < sizeof num_ref / sizeof num_ref[0]; t++) {
        numbers num = param(m, num_ref[t].block, "num", __LINE__);
        numbers den = param(m, num_ref[t].block, "den", __LINE__);
        CHECK(num.n == 4);   /* a failure here fails the test: no silent skip */
        CHECK(den.n == 5);
        for (int k = 0; k < 4 && num.n == 4; k++)
            CHECK_CLOSE(num.v[k], num_ref[t].num[k], 1e-15, 0);
        for (int k = 0; k < 5 && den.n == 5; k++)
            CHECK_CLOSE(den.v[k], den_ref[k], 1e-15, 0);
    }
    bs_model_free(m);

    const char *const soft[] = {"c1=1000", NULL};
    m = bs_test_load(MODEL, soft);
    if (!m)
        return;
    numbers num = param(m, "fig8_X_Y1", "num", __LINE__);
    numbers den = param(m, "fig8_Theta_Y2", "den", __LINE__);
    numbers slider = param(m, "fig11_c1", "gain", __LINE__);
    CHECK(num.n == 4 && den.n == 5 && slider.n == 1);
    if (num.n == 4 && den.n == 5 && slider.n == 1) {
        CHECK_CLOSE(num.v[0], 2.5e6, 1e-15, 0);
        CHECK_CLOSE(den.v[1], 2.55e7, 1e-15, 0);
        CHECK_CLOSE(slider.v[0], 1000, 0, 0);
    }
    bs_model_free(m);
}

/* ---- Parts c and f: the default run --------------------------------------- */

/* The model as shipped: c = 3000, Figure 3 from mode 1's shape, 60 s. */
void test_suspension_c3000(void)
{
    bs_results *r = run(MODEL, NULL, "susp_c3000");
    if (!r)
        return;
    check_road(r, "susp_c3000", c3000_x_amp, c3000_theta_amp, __LINE__);
    check_trajectory("susp_c3000", "fig8_bounce.csv", FIG8_X, "fig8_pitch.csv", FIG8_THETA,
                     TO_SI, &road_c3000, __LINE__);
    check_trajectory("susp_c3000", "fig11_bounce.csv", FIG11_X, "fig11_pitch.csv",
                     FIG11_THETA, TO_SI, &road_c3000, __LINE__);
    check_trajectory("susp_c3000", "fig3_bounce.csv", "fig3_x [m]", "fig3_pitch.csv",
                     "fig3_theta [rad]", 1.0, &free_mode1, __LINE__);
    check_spectrum(r, psd_mode1_peak, __LINE__);
    bs_results_free(r);
}

/* ---- Part g: the damping sweep -------------------------------------------- */

/* The slowest transient at c = 1000 decays as e^(-0.44 t): the full 60 s. */
void test_suspension_c1000(void)
{
    const char *const ov[] = {"c1=1000", "c2=1000", NULL};
    bs_results *r = run(MODEL, ov, "susp_c1000");
    if (r)
        check_road(r, "susp_c1000", c1000_x_amp, c1000_theta_amp, __LINE__);
    bs_results_free(r);
}

/* At c = 6000 it decays as e^(-2.6 t): 20 s (window [15, 20]) is plenty. */
void test_suspension_c6000(void)
{
    const char *const ov[] = {"c1=6000", "c2=6000", "T_end=20", NULL};
    bs_results *r = run(MODEL, ov, "susp_c6000");
    if (r)
        check_road(r, "susp_c6000", c6000_x_amp, c6000_theta_amp, __LINE__);
    bs_results_free(r);
}

/* ---- Parts c and d: the other free responses ------------------------------ */

/* Mode 2's shape: its trajectory and its spectrum over [0, 20). */
void test_suspension_mode2(void)
{
    const char *const ov[] = {"x0=0.5963", "theta0=1", "T_end=20", NULL};
    bs_results *r = run(MODEL, ov, "susp_mode2");
    if (!r)
        return;
    check_trajectory("susp_mode2", "fig3_bounce.csv", "fig3_x [m]", "fig3_pitch.csv",
                     "fig3_theta [rad]", 1.0, &free_mode2, __LINE__);
    check_spectrum(r, psd_mode2_peak, __LINE__);
    bs_results_free(r);
}

/* Part d's x(0) = 14 mm, θ(0) = 0.05 rad: the trajectory, and mode 2
   dominating the spectra.  The two modes' peaks are broad (mode 2's
   half-power band, 2 zeta2 wn2 = 4.3 rad/s, reaches over mode 1) and
   overlap, so the single peak of each spectrum is not exactly on mode
   2's bin of parts c (6.28 rad/s) -- bounce peaks at 6.60, pitch at 5.97
   -- but both are nearer mode 2's damped frequency than mode 1's, and at
   mode 2's bin the density is above that at mode 1's bin (5.03 rad/s):
   3.8 times in bounce, 1.18 times in pitch. */
void test_suspension_partd(void)
{
    const char *const ov[] = {"x0=0.014", "theta0=0.05", "T_end=20", NULL};
    bs_results *r = run(MODEL, ov, "susp_partd");
    if (!r)
        return;
    check_trajectory("susp_partd", "fig3_bounce.csv", "fig3_x [m]", "fig3_pitch.csv",
                     "fig3_theta [rad]", 1.0, &free_partd, __LINE__);
    const char *blocks[2] = {"fig3_bounce_psd", "fig3_pitch_psd"};
    const char *files[2] = {"fig3_bounce_psd.csv", "fig3_pitch_psd.csv"};
    const char *cols[2] = {"fig3_x", "fig3_theta"};
    /* the CSV columns carry the densities' units (the blocks' unit: m, rad) */
    const char *csv_cols[2] = {"fig3_x [m^2/Hz]", "fig3_theta [rad^2/Hz]"};
    for (int i = 0; i < 2; i++) {
        double peak = RESULT(r, blocks[i], cols[i], "peak_rad_s");
        CHECK(fabs(peak - mode2_wd) < fabs(peak - mode1_wd));
        int col;
        bs_csv *c = column("susp_partd", files[i], csv_cols[i], &col);
        CHECK(col >= 0);
        if (col >= 0) {       /* parts c's peak bins, 0.8 Hz and 1 Hz, by f_hz */
            double p1 = bs_csv_at(c, col, 0.8);
            double p2 = bs_csv_at(c, col, 1.0);
            CHECK(p2 > 1.1 * p1);
        }
        bs_csv_free(c);
    }
    bs_results_free(r);
}

/* ---- Swapped blocks --------------------------------------------------------- */

/* The state-space swap against the transfer functions, and Figure 8
   against Figure 11, for runs `tf` and `ss` of the two models. */
static void check_swap(const char *tf, const char *ss, int line)
{
    check_same(tf, "fig8_bounce.csv", FIG8_X, ss, "fig8_bounce.csv", FIG8_X, 1e-9, line);
    check_same(tf, "fig8_pitch.csv", FIG8_THETA, ss, "fig8_pitch.csv", FIG8_THETA, 1e-8, line);
    check_same(tf, "fig8_bounce.csv", FIG8_X, tf, "fig11_bounce.csv", FIG11_X, 1e-7, line);
    check_same(tf, "fig8_pitch.csv", FIG8_THETA, tf, "fig11_pitch.csv", FIG11_THETA, 1e-7, line);
}

/* fig8_X_Y1 as a state_space block: the same bounce, 1e-9 m at every
   output time over 10 s (transient and steady; seen: 6e-11).  The pitch
   blocks are unchanged, but the solver's steps follow the whole state,
   so pitch moves too, by up to 3e-10 rad (of 4e-3): 1e-8. */
void test_suspension_state_space(void)
{
    const char *const ov[] = {"T_end=10", NULL};
    bs_results *tf = run(MODEL, ov, "susp_tf");
    bs_results *ss = run_with(MODEL, "models/swaps/state_space.yaml", ov, "susp_ss");
    if (tf && ss)
        check_swap("susp_tf", "susp_ss", __LINE__);
    bs_results_free(tf);
    bs_results_free(ss);
}

/* The paper's car is symmetric in c (c1 = c2) and k, and its wheels are
   in antiphase, so y2 = -y1 and Figure 8 only ever adds X/Y1 - X/Y2: an
   expression with an index swapped, or a wrong sign on the Y2 terms,
   could pass the tests above.  Here c1 = 2000, c2 = 4000, k1 = 25000,
   k2 = 35000 and lambda = 2.5 m (the wheels in phase, phi = 2 pi, so
   Figure 8 adds X/Y1 + X/Y2; w = 34.9 rad/s): Figure 8 must still equal
   Figure 11 and the state-space swap its transfer function, with the
   tolerances above (seen: 7e-11 and 2.4e-10 m).  phi stays a multiple of
   pi on purpose: otherwise y2(0) != 0, and the transfer functions (zero
   input before t = 0) see a step of the road that Figure 11's sines
   never show -- the two differ by up to 1.3 mm in the transient. */
void test_suspension_asymmetric(void)
{
    const char *const ov[] = {"c1=2000", "c2=4000", "k1=25000", "k2=35000", "lambda=2.5",
                              "T_end=10", NULL};
    bs_results *tf = run(MODEL, ov, "susp_asym_tf");
    bs_results *ss = run_with(MODEL, "models/swaps/state_space.yaml", ov, "susp_asym_ss");
    if (tf && ss)
        check_swap("susp_asym_tf", "susp_asym_ss", __LINE__);
    bs_results_free(tf);
    bs_results_free(ss);
}

/* A 10 mm kerb, front at t = 1 and rear 0.18 s later: nothing moves
   before it; by t = 10 s (mode 1 decays as e^(-1.32 t)) the body sits
   at x = h = 10 mm, θ = 0, to 1e-6 m and 1e-6 rad. */
void test_suspension_kerb(void)
{
    bs_results *r = run_with(MODEL, "models/swaps/kerb.yaml", NULL, "susp_kerb");
    if (!r)
        return;
    CHECK_CLOSE(TO_SI * RESULT(r, "fig8_bounce", FIG8_X, "final"), 0.01, 0, 1e-6);
    CHECK_CLOSE(TO_SI * RESULT(r, "fig8_pitch", FIG8_THETA, "final"), 0.0, 0, 1e-6);
    int cx, ct;
    bs_csv *x = column("susp_kerb", "fig8_bounce.csv", FIG8_X, &cx);
    bs_csv *theta = column("susp_kerb", "fig8_pitch.csv", FIG8_THETA, &ct);
    int before = 0;            /* rows before the kerb: t = 0 ... 0.9995 */
    for (int i = 0; cx >= 0 && ct >= 0 && i < bs_csv_rows(x); i++, before++) {
        if (bs_csv_get(x, i, 0) >= 1.0)
            break;
        CHECK_CLOSE(bs_csv_get(x, i, cx), 0.0, 0, 0);
        CHECK_CLOSE(bs_csv_get(theta, i, ct), 0.0, 0, 0);
    }
    CHECK(before == 2000);     /* the loop saw them all: none skipped */
    bs_csv_free(x);
    bs_csv_free(theta);
    bs_results_free(r);
}

/* ---- Spectra zero-padded: the peaks between the bins ------------------------ */

/* The free response of mode 1 and of mode 2 (the paper's initial
   conditions), its periodogram over [0, 20) at 1 kHz zero-padded to 2^22
   points: the peak bin is the reference's zero-padded peak (10 digits:
   1e-9 relative; the neighbouring bins are 3e-4 away).  The plain
   periodogram's bins are 0.314 rad/s apart and its peak bin 0.041 (mode
   1) and 0.025 (mode 2) rad/s below the reference; the interpolated
   peak (the vertex of a parabola through the log densities) must come
   within 0.005 rad/s of it -- 1.6 % of a bin, what the vertex's bias on
   a peak this broad allows (seen: 0.0037 and 0.0021), where leaving it
   on its bin or moving it the wrong way misses by 0.025 or more.  The
   trajectory is checked too, this being a second copy of Figure 3. */
typedef struct {
    const char *x0;            /* the override                               */
    bs_model *m;
    bs_results *r;
    int rc;
} padded_run;

static void *run_padded(void *arg)     /* the two modes run on two threads */
{
    padded_run *p = arg;
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;                /* the padded CSV would be 120 MB */
    bs_error err;
    p->rc = p->m ? bs_model_run(p->m, &opt, &p->r, &err) : -1;
    return NULL;
}

void test_suspension_zero_padded(void)
{
    static const struct {
        const char *x0;
        const trajectory *free;
        double bin, padded;
    } modes[2] = {
        {"x0=-2.0963", &free_mode1, psd_mode1_peak, psd_mode1_padded},
        {"x0=0.5963", &free_mode2, psd_mode2_peak, psd_mode2_padded},
    };
    padded_run runs[2];
    pthread_t thread[2];
    int started[2] = {0, 0};
    for (int i = 0; i < 2; i++) {
        const char *const ov[] = {modes[i].x0, NULL};
        runs[i] = (padded_run){modes[i].x0, bs_test_load("tests/models/suspension_free.yaml", ov),
                               NULL, -1};
        started[i] = pthread_create(&thread[i], NULL, run_padded, &runs[i]) == 0;
        CHECK(started[i]);
    }
    for (int i = 0; i < 2; i++) {
        if (started[i])
            pthread_join(thread[i], NULL);
        bs_results *r = runs[i].r;
        if (runs[i].rc != 0) {
            bs_test_fail(__FILE__, __LINE__, "suspension_free.yaml %s did not run", modes[i].x0);
        } else {
            CHECK_CLOSE(RESULT(r, "padded", "x", "peak_rad_s"), modes[i].padded, 1e-9, 0);
            CHECK_CLOSE(RESULT(r, "padded", "x", "resolution_rad_s"),
                        2 * 3.14159265358979324 * 1000 / 4194304.0, 1e-12, 0);
            CHECK_CLOSE(RESULT(r, "plain", "x", "peak_rad_s"), modes[i].bin, 1e-9, 0);
            CHECK_CLOSE(RESULT(r, "plain", "x", "peak_interp_rad_s"), modes[i].padded, 0, 0.005);
            const bs_table *t = bs_results_find_table(r, "motion");
            CHECK(t && bs_table_rows(t) == 2001 && bs_table_columns(t) == 3);
            for (int k = 0; t && bs_table_rows(t) == 2001 && k < 3; k++) {
                const double *row = bs_table_data(t) + 3 * (size_t)(100 * times[k]);
                CHECK_CLOSE(row[0], times[k], 0, 1e-12);
                CHECK_CLOSE(row[1], modes[i].free->x[k], 1e-6, 1e-9);
                CHECK_CLOSE(row[2], modes[i].free->theta[k], 1e-6, 1e-9);
            }
        }
        bs_results_free(r);
        bs_model_free(runs[i].m);
    }
}
