/*
 * test_analysis.c -- linear analysis of diagrams (engine/linearize.c,
 * engine/linalg.c) and the commands linearize, modes, tf and freqresp.
 *
 * The suspension is analysed twice: in models/suspension.yaml (Figures 3,
 * 8 and 11 side by side) and in tests/models/analysis_road.yaml, the
 * Figure 11 equations written independently as one gain matrix, so that
 * neither file's arithmetic is checked against itself.  The reference
 * values are copied below from ../shared/reference/suspension.json (the
 * key is given with each), computed there with exact arithmetic and
 * cross-checked to ten digits: everything here must match within 1e-8
 * relative.
 */
#include <complex.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "blocksim/blocksim.h"
#include "json_read.h"
#include "test.h"
#include "util.h"

#define RTOL 1e-8
#define PI 3.14159265358979323846

/* ---- Reference values: ../shared/reference/suspension.json ------------------ */

static const struct {
    double re, im, wn, zeta, wd, x_over_theta;
} ref_mode[2] = {
    /* mode1.root_re, .root_im, .wn, .zeta, .wd, .x_over_theta_damped */
    {-1.321112639, 4.967586354, 5.140258047, 0.2570129023, 4.967586354, -2.096291202},
    /* mode2.* */
    {-2.128887361, 6.168110393, 6.525162619, 0.326258131, 6.168110393, 0.5962912018},
};

/* den.s4 .. den.s0 */
static const double ref_den[5] = {5000000.0, 34500000.0, 401250000.0, 1125000000.0,
                                  5625000000.0};
/* num.X/Y1.*, num.Theta/Y1.*, num.X/Y2.*, num.Theta/Y2.* (s3 .. s0) */
static const double ref_num[4][4] = {
    {7500000.0, 108750000.0, 675000000.0, 3375000000.0},
    {-6000000.0, -82500000.0, -450000000.0, -2250000000.0},
    {7500000.0, 97500000.0, 450000000.0, 2250000000.0},
    {9000000.0, 112500000.0, 450000000.0, 2250000000.0},
};

/* partd.modeN.x_at_t0, .theta_at_t0, .x_envelope, .theta_envelope */
static const double ref_partd[2][4] = {
    {-0.01231231517, 0.005873380168, 0.01274028726, 0.006077536961},
    {0.02631231517, 0.04412661983, 0.02783545113, 0.04668096904},
};

/* cNNNN.X_ss_amp_m, cNNNN.Theta_ss_amp_rad */
static const struct {
    const char *c;
    double x, theta;
} ref_steady[3] = {
    {"3000", 0.0001185296332, 0.002196470325},
    {"1000", 4.106565253e-05, 0.001302319589},
    {"6000", 0.0003359892889, 0.003626085957},
};

/* The two copies of the suspension, and the prefix of their blocks. */
static const struct {
    const char *path, *free_part, *road_part;
} models[2] = {
    {"models/suspension.yaml", "fig3", "fig11"},
    {"tests/models/analysis_road.yaml", "fig11", "fig11"},
};

/* ---- Helpers ----------------------------------------------------------------- */

/* The states of a suspension part: PREFIX_xdot, _x, _thetadot, _theta. */
static void part_states(const char *prefix, char names[4][64], const char *list[4])
{
    static const char *const suffix[4] = {"xdot", "x", "thetadot", "theta"};
    for (int i = 0; i < 4; i++) {
        snprintf(names[i], 64, "%s_%s", prefix, suffix[i]);
        list[i] = names[i];
    }
}

/* Linearize and keep the part's states (prefix NULL: all). */
static bs_linear *linear(bs_model *m, const char *const *in, int n_in, const char *const *out,
                         int n_out, const char *prefix)
{
    bs_linear *l = NULL;
    bs_error err;
    char names[4][64];
    const char *keep[4];
    int rc = bs_model_linearize(m, in, n_in, out, n_out, NULL, &l, &err);
    if (rc == 0 && prefix) {
        part_states(prefix, names, keep);
        rc = bs_linear_keep_states(l, keep, 4, &err);
    }
    if (rc) {
        char msg[2048];
        bs_error_format(&err, msg, sizeof msg);
        bs_test_fail(__FILE__, __LINE__, "linearize: %s", msg);
        bs_linear_free(l);
        return NULL;
    }
    return l;
}

static int state(const bs_linear *l, const char *prefix, const char *suffix)
{
    char name[64];
    snprintf(name, sizeof name, "%s_%s", prefix, suffix);
    int i = bs_linear_state_index(l, name);
    if (i < 0)
        bs_test_fail(__FILE__, __LINE__, "no state %s", name);
    return i;
}

/* ---- The diagram as A, B, C, D ---------------------------------------------- */

void test_analysis_linearize(void)
{
    bs_model *m = bs_test_load("tests/models/analysis_road.yaml", NULL);
    const char *in[] = {"fig11_y1", "fig11_y2dot"}, *out[] = {"fig11_x", "split"};
    bs_linear *l = m ? linear(m, in, 2, out, 2, NULL) : NULL;
    if (!l) {
        bs_model_free(m);
        return;
    }
    CHECK(bs_linear_nonlinear_block(l) == NULL);
    CHECK(bs_linear_state_count(l) == 4);
    CHECK(bs_linear_input_count(l) == 2);
    CHECK(bs_linear_output_count(l) == 3); /* fig11_x, split.out1, split.out2 */
    CHECK_STR(bs_linear_output_name(l, 1), "split.out1");
    CHECK_STR(bs_linear_input_name(l, 1), "fig11_y2dot");
    int xdot = state(l, "fig11", "xdot"), x = state(l, "fig11", "x");
    int tdot = state(l, "fig11", "thetadot"), th = state(l, "fig11", "theta");
    const double *A = bs_linear_matrix(l, 'A'), *B = bs_linear_matrix(l, 'B');
    const double *C = bs_linear_matrix(l, 'C'), *D = bs_linear_matrix(l, 'D');
    /* unit central differences of an affine diagram: exact, not just close */
    CHECK(A[xdot * 4 + x] == -30.0);            /* -(k1+k2)/m                 */
    CHECK(A[xdot * 4 + xdot] == -3.0);          /* -(c1+c2)/m                 */
    CHECK(A[tdot * 4 + th] == -39.0);           /* -(l1^2 k1 + l2^2 k2)/J     */
    CHECK(A[x * 4 + xdot] == 1.0 && A[x * 4 + x] == 0.0);
    CHECK(B[xdot * 2 + 0] == 15.0);             /* k1/m                       */
    CHECK(B[tdot * 2 + 1] == 1.8);              /* c2 l2/J                    */
    CHECK(C[0 * 4 + x] == 1.0 && D[0] == 0.0);
    CHECK(C[1 * 4 + xdot] == -3.0 && D[1 * 2 + 0] == 15.0); /* split.out1 = x'' */
    bs_linear_free(l);
    bs_model_free(m);

    /* the states of wide blocks are named [k]; the clock is frozen at t0 */
    m = bs_test_load("tests/models/analysis_blocks.yaml", NULL);
    const char *in2[] = {"u"}, *out2[] = {"g"};
    l = m ? linear(m, in2, 1, out2, 1, NULL) : NULL;
    if (l) {
        CHECK_STR(bs_linear_state_name(l, 0), "g[1]");
        CHECK_STR(bs_linear_state_name(l, 1), "g[2]");
        CHECK(bs_linear_state_index(l, "p") == 2);
        CHECK(bs_linear_nonlinear_block(l) == NULL);
    }
    bs_linear_free(l);
    bs_model_free(m);
}

void test_analysis_keep_states(void)
{
    bs_model *m = bs_test_load("models/suspension.yaml", NULL);
    if (!m)
        return;
    bs_linear *l = linear(m, NULL, 0, NULL, 0, NULL);
    bs_error err;
    CHECK(l && bs_linear_state_count(l) == 24);
    /* all 24 states at once: Figures 3, 8 (four transfer functions) and 11
       each have both modes, computed from different matrices, so equal
       only to rounding -- every mode is repeated */
    bs_modes *md = NULL;
    CHECK(l && bs_linear_modes(l, &md, &err) == 0);
    CHECK(md && bs_modes_count(md) == 12);
    for (int i = 0; md && i < bs_modes_count(md); i++) {
        CHECK(bs_modes_get(md, i)->repeated);
        CHECK_CLOSE(bs_modes_get(md, i)->wn, ref_mode[i / 6].wn, RTOL, 0);
    }
    bs_modes_free(md);
    const char *bad[] = {"fig3_x", "fig3_theta"};
    CHECK(l && bs_linear_keep_states(l, bad, 2, &err) == BS_E_MODEL);
    CHECK(strstr(err.message, "'fig3_x' depends on 'fig3_xdot'") != NULL);
    const char *typo[] = {"fig3_thetdot"};
    CHECK(l && bs_linear_keep_states(l, typo, 1, &err) == BS_E_MODEL);
    CHECK(strstr(err.message, "did you mean 'fig3_thetadot'") != NULL);
    bs_linear_free(l);

    const char *out[] = {"fig11_x"};
    l = linear(m, NULL, 0, out, 1, NULL);
    char names[4][64];
    const char *keep[4];
    part_states("fig3", names, keep);
    CHECK(l && bs_linear_keep_states(l, keep, 4, &err) == BS_E_MODEL);
    CHECK(strstr(err.message, "output 'fig11_x' depends on 'fig11_x'") != NULL);
    bs_linear_free(l);
    bs_model_free(m);
}

/* ---- Modes (part b) and the modal split of x(0) (part d) --------------------- */

void test_analysis_modes(void)
{
    for (int f = 0; f < 2; f++) {
        bs_model *m = bs_test_load(models[f].path, NULL);
        bs_linear *l = m ? linear(m, NULL, 0, NULL, 0, models[f].free_part) : NULL;
        bs_modes *md = NULL;
        bs_error err;
        if (!l || bs_linear_modes(l, &md, &err) != 0) {
            bs_test_fail(__FILE__, __LINE__, "%s: no modes", models[f].path);
            bs_linear_free(l);
            bs_model_free(m);
            continue;
        }
        CHECK(bs_modes_count(md) == 2);
        int x = state(l, models[f].free_part, "x"), th = state(l, models[f].free_part, "theta");
        for (int i = 0; i < 2 && bs_modes_count(md) == 2; i++) {
            const bs_mode *mode = bs_modes_get(md, i);
            double re, im;
            CHECK(mode->pair && !mode->repeated);
            CHECK_CLOSE(mode->re, ref_mode[i].re, RTOL, 0);
            CHECK_CLOSE(mode->im, ref_mode[i].im, RTOL, 0);
            CHECK_CLOSE(mode->wn, ref_mode[i].wn, RTOL, 0);
            CHECK_CLOSE(mode->zeta, ref_mode[i].zeta, RTOL, 0);
            CHECK_CLOSE(mode->wd, ref_mode[i].wd, RTOL, 0);
            CHECK(bs_modes_shape(md, i, x, th, &re, &im) == 0);
            CHECK_CLOSE(re, ref_mode[i].x_over_theta, RTOL, 0);
            CHECK_CLOSE(im, 0.0, 0, 1e-12);   /* proportional damping: real */
        }
        bs_modes_free(md);
        bs_linear_free(l);
        bs_model_free(m);
    }
}

void test_analysis_partd(void)
{
    static const char *const partd[] = {"x0=0.014", "theta0=0.05", NULL};
    for (int f = 0; f < 2; f++) {
        bs_model *m = bs_test_load(models[f].path, partd);
        bs_linear *l = m ? linear(m, NULL, 0, NULL, 0, models[f].free_part) : NULL;
        bs_modes *md = NULL;
        bs_error err;
        if (!l || bs_linear_modes(l, &md, &err) != 0 || bs_modes_count(md) != 2) {
            bs_test_fail(__FILE__, __LINE__, "%s: no modes", models[f].path);
            bs_modes_free(md);
            bs_linear_free(l);
            bs_model_free(m);
            continue;
        }
        int x = state(l, models[f].free_part, "x"), th = state(l, models[f].free_part, "theta");
        double share[2 * 4], envelope[2 * 4];
        CHECK(bs_modes_decompose(md, bs_linear_operating_point(l), share, envelope, &err) == 0);
        for (int i = 0; i < 2; i++) {
            CHECK_CLOSE(share[i * 4 + x], ref_partd[i][0], RTOL, 0);
            CHECK_CLOSE(share[i * 4 + th], ref_partd[i][1], RTOL, 0);
            CHECK_CLOSE(envelope[i * 4 + x], ref_partd[i][2], RTOL, 0);
            CHECK_CLOSE(envelope[i * 4 + th], ref_partd[i][3], RTOL, 0);
        }
        for (int s = 0; s < 4; s++) /* the shares add up to x(0): velocities 0 */
            CHECK_CLOSE(share[s] + share[4 + s], bs_linear_operating_point(l)[s], 1e-12,
                        1e-15);
        bs_modes_free(md);
        bs_linear_free(l);
        bs_model_free(m);
    }
}

/* ---- Transfer functions (part e) ----------------------------------------------- */

void test_analysis_tf(void)
{
    for (int f = 0; f < 2; f++) {
        bs_model *m = bs_test_load(models[f].path, NULL);
        for (int wheel = 0; m && wheel < 2; wheel++) {
            char y[64], ydot[64], out_x[64], out_theta[64];
            snprintf(y, sizeof y, "%s_y%d", models[f].road_part, wheel + 1);
            snprintf(ydot, sizeof ydot, "%s_y%ddot*s", models[f].road_part, wheel + 1);
            snprintf(out_x, sizeof out_x, "%s_x", models[f].road_part);
            snprintf(out_theta, sizeof out_theta, "%s_theta", models[f].road_part);
            const char *in[] = {y, ydot}, *out[] = {out_x, out_theta};
            bs_linear *l = linear(m, in, 2, out, 2, NULL);
            for (int o = 0; l && o < 2; o++) {
                double *num, *den;
                int n_num, n_den;
                bs_error err;
                CHECK(bs_linear_tf(l, o, &num, &n_num, &den, &n_den, NULL, &err) == 0);
                CHECK(n_num == 4 && n_den == 5);
                const double *want = ref_num[2 * wheel + o];
                for (int k = 0; n_den == 5 && k < 5; k++)
                    CHECK_CLOSE(den[k] / den[0], ref_den[k] / ref_den[0], RTOL, 0);
                for (int k = 0; n_num == 4 && k < 4; k++)
                    CHECK_CLOSE(num[k] / den[0], want[k] / ref_den[0], RTOL, 0);
                free(num);
                free(den);
            }
            bs_linear_free(l);
        }
        bs_model_free(m);
    }
}

/* tf gives back the transfer functions the blocks realise. */
void test_analysis_tf_blocks(void)
{
    static const struct {
        const char *input, *output;
        int n_num;
        double num[4];
        int n_den;
        double den[3];
    } cases[] = {
        {"u", "g", 2, {2, 3}, 3, {1, 0.5, 4}},            /* strictly proper     */
        {"u2", "p", 2, {1, 1}, 2, {1, 2}},                /* proper, D = 1       */
        {"st", "ss", 3, {0.5, 0.2, 3}, 3, {1, 0.4, 4}},   /* state space with D  */
        {"u*s^2", "g", 4, {2, 3, 0, 0}, 3, {1, 0.5, 4}},  /* s^2 times G         */
        {"u", "both", 2, {2, 3}, 3, {1, 0.5, 4}},         /* only u reaches it   */
    };
    bs_model *m = bs_test_load("tests/models/analysis_blocks.yaml", NULL);
    for (size_t c = 0; m && c < sizeof cases / sizeof cases[0]; c++) {
        const char *in[] = {cases[c].input}, *out[] = {cases[c].output};
        bs_linear *l = linear(m, in, 1, out, 1, NULL);
        double *num = NULL, *den = NULL;
        int n_num = 0, n_den = 0;
        bs_error err;
        CHECK(l && bs_linear_tf(l, 0, &num, &n_num, &den, &n_den, NULL, &err) == 0);
        CHECK(n_num == cases[c].n_num && n_den == cases[c].n_den);
        for (int k = 0; k < n_num && n_num == cases[c].n_num; k++)
            CHECK_CLOSE(num[k], cases[c].num[k], 1e-14, 1e-14);
        for (int k = 0; k < n_den && n_den == cases[c].n_den; k++)
            CHECK_CLOSE(den[k], cases[c].den[k], 1e-14, 1e-14);
        free(num);
        free(den);
        bs_linear_free(l);
    }
    bs_model_free(m);
}

/* ---- Frequency response and steady state (parts f, g) ------------------------- */

/* G(j w) from complex solves agrees with num(j w) / den(j w). */
void test_analysis_freqresp(void)
{
    bs_model *m = bs_test_load("tests/models/analysis_road.yaml", NULL);
    const char *in[] = {"fig11_y1", "fig11_y1dot*s"}, *out[] = {"fig11_theta"};
    bs_linear *l = m ? linear(m, in, 2, out, 1, NULL) : NULL;
    double *num = NULL, *den = NULL;
    int n_num = 0, n_den = 0;
    bs_error err;
    if (!l || bs_linear_tf(l, 0, &num, &n_num, &den, &n_den, NULL, &err) != 0) {
        bs_test_fail(__FILE__, __LINE__, "no transfer function");
    } else {
        static const double omegas[] = {0, 0.3, 5.0, 6.5, 17.45329252, 400};
        for (size_t k = 0; k < sizeof omegas / sizeof omegas[0]; k++) {
            double h[4], w = omegas[k];
            CHECK(bs_linear_freqresp(l, w, h, &err) == 0);
            double nr = 0, ni = 0, dr = 0, di = 0; /* Horner in j w */
            for (int i = 0; i < n_num; i++) {
                double r = nr * 0 - ni * w + num[i], im = nr * w + ni * 0;
                nr = r, ni = im;
            }
            for (int i = 0; i < n_den; i++) {
                double r = -di * w + den[i], im = dr * w;
                dr = r, di = im;
            }
            double d2 = dr * dr + di * di, gr = (nr * dr + ni * di) / d2,
                   gi = (ni * dr - nr * di) / d2, mag = hypot(gr, gi);
            CHECK_CLOSE(h[0] + h[2], gr, 1e-10, 1e-12 * mag);
            CHECK_CLOSE(h[1] + h[3], gi, 1e-10, 1e-12 * mag);
        }
    }
    free(num);
    free(den);
    bs_linear_free(l);
    bs_model_free(m);
}

/* The steady amplitudes of Figures 8 and 11 at c = 3000, 1000, 6000. */
void test_analysis_steady(void)
{
    for (int f = 0; f < 2; f++)
        for (int c = 0; c < 3; c++) {
            char c1[32], c2[32];
            snprintf(c1, sizeof c1, "c1=%s", ref_steady[c].c);
            snprintf(c2, sizeof c2, "c2=%s", ref_steady[c].c);
            const char *ov[] = {c1, c2, NULL};
            const char *both[] = {"fig8_x", "fig11_x", "fig8_theta", "fig11_theta"};
            const char *road[] = {"fig11_x", "fig11_theta"};
            const char *const *out = f == 0 ? both : road;
            int n_out = f == 0 ? 4 : 2;
            bs_model *m = bs_test_load(models[f].path, ov);
            bs_phasor *src = NULL;
            int n_src = 0;
            bs_error err;
            if (!m || bs_model_phasors(m, &src, &n_src, &err) != 0) {
                bs_test_fail(__FILE__, __LINE__, "%s, c = %s: no sine sources", models[f].path,
                             ref_steady[c].c);  /* a failure, not a skip */
                bs_model_free(m);
                continue;
            }
            CHECK(n_src == (f == 0 ? 6 : 4));
            const char *names[8];
            for (int i = 0; i < n_src && i < 8; i++)
                names[i] = src[i].block;
            bs_linear *l = linear(m, names, n_src, out, n_out, NULL);
            double omega = NAN, amp[4] = {NAN, NAN, NAN, NAN}, phase[4];
            CHECK(l && bs_linear_reduce(l, &err) == 0);
            CHECK(l && bs_linear_steady(l, src, &omega, amp, phase, &err) == 0);
            CHECK_CLOSE(omega, 17.45329251994329, 1e-15, 0);
            /* at c = 3000 the phases too, from the reference's polynomials:
               x = A (X/Y1(jw) + X/Y2(jw) e^(-j pi)), the road's y1 = A sin wt,
               y2 = A sin(wt - pi) */
            double complex jw = I * omega, d = 0, g[4] = {0};
            for (int k = 0; k < 5; k++)
                d = d * jw + ref_den[k];
            for (int t = 0; t < 4; t++)
                for (int k = 0; k < 4; k++)
                    g[t] = g[t] * jw + ref_num[t][k];
            double complex x = 0.01 * (g[0] - g[2]) / d, theta = 0.01 * (g[1] - g[3]) / d;
            for (int o = 0; l && o < n_out; o++) {
                int pitch = strstr(out[o], "theta") != NULL;
                CHECK_CLOSE(amp[o], pitch ? ref_steady[c].theta : ref_steady[c].x, RTOL, 0);
                if (c == 0) {
                    CHECK_CLOSE(amp[o], cabs(pitch ? theta : x), RTOL, 0);
                    CHECK_CLOSE(phase[o], carg(pitch ? theta : x), 0, 1e-8);
                }
            }
            bs_linear_free(l);
            free(src);
            bs_model_free(m);
        }
}

void test_analysis_nonlinear(void)
{
    bs_model *m = bs_test_load("tests/models/analysis_nonlinear.yaml", NULL);
    const char *in[] = {"w"}, *out[] = {"sq"};
    bs_linear *l = m ? linear(m, in, 1, out, 1, NULL) : NULL;
    if (l) {
        CHECK_STR(bs_linear_nonlinear_block(l), "sq");
        CHECK_CLOSE(bs_linear_matrix(l, 'A')[0], -4.0, 1e-8, 0);   /* -2 x at x = 2 */
        CHECK_CLOSE(bs_linear_matrix(l, 'B')[0], 1.0, 1e-8, 0);
        CHECK_CLOSE(bs_linear_matrix(l, 'C')[0], 4.0, 1e-8, 0);
        CHECK_CLOSE(bs_linear_matrix(l, 'D')[0], 0.0, 0, 1e-12);
        bs_phasor drive = {"w", 2, 1, 0};
        double omega, amp, phase;
        bs_error err;
        CHECK(bs_linear_steady(l, &drive, &omega, &amp, &phase, &err) == BS_E_MODEL);
        CHECK(strstr(err.message, "nonlinear") != NULL);
    }
    bs_linear_free(l);
    bs_model_free(m);
    /* a cube: the step must be small (a unit step would give -13 and 13) */
    m = bs_test_load("tests/models/analysis_cubic.yaml", NULL);
    const char *in3[] = {"u"}, *out3[] = {"cube"};
    l = m ? linear(m, in3, 1, out3, 1, NULL) : NULL;
    if (l) {
        CHECK_STR(bs_linear_nonlinear_block(l), "cube");
        CHECK_CLOSE(bs_linear_matrix(l, 'A')[0], -12.0, 1e-8, 0);   /* -3 x^2 at x = 2 */
        CHECK_CLOSE(bs_linear_matrix(l, 'B')[0], 1.0, 1e-8, 0);
        CHECK_CLOSE(bs_linear_matrix(l, 'C')[0], 12.0, 1e-8, 0);
    }
    bs_linear_free(l);
    bs_model_free(m);
}

/* ---- The commands ------------------------------------------------------------------ */

#define SUSP "models/suspension.yaml"
#define FIG3 "--states fig3_xdot,fig3_x,fig3_thetadot,fig3_theta"
#define ROAD "tests/models/analysis_road.yaml"

void test_analysis_cli_exit_codes(void)
{
    static const struct {
        const char *args;
        int status;
        const char *message;   /* on stderr, or NULL */
    } cases[] = {
        {"modes " SUSP " " FIG3, 0, NULL},
        {"linearize " ROAD " --input fig11_y1 --output fig11_x --json", 0, NULL},
        {"tf " ROAD " --input fig11_y1,fig11_y1dot*s --output fig11_x", 0, NULL},
        {"freqresp " ROAD " --input fig11_y1 --output fig11_x --points 5", 0, NULL},
        {"freqresp " ROAD " --steady --output fig11_x", 0, NULL},
        {"modes --help", 0, NULL},
        {"tf " ROAD " --input fig11_y3 --output fig11_x", 2,
         "no block 'fig11_y3' (did you mean 'fig11_y1'?)"},
        {"tf " ROAD " --input split --output fig11_x", 2, "is not a source"},
        {"tf " ROAD " --input fig11_y1 --output fig11_q", 2, "no block 'fig11_q'"},
        {"tf " ROAD " --input fig11_y1 --output split.3", 2, "has no output port '3'"},
        {"tf " ROAD " --input fig11_y1 --output motion", 2, "has no output signal"},
        {"tf " ROAD " --input fig11_y1*z --output fig11_x", 2, "expected NAME, NAME*s"},
        {"tf " ROAD " --output fig11_x", 2, "needs --input"},
        {"tf " ROAD " --input fig11_y1 --output fig11_x --scale 0", 2,
         "--scale 0: the scale is 0; it must be nonzero and finite"},
        {"tf " ROAD " --input fig11_y1 --output fig11_x --scale 2", 0, NULL},
        {"modes " SUSP " --states fig3_x,fig3_theta", 2, "not a system of their own"},
        {"modes " SUSP " " FIG3 " -p c3=1", 2, "no parameter 'c3'"},
        {"modes " SUSP " " FIG3 " --normalize fig3_q", 2, "--normalize fig3_q"},
        {"modes " SUSP " " FIG3 " --ic-overrides x0=fig3_x,m=fig3_theta --mode 1", 2,
         "parameter 'm' does not set the initial value of fig3_theta"},
        {"modes " SUSP " " FIG3 " --mode 3 --ic-overrides x0=fig3_x", 2, "has 2 modes"},
        {"modes " SUSP " --input fig3_x", 2, "does not apply"},
        {"modes " SUSP " --frobnicate", 2, "unknown option"},
        {"freqresp tests/models/analysis_two_sines.yaml --steady --output x", 2,
         "different frequencies"},
        {"freqresp tests/models/analysis_nonlinear.yaml --steady --output x", 2, "nonlinear"},
        {"tf tests/models/analysis_nonlinear.yaml --input w --output x", 0,
         "warning: block 'sq' is nonlinear"},
        {"freqresp " ROAD " --input fig11_y1 --output fig11_x --at 1 --points 3", 2, "--at"},
        {"modes tests/models/no_such_file.yaml", 2, NULL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char tag[32];
        snprintf(tag, sizeof tag, "analysis_exit_%zu", i);
        int status = bs_test_cli(cases[i].args, tag);
        if (status != cases[i].status)
            bs_test_fail(__FILE__, __LINE__, "blocksim %s: exit %d, want %d; stderr: %s",
                         cases[i].args, status, cases[i].status, bs_test_text(tag, "err"));
        if (cases[i].message && !strstr(bs_test_text(tag, "err"), cases[i].message))
            bs_test_fail(__FILE__, __LINE__, "blocksim %s: stderr lacks \"%s\": %s",
                         cases[i].args, cases[i].message, bs_test_text(tag, "err"));
    }
}

void test_analysis_cli_output(void)
{
    /* the whole suspension file is three parts, each analysed on its own:
       Figure 3 and Figure 11 have the two modes once, Figure 8's four
       transfer functions (16 states) each of them four times -- repeated,
       and said so; the parts in the JSON are a list */
    CHECK(bs_test_cli("modes " SUSP " --json", "analysis_repeated") == 0);
    jv *all = JPARSE(bs_test_text("analysis_repeated", "out"));
    const jv *parts = JKIND(all, JV_ARRAY, "parts");
    CHECK(parts && parts->n == 3);
    static const char *const part_names[3] = {"fig3", "fig8", "fig11"};
    for (int p = 0; parts && p < parts->n && p < 3; p++) {
        const jv *part = parts->items[p];
        CHECK_STR(JSTR(part, "part"), part_names[p]);
        const jv *list = JKIND(part, JV_ARRAY, "modes");
        int copies = p == 1 ? 4 : 1;
        CHECK(list && list->n == 2 * copies);
        for (int i = 0; list && i < list->n; i++) {
            const jv *repeated = JKIND(list->items[i], JV_BOOL, "repeated");
            CHECK(repeated && repeated->boolean == (copies > 1));
            CHECK_CLOSE(JNUM(list->items[i], "wn_rad_s"), ref_mode[i / copies].wn, 1e-6, 0);
        }
    }
    jv_free(all);
    CHECK(bs_test_cli("modes " SUSP " --part fig8", "analysis_repeated_text") == 0);
    CHECK(strstr(bs_test_text("analysis_repeated_text", "out"), "\n  (repeated roots: their "
                 "shapes are not unique)\n") != NULL);

    /* --ic-overrides with --mode: stdout is exactly the arguments */
    CHECK(bs_test_cli("modes " SUSP " " FIG3 " --normalize fig3_theta --ic-overrides "
              "x0=fig3_x,theta0=fig3_theta --mode 1", "analysis_ic") == 0);
    CHECK_STR(bs_test_text("analysis_ic", "out"), "-p x0=-2.096291202 -p theta0=1\n");
    CHECK_STR(bs_test_text("analysis_ic", "err"), "");
    CHECK(bs_test_cli("modes " SUSP " " FIG3 " --normalize fig3_theta --ic-overrides "
              "x0=fig3_x,theta0=fig3_theta --mode 2", "analysis_ic2") == 0);
    CHECK_STR(bs_test_text("analysis_ic2", "out"), "-p x0=0.5962912018 -p theta0=1\n");

    /* part d: the table names the dominant mode; JSON agrees, read whole:
       each mode's frequencies in rad/s and Hz, its damping, its share
       and envelope of x(0) (the reference's partd.* and modeN.*) */
    CHECK(bs_test_cli("modes " SUSP " " FIG3 " --decompose -p x0=0.014 -p theta0=0.05 "
              "--shape-states fig3_x,fig3_theta", "analysis_partd") == 0);
    CHECK(strstr(bs_test_text("analysis_partd", "out"), "\nmode 2 dominates") != NULL);
    CHECK(bs_test_cli("modes " SUSP " " FIG3 " --decompose -p x0=0.014 -p theta0=0.05 --json",
              "analysis_partd_json") == 0);
    jv *root = JPARSE(bs_test_text("analysis_partd_json", "out"));
    const jv *modes = JKIND(root, JV_ARRAY, "modes");
    const jv *split = JKIND(root, JV_ARRAY, "decomposition", "modes");
    CHECK(modes && modes->n == 2 && split && split->n == 2);
    for (int i = 0; modes && modes->n == 2 && split && split->n == 2 && i < 2; i++) {
        const jv *mode = modes->items[i];
        CHECK(JNUM(mode, "mode") == i + 1);
        CHECK_CLOSE(JNUM(mode, "re"), ref_mode[i].re, RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "im"), ref_mode[i].im, RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "wd_rad_s"), ref_mode[i].wd, RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "wd_hz"), ref_mode[i].wd / (2 * PI), RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "wn_rad_s"), ref_mode[i].wn, RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "wn_hz"), ref_mode[i].wn / (2 * PI), RTOL, 0);
        CHECK_CLOSE(JNUM(mode, "zeta"), ref_mode[i].zeta, RTOL, 0);
        CHECK(JKIND(mode, JV_BOOL, "real_shape") && jv_get(mode, "real_shape")->boolean == 0);
        CHECK(JNUM(split->items[i], "mode") == i + 1);
        CHECK_CLOSE(JNUM(split->items[i], "share", "fig3_x"), ref_partd[i][0], RTOL, 0);
        CHECK_CLOSE(JNUM(split->items[i], "share", "fig3_theta"), ref_partd[i][1], RTOL, 0);
        CHECK_CLOSE(JNUM(split->items[i], "envelope", "fig3_x"), ref_partd[i][2], RTOL, 0);
        CHECK_CLOSE(JNUM(split->items[i], "envelope", "fig3_theta"), ref_partd[i][3], RTOL, 0);
    }
    CHECK(JNUM(root, "decomposition", "dominant_mode") == 2);
    CHECK(JNUM(root, "decomposition", "x_t0", "fig3_x") == 0.014);
    jv_free(root);

    /* tf --scale m*J prints the reference's (Cramer's rule) coefficients */
    CHECK(bs_test_cli("tf " SUSP " --input fig11_y1 --input fig11_y1dot*s --output fig11_x "
              "--scale m*J --json", "analysis_tf") == 0);
    root = JPARSE(bs_test_text("analysis_tf", "out"));
    const jv *tf = jv_at(JKIND(root, JV_ARRAY, "transfer_functions"), 0);
    const jv *num = JKIND(tf, JV_ARRAY, "num_scaled"), *den = JKIND(tf, JV_ARRAY, "den_scaled");
    CHECK(num && num->n == 4 && den && den->n == 5);
    for (int k = 0; num && num->n == 4 && k < 4; k++)
        CHECK_CLOSE(num->items[k]->number, ref_num[0][k], 1e-12, 0);
    for (int k = 0; den && den->n == 5 && k < 5; k++)
        CHECK_CLOSE(den->items[k]->number, ref_den[k], 1e-12, 0);
    CHECK_CLOSE(JNUM(root, "scale"), 2000.0 * 2500, 0, 0);        /* m J */
    /* the states the input reaches and the output sees: Figure 11's four */
    const jv *states = JKIND(tf, JV_ARRAY, "states");
    CHECK(states && states->n == 4);
    for (int i = 0; states && i < states->n; i++)
        CHECK(states->items[i]->kind == JV_STRING &&
              strncmp(states->items[i]->string, "fig11_", 6) == 0);
    jv_free(root);

    /* freqresp --csv of X/Y1 and Theta/Y1 (the road and its rate, U and
       s U) on the independent copy of Figure 11: against the reference's
       polynomials at j w, |G|, dB and the phase unwrapped along the sweep
       (each point on the branch nearest the one before) */
    char args[2048];
    snprintf(args, sizeof args, "freqresp " ROAD " --input fig11_y1 --input 'fig11_y1dot*s' "
             "--output fig11_x,fig11_theta --from 1 --to 100 --points 7 "
             "--csv '%s/analysis_fr.csv'", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "analysis_fr") == 0);
    CHECK(strstr(bs_test_text("analysis_fr", "out"), "7 frequencies from 1 to 100 rad/s "
                 "written to ") != NULL);
    char path[1024];
    snprintf(path, sizeof path, "%s/analysis_fr.csv", bs_test_tmpdir);
    bs_csv *csv = bs_csv_read(path);
    static const char *const columns[] = {"omega_rad_s", "f_hz", "fig11_x_abs", "fig11_x_db",
                                          "fig11_x_phase_deg", "fig11_theta_abs",
                                          "fig11_theta_db", "fig11_theta_phase_deg"};
    CHECK(bs_csv_cols(csv) == 8 && bs_csv_rows(csv) == 7);
    for (int k = 0; k < 8 && k < bs_csv_cols(csv); k++)
        CHECK_STR(bs_csv_name(csv, k), columns[k]);
    double last[2] = {0, 0};
    for (int p = 0; p < 7 && bs_csv_rows(csv) == 7 && bs_csv_cols(csv) == 8; p++) {
        double w = pow(100, p / 6.0);
        double complex jw = I * w, d = 0, g[2] = {0, 0};
        for (int k = 0; k < 5; k++)
            d = d * jw + ref_den[k];
        for (int o = 0; o < 2; o++) {
            for (int k = 0; k < 4; k++)
                g[o] = g[o] * jw + ref_num[o][k];
            g[o] /= d;
            double deg = carg(g[o]) * 180 / PI;
            if (p > 0)
                deg -= 360 * round((deg - last[o]) / 360);
            last[o] = deg;
            CHECK_CLOSE(bs_csv_get(csv, p, 2 + 3 * o), cabs(g[o]), 1e-8, 0);
            CHECK_CLOSE(bs_csv_get(csv, p, 3 + 3 * o), 20 * log10(cabs(g[o])), 0, 1e-7);
            CHECK_CLOSE(bs_csv_get(csv, p, 4 + 3 * o), deg, 0, 1e-6);
        }
        CHECK_CLOSE(bs_csv_get(csv, p, 0), w, 1e-12, 0);
        CHECK_CLOSE(bs_csv_get(csv, p, 1), w / (2 * PI), 1e-12, 0);
    }
    bs_csv_free(csv);

    /* --steady on the suspension, c = 3000 */
    CHECK(bs_test_cli("freqresp " SUSP " --steady --output fig8_x,fig11_theta --json",
              "analysis_steady") == 0);
    /* the reference's steady amplitudes (suspension.json, 10 digits) */
    root = JPARSE(bs_test_text("analysis_steady", "out"));
    CHECK_CLOSE(JNUM(root, "outputs", "fig8_x", "amplitude"), 1.185296332e-4, 1e-9, 0);
    CHECK_CLOSE(JNUM(root, "outputs", "fig11_theta", "amplitude"), 2.196470325e-3, 1e-9, 0);
    jv_free(root);
}

/* --at-state linearizes x' = u - x^2 + sin 2t, y = x^2 about x = 3 instead
   of x(0) = 2: A = -2x = -6, C = 2x = 6 (exact derivatives of the model). */
void test_analysis_operating_point(void)
{
    CHECK(bs_test_cli("linearize tests/models/analysis_nonlinear.yaml --input u --output sq "
                      "--at-state x=3 --json", "oppoint") == 0);
    jv *root = JPARSE(bs_test_text("oppoint", "out"));
    const jv *a = jv_at(jv_at(JKIND(root, JV_ARRAY, "A"), 0), 0);
    const jv *c = jv_at(jv_at(JKIND(root, JV_ARRAY, "C"), 0), 0);
    const jv *op = jv_at(JKIND(root, JV_ARRAY, "operating_point"), 0);
    CHECK(a && c && op && a->kind == JV_NUMBER && c->kind == JV_NUMBER && op->kind == JV_NUMBER);
    if (a && c && op) {
        CHECK_CLOSE(op->number, 3, 0, 0);
        CHECK_CLOSE(a->number, -6, 1e-6, 0); /* central differences of a quadratic: rounding */
        CHECK_CLOSE(c->number, 6, 1e-6, 0);
    }
    jv_free(root);
    CHECK(bs_test_cli("linearize tests/models/analysis_nonlinear.yaml --input u --output sq "
                      "--at-state q=3", "oppoint_bad") == 2);
}

/* ---- Values of freqresp, --steady's phase, --at-state, complex modes ------------- */

/* freqresp of G = 2/(s + 1)^3 (tests/models/analysis_lag3.yaml) against
   the polynomial ratio evaluated at j w: |G|, dB = 20 log10 |G|, and the
   phase unwrapped along the sweep, -3 atan(w) degrees (down to -266 at
   w = 100, where the principal value would read +94); the CSV, the JSON
   and --at W.  1e-12 relative: a complex solve of a 3 x 3 system. */
static double complex lag3(double w, int power)
{
    double complex s = I * w, g = 2 / ((s + 1) * (s + 1) * (s + 1));
    for (int k = 0; k < power; k++)
        g *= s;
    return g;
}

void test_analysis_freqresp_cli(void)
{
    char args[2048], path[1024];
    snprintf(path, sizeof path, "%s/lag3.csv", bs_test_tmpdir);
    snprintf(args, sizeof args, "freqresp tests/models/analysis_lag3.yaml --input u --output g "
             "--from 0.1 --to 100 --points 31 --csv '%s'", path);
    CHECK(bs_test_cli(args, "lag3_csv") == 0);
    bs_csv *csv = bs_csv_read(path);
    static const char *const columns[] = {"omega_rad_s", "f_hz", "g_abs", "g_db", "g_phase_deg"};
    CHECK(bs_csv_cols(csv) == 5);
    for (int c = 0; c < 5 && c < bs_csv_cols(csv); c++)
        CHECK_STR(bs_csv_name(csv, c), columns[c]);
    CHECK(bs_csv_rows(csv) == 31);
    for (int p = 0; p < bs_csv_rows(csv) && bs_csv_cols(csv) == 5; p++) {
        double w = 0.1 * pow(1000, p / 30.0);
        double complex g = lag3(w, 0);
        CHECK_CLOSE(bs_csv_get(csv, p, 0), w, 1e-12, 0);
        CHECK_CLOSE(bs_csv_get(csv, p, 1), w / (2 * PI), 1e-12, 0);
        CHECK_CLOSE(bs_csv_get(csv, p, 2), cabs(g), 1e-12, 0);
        CHECK_CLOSE(bs_csv_get(csv, p, 3), 20 * log10(cabs(g)), 0, 1e-10);
        CHECK_CLOSE(bs_csv_get(csv, p, 4), -3 * atan(w) * 180 / PI, 0, 1e-9);
    }
    CHECK(bs_csv_get(csv, 30, 4) < -260);      /* past -180: unwrapped */
    bs_csv_free(csv);

    /* --json: the same numbers, with re and im; the input entering as s U */
    CHECK(bs_test_cli("freqresp tests/models/analysis_lag3.yaml --input 'u*s' --output g "
                      "--from 0.5 --to 50 --points 5 --json", "lag3_json") == 0);
    jv *root = JPARSE(bs_test_text("lag3_json", "out"));
    const jv *points = JKIND(root, JV_ARRAY, "points");
    CHECK(points && points->n == 5);
    const jv *in = jv_at(JKIND(root, JV_ARRAY, "inputs"), 0);
    CHECK_STR(JSTR(in, "name"), "u");
    CHECK(JNUM(in, "power") == 1);
    for (int p = 0; points && p < points->n; p++) {
        const jv *pt = points->items[p];
        double w = 0.5 * pow(100, p / 4.0);
        double complex g = lag3(w, 1);    /* s G: +90 degrees */
        CHECK_CLOSE(JNUM(pt, "omega"), w, 1e-9, 0);
        CHECK_CLOSE(JNUM(pt, "hz"), w / (2 * PI), 1e-9, 0);
        CHECK_CLOSE(JNUM(pt, "response", "g", "re"), creal(g), 1e-9, 1e-12 * cabs(g));
        CHECK_CLOSE(JNUM(pt, "response", "g", "im"), cimag(g), 1e-9, 1e-12 * cabs(g));
        CHECK_CLOSE(JNUM(pt, "response", "g", "magnitude"), cabs(g), 1e-9, 0);
        CHECK_CLOSE(JNUM(pt, "response", "g", "db"), 20 * log10(cabs(g)), 0, 1e-8);
        CHECK_CLOSE(JNUM(pt, "response", "g", "phase_deg"), 90 - 3 * atan(w) * 180 / PI, 0,
                    1e-7);
    }
    jv_free(root);

    /* --at W: one frequency, W itself (the phase its principal value: there
       is no sweep to unwrap along) */
    CHECK(bs_test_cli("freqresp tests/models/analysis_lag3.yaml --input u --output g --at 2 "
                      "--json", "lag3_at") == 0);
    root = JPARSE(bs_test_text("lag3_at", "out"));
    points = JKIND(root, JV_ARRAY, "points");
    CHECK(points && points->n == 1);
    const jv *pt = jv_at(points, 0);
    CHECK(JNUM(pt, "omega") == 2);
    CHECK_CLOSE(JNUM(pt, "response", "g", "re"), creal(lag3(2, 0)), 1e-12, 0);   /* -0.176 */
    CHECK_CLOSE(JNUM(pt, "response", "g", "im"), cimag(lag3(2, 0)), 1e-12, 0);   /* 0.032 */
    CHECK_CLOSE(JNUM(pt, "response", "g", "phase_deg"), carg(lag3(2, 0)) * 180 / PI, 0, 1e-9);
    jv_free(root);
    /* a proper transfer function: its feedthrough D enters G, (1 + 3j)/(2 + 3j) */
    CHECK(bs_test_cli("freqresp tests/models/analysis_blocks.yaml --input u2 --output p --at 3 "
                      "--json", "proper_at") == 0);
    root = JPARSE(bs_test_text("proper_at", "out"));
    const jv *p = jv_find(jv_at(JKIND(root, JV_ARRAY, "points"), 0), "response", "p", NULL);
    double complex want = (1.0 + 3.0 * I) / (2.0 + 3.0 * I);
    CHECK_CLOSE(JNUM(p, "re"), creal(want), 1e-12, 0);
    CHECK_CLOSE(JNUM(p, "im"), cimag(want), 1e-12, 0);
    jv_free(root);
}

/* freqresp --steady's amplitude and phase (tests/models/analysis_steady.yaml,
   whose comment gives the phasor), through the library and the command,
   with a source of negative frequency and a bias that is ignored; and the
   simulation's own x at t = 60 (transient e^(-15) of it left) is the
   steady sine plus the static part 0.3/4: the phase convention is the
   simulation's, y = amplitude sin(w t + phase). */
void test_analysis_steady_phase(void)
{
    double complex h = 1 / (4 - 9 + 1.5 * I);
    double complex x = h * (1.2 * cexp(0.4 * I) + 0.5 * cexp((PI - 0.2) * I)), v = 3 * I * x;
    bs_model *m = bs_test_load("tests/models/analysis_steady.yaml", NULL);
    bs_phasor *src = NULL;
    int n_src = 0;
    bs_error err;
    CHECK(m && bs_model_phasors(m, &src, &n_src, &err) == 0);
    CHECK(n_src == 2);
    /* the source of negative frequency comes first: the steady frequency is
       still |w| = 3 */
    CHECK_STR(n_src == 2 ? src[0].block : NULL, "backwards");
    const char *in[2] = {n_src == 2 ? src[0].block : "", n_src == 2 ? src[1].block : ""};
    const char *out[2] = {"x", "v"};
    bs_linear *l = m && n_src == 2 ? linear(m, in, 2, out, 2, NULL) : NULL;
    double omega = NAN, amp[2] = {NAN, NAN}, phase[2] = {NAN, NAN};
    CHECK(l && bs_linear_steady(l, src, &omega, amp, phase, &err) == 0);
    CHECK(omega == 3);
    CHECK_CLOSE(amp[0], cabs(x), 1e-12, 0);
    CHECK_CLOSE(phase[0], carg(x), 0, 1e-12);
    CHECK_CLOSE(amp[1], cabs(v), 1e-12, 0);
    CHECK_CLOSE(phase[1], carg(v), 0, 1e-12);
    bs_linear_free(l);
    free(src);
    bs_model_free(m);

    CHECK(bs_test_cli("freqresp tests/models/analysis_steady.yaml --steady --output x,v --json",
                      "steady_phase") == 0);
    jv *root = JPARSE(bs_test_text("steady_phase", "out"));
    CHECK(JNUM(root, "omega") == 3);
    CHECK_CLOSE(JNUM(root, "hz"), 3 / (2 * PI), 1e-12, 0);
    const jv *sources = JKIND(root, JV_ARRAY, "sources");
    CHECK(sources && sources->n == 2);
    CHECK_STR(JSTR(jv_at(sources, 0), "block"), "backwards");
    CHECK_STR(JSTR(jv_at(sources, 1), "block"), "drive");
    CHECK(JNUM(jv_at(sources, 1), "amplitude") == 1.2 && JNUM(jv_at(sources, 1), "phase") == 0.4);
    CHECK_CLOSE(JNUM(root, "outputs", "x", "amplitude"), cabs(x), 1e-12, 0);
    CHECK_CLOSE(JNUM(root, "outputs", "x", "phase_rad"), carg(x), 0, 1e-12);
    CHECK_CLOSE(JNUM(root, "outputs", "x", "phase_deg"), carg(x) * 180 / PI, 0, 1e-10);
    CHECK_CLOSE(JNUM(root, "outputs", "v", "phase_rad"), carg(v), 0, 1e-12);
    jv_free(root);

    bs_results *r = NULL;
    bs_model *run = bs_test_load("tests/models/analysis_steady.yaml", NULL);
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    CHECK(run && bs_model_run(run, &opt, &r, &err) == 0);
    CHECK_CLOSE(RESULT(r, "sc", "x", "final"), 0.075 + cabs(x) * sin(3 * 60 + carg(x)), 0, 1e-6);
    CHECK_CLOSE(RESULT(r, "sc", "v", "final"), cabs(v) * sin(3 * 60 + carg(v)), 0, 1e-6);
    bs_results_free(r);
    bs_model_free(run);
}

/* --at-state on modes, tf and freqresp: x' = u - x^2 + sin 2t, y = x^2,
   about x = 3 is A = -6, B = 1, C = 6, D = 0 (about x(0) = 2 it would
   be -4, 1, 4): one real mode at -6 (wn 6, zeta 1, wd 0), G = 6/(s + 6),
   G(4j) = 6/(6 + 4j).  Central differences of a quadratic: 1e-8. */
void test_analysis_at_state(void)
{
    const char *model = "tests/models/analysis_nonlinear.yaml";
    char args[1024];
    snprintf(args, sizeof args, "modes %s --at-state x=3 --json", model);
    CHECK(bs_test_cli(args, "at_state_modes") == 0);
    jv *root = JPARSE(bs_test_text("at_state_modes", "out"));
    const jv *modes = JKIND(root, JV_ARRAY, "modes");
    CHECK(modes && modes->n == 1);
    const jv *mode = jv_at(modes, 0);
    CHECK_CLOSE(JNUM(mode, "re"), -6, 1e-8, 0);
    CHECK(JNUM(mode, "im") == 0);
    CHECK(JKIND(mode, JV_BOOL, "pair") && !jv_get(mode, "pair")->boolean);
    CHECK_CLOSE(JNUM(mode, "wn_rad_s"), 6, 1e-8, 0);
    CHECK_CLOSE(JNUM(mode, "wn_hz"), 6 / (2 * PI), 1e-8, 0);
    CHECK_CLOSE(JNUM(mode, "zeta"), 1, 1e-12, 0);
    CHECK(JNUM(mode, "wd_rad_s") == 0);
    CHECK(JKIND(root, JV_BOOL, "linear") && !jv_get(root, "linear")->boolean);
    CHECK_STR(JSTR(root, "nonlinear_block"), "sq");
    jv_free(root);

    snprintf(args, sizeof args, "tf %s --input u --output sq --at-state x=3 --json", model);
    CHECK(bs_test_cli(args, "at_state_tf") == 0);
    root = JPARSE(bs_test_text("at_state_tf", "out"));
    const jv *tf = jv_at(JKIND(root, JV_ARRAY, "transfer_functions"), 0);
    const jv *num = JKIND(tf, JV_ARRAY, "num"), *den = JKIND(tf, JV_ARRAY, "den");
    CHECK(num && num->n == 1 && den && den->n == 2);
    if (num && num->n == 1 && den && den->n == 2) {
        CHECK_CLOSE(num->items[0]->number, 6, 1e-8, 0);
        CHECK(den->items[0]->number == 1);
        CHECK_CLOSE(den->items[1]->number, 6, 1e-8, 0);
    }
    CHECK_CLOSE(JNUM(tf, "dc_gain"), 1, 1e-8, 0);
    jv_free(root);

    snprintf(args, sizeof args, "freqresp %s --input u --output sq --at-state x=3 --at 4 --json",
             model);
    CHECK(bs_test_cli(args, "at_state_fr") == 0);
    root = JPARSE(bs_test_text("at_state_fr", "out"));
    const jv *g = jv_find(jv_at(JKIND(root, JV_ARRAY, "points"), 0), "response", "sq", NULL);
    double complex want = 6.0 / (6.0 + 4.0 * I);   /* 4.0: I alone is float */
    CHECK_CLOSE(JNUM(g, "re"), creal(want), 1e-8, 0);
    CHECK_CLOSE(JNUM(g, "im"), cimag(want), 1e-8, 0);
    jv_free(root);
    /* and without it, the initial state: a root at -4 */
    snprintf(args, sizeof args, "modes %s --json", model);
    CHECK(bs_test_cli(args, "at_state_none") == 0);
    root = JPARSE(bs_test_text("at_state_none", "out"));
    CHECK_CLOSE(JNUM(jv_at(JKIND(root, JV_ARRAY, "modes"), 0), "re"), -4, 1e-8, 0);
    jv_free(root);
}

/* The roots of a real polynomial (monic, degree n <= 8) by the
   Durand-Kerner iteration: independent of LAPACK's eigenvalues. */
static void poly_roots(const double *c, int n, double complex *z)
{
    for (int i = 0; i < n; i++)
        z[i] = cpow(0.4 + 0.9 * I, i);
    for (int it = 0; it < 500; it++)
        for (int i = 0; i < n; i++) {
            double complex p = 1, q = 1;
            for (int k = 1; k <= n; k++)
                p = p * z[i] + c[k];
            for (int j = 0; j < n; j++)
                if (j != i)
                    q *= z[i] - z[j];
            z[i] -= p / q;
        }
}

/* Mode shapes with damping that is not proportional
   (tests/models/analysis_nonprop.yaml): the roots of
   l^4 + 0.5 l^3 + 4 l^2 + l + 3 (Durand-Kerner, sorted by |l|), and
   x2/x1 = l^2 + 0.5 l + 2 for each, shown as magnitude and phase (the
   table: "at ... deg") and flagged "real_shape": false.  1e-9. */
void test_analysis_complex_modes(void)
{
    const double c[5] = {1, 0.5, 4, 1, 3};
    double complex z[4], upper[2];
    poly_roots(c, 4, z);
    int n = 0;
    for (int i = 0; i < 4; i++)
        if (cimag(z[i]) > 0 && n < 2)
            upper[n++] = z[i];
    CHECK(n == 2);
    if (n == 2 && cabs(upper[0]) > cabs(upper[1])) {
        double complex t = upper[0];
        upper[0] = upper[1];
        upper[1] = t;
    }
    CHECK(bs_test_cli("modes tests/models/analysis_nonprop.yaml --normalize x1 --shape-states "
                      "x1,x2 --json", "nonprop") == 0);
    jv *root = JPARSE(bs_test_text("nonprop", "out"));
    const jv *modes = JKIND(root, JV_ARRAY, "modes");
    CHECK(modes && modes->n == 2);
    for (int i = 0; i < 2 && n == 2 && modes && modes->n == 2; i++) {
        const jv *mode = modes->items[i];
        double complex l = upper[i], shape = l * l + 0.5 * l + 2;
        CHECK_CLOSE(JNUM(mode, "re"), creal(l), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "im"), cimag(l), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "wn_rad_s"), cabs(l), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "wd_rad_s"), cimag(l), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "wn_hz"), cabs(l) / (2 * PI), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "wd_hz"), cimag(l) / (2 * PI), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "zeta"), -creal(l) / cabs(l), 1e-9, 0);
        CHECK(JNUM(mode, "shape", "x1", "re") == 1 && JNUM(mode, "shape", "x1", "im") == 0);
        CHECK_CLOSE(JNUM(mode, "shape", "x2", "re"), creal(shape), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "shape", "x2", "im"), cimag(shape), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "shape", "x2", "magnitude"), cabs(shape), 1e-9, 0);
        CHECK_CLOSE(JNUM(mode, "shape", "x2", "phase_deg"), carg(shape) * 180 / PI, 0, 1e-7);
        CHECK(JKIND(mode, JV_BOOL, "real_shape") && !jv_get(mode, "real_shape")->boolean);
        CHECK_STR(JSTR(mode, "normalized_to"), "x1");
    }
    jv_free(root);
    CHECK(bs_test_cli("modes tests/models/analysis_nonprop.yaml --normalize x1 --shape-states "
                      "x1,x2", "nonprop_table") == 0);
    const char *row = strstr(bs_test_text("nonprop_table", "out"), "\n  x2 ");
    double mag[2], deg[2];
    CHECK(row && sscanf(row, " x2 %lf at %lf deg %lf at %lf deg", &mag[0], &deg[0], &mag[1],
                        &deg[1]) == 4);
    for (int i = 0; row && n == 2 && i < 2; i++) {
        double complex shape = upper[i] * upper[i] + 0.5 * upper[i] + 2;
        CHECK_CLOSE(mag[i], cabs(shape), 1e-5, 0);          /* printed with 6 digits */
        CHECK_CLOSE(deg[i], carg(shape) * 180 / PI, 0, 0.005);
    }
    /* --ic-overrides of a complex shape: the real part, and a warning */
    CHECK(bs_test_cli("modes tests/models/analysis_nonprop.yaml --normalize x1 --ic-overrides "
                      "p1=x1,p2=x2 --mode 1", "nonprop_ic") == 0);
    double p1 = NAN, p2 = NAN;
    CHECK(sscanf(bs_test_text("nonprop_ic", "out"), "-p p1=%lf -p p2=%lf", &p1, &p2) == 2);
    CHECK(p1 == 1);
    CHECK_CLOSE(p2, creal(upper[0] * upper[0] + 0.5 * upper[0] + 2), 1e-9, 0);
    CHECK(strstr(bs_test_text("nonprop_ic", "err"), "warning: mode 1's shape is complex in these "
                 "states (damping that is not proportional): its real part is used\n") != NULL);
}
