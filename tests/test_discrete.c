/*
 * test_discrete.c -- sample times and discrete states against their
 * difference equations and the exact discretisation of a sampled loop.
 *
 * The models (tests/models/discrete_*.yaml) are run in memory.
 * Tolerances: 1e-12 where the engine and the test run the same
 * arithmetic in another order (difference equations over 10^5 steps of a
 * stable filter: rounding stays near 1e-15; a sample taken one hit early
 * or late is off by 1e-3 or more), 1e-9 where the solver integrates
 * between hits (at rtol 1e-12 the loop is 5e-10 off after 200 hits, each
 * a restart; at rtol 1e-11, 2e-9), and 0 for sample times, which are
 * computed as k T and must not drift at all.
 */
#include <math.h>
#include <string.h>

#include "test.h"
#include "util.h"

/* Column `label` of table `block`: its data and stride (NULL on failure). */
static const double *column(const bs_results *r, const char *block, const char *label,
                            int *stride, long *rows, int *col)
{
    const bs_table *t = r ? bs_results_find_table(r, block) : NULL;
    *col = t ? bs_table_column(t, label) : -1;
    if (*col < 0) {
        bs_test_fail(__FILE__, __LINE__, "no column '%s' in table '%s'", label, block);
        return NULL;
    }
    *stride = bs_table_columns(t);
    *rows = bs_table_rows(t);
    return bs_table_data(t);
}

/* ---- Difference equations -------------------------------------------------- */

/* u_k = sin(0.37 k T), T = 0.01, k = 0 .. 10^5: three discrete
   integrators (K = 2, x0 = 1) and H(z) = (0.5 z + 0.2)/(z^2 - 1.2 z + 0.5)
   (as lists and in z), a discrete state space and a clamped discrete PID
   (its integral from x0 = 0.1) against their difference equations, 1e-12. */
void test_discrete_difference(void)
{
    int rc, stride = 0, col;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_difference.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "u", &stride, &rows, &col);
    CHECK(rows == 100001);
    const char *names[] = {"fe", "be", "tr", "h", "hz", "ss", "pid"};
    int cols[7];
    for (int i = 0; i < 7 && d; i++)
        column(r, "sc", names[i], &stride, &rows, &cols[i]);
    double kt = 2 * 0.01, fe = 1, be = 1, tr = 1, s1 = 1, s2 = 0, xi = 0.1, xf = 0;
    double u1 = 0, u2 = 0, y1 = 0, y2 = 0, worst[7] = {0};
    int late_t = 0;
    for (long k = 0; d && k < rows; k++) {
        const double *row = d + k * stride;
        double t = (double)k * 0.01, u = sin(0.37 * t);
        late_t |= row[0] != t;
        double yfe = fe, ybe = be + kt * u, ytr = tr + 0.5 * kt * u;
        double h = 0.5 * u1 + 0.2 * u2 + 1.2 * y1 - 0.5 * y2;
        double v = 0.5 * u + 2 * xi + 0.1 * 20 * (u - xf);
        double pid = fmin(0.6, fmax(-0.6, v));
        double want[7] = {yfe, ybe, ytr, h, h, s1 - s2 + 0.3 * u, pid};
        for (int i = 0; i < 7; i++)
            worst[i] = fmax(worst[i], fabs(row[cols[i]] - want[i]));
        if (!((v > 0.6 && u > 0) || (v < -0.6 && u < 0)))   /* clamped: xi holds */
            xi += 0.01 * u;
        xf += 0.01 * 20 * (u - xf);
        double n1 = 0.9 * s1 + 0.1 * s2 + u, n2 = -0.2 * s1 + 0.8 * s2 + 0.5 * u;
        s1 = n1, s2 = n2;
        fe += kt * u;
        be = ybe;
        tr = ytr + 0.5 * kt * u;
        u2 = u1, u1 = u, y2 = y1, y1 = h;
    }
    CHECK(!late_t); /* every hit at exactly k T */
    for (int i = 0; i < 7; i++)
        CHECK_CLOSE(worst[i], 0, 0, 1e-12);
    bs_results_free(r);
}

/* ---- A sampled-data loop ---------------------------------------------------- */

/* e^M for a 3x3 M: scaling and squaring of the Taylor series (M/2^s has
   norm below 1/2; 20 terms are exact to rounding). */
static void expm3(const double m[3][3], double e[3][3])
{
    double norm = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            norm = fmax(norm, fabs(m[i][j]));
    int s = 0;
    while (norm * 3 > 0.5 * (1 << s))
        s++;
    double a[3][3], term[3][3], next[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            a[i][j] = m[i][j] / (1 << s);
            e[i][j] = term[i][j] = i == j;
        }
    for (int n = 1; n <= 20; n++) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                next[i][j] = 0;
                for (int k = 0; k < 3; k++)
                    next[i][j] += term[i][k] * a[k][j] / n;
            }
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                e[i][j] += term[i][j] = next[i][j];
    }
    for (; s > 0; s--) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                next[i][j] = 0;
                for (int k = 0; k < 3; k++)
                    next[i][j] += e[i][k] * e[k][j];
            }
        memcpy(e, next, sizeof next);
    }
}

/* x'' + 0.4 x' + 4 x = u, sampled every T = 0.05 by a hold, under the PI
   controller u_k = u_(k-1) + (Kp + Ki T) e_k - Kp e_(k-1), e = 1 - x.
   At the hits the plant's (x, x') equal x_(k+1) = Phi x_k + Gamma u_k,
   [Phi Gamma; 0 1] = exp([A B; 0 0] T), within 1e-9; the controller's
   output equals u_k there and holds, unchanged to the last bit, at the
   three output times between hits. */
void test_discrete_zoh_loop(void)
{
    int rc, stride = 0, col;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_zoh_loop.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double k = 4, c = 0.4, T = 0.05, Kp = 2, Ki = 1;
    const double m[3][3] = {{0, T, 0}, {-k * T, -c * T, T}, {0, 0, 0}};
    double e[3][3];
    expm3(m, e);
    const double *d = column(r, "sc", "plant[1]", &stride, &rows, &col);
    int cv, cu;
    column(r, "sc", "plant[2]", &stride, &rows, &cv);
    column(r, "sc", "pi", &stride, &rows, &cu);
    CHECK(rows == 801);
    double x = 0, v = 0, u = 0, e_prev = 0, worst = 0, held = 0;
    for (long row = 0; d && row < rows; row++) {
        const double *rw = d + row * stride;
        if (row % 4) {             /* between hits: the controller holds */
            held = fmax(held, fabs(rw[cu] - d[(row - row % 4) * stride + cu]));
            continue;
        }
        double err_k = 1 - x;
        u = u + (Kp + Ki * T) * err_k - Kp * e_prev;
        e_prev = err_k;
        worst = fmax(worst, fmax(fabs(rw[col] - x), fabs(rw[cv] - v)));
        worst = fmax(worst, fabs(rw[cu] - u));
        double xn = e[0][0] * x + e[0][1] * v + e[0][2] * u;
        double vn = e[1][0] * x + e[1][1] * v + e[1][2] * u;
        x = xn, v = vn;
    }
    CHECK_CLOSE(worst, 0, 0, 1e-9);
    CHECK(held == 0);
    bs_results_free(r);
}

/* ---- No drift -------------------------------------------------------------------- */

/* 10^7 hits of T = 0.1: at every output time t = 1000 j the hold shows
   exactly k T with k = 10^4 j (T added up 10^7 times is 1e-4 off), and
   the counter exactly k. */
void test_discrete_no_drift(void)
{
    int rc, stride = 0, col, cc;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_no_drift.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "hold", &stride, &rows, &col);
    column(r, "sc", "count", &stride, &rows, &cc);
    CHECK(rows == 1001);
    long bad = 0;
    for (long j = 0; d && j < rows; j++) {
        const double *rw = d + j * stride;
        long k = 10000 * j;
        bad += rw[col] != (double)k * 0.1 || rw[cc] != (double)k;
    }
    CHECK(bad == 0);
    CHECK_CLOSE(RESULT(r, "sc", "hold", "final"), 1e6, 0, 0);
    CHECK_CLOSE(RESULT(r, "sc", "count", "final"), 1e7, 0, 0);
    bs_results_free(r);
}

/* ---- A loop and a vector ------------------------------------------------------------ */

/* At output j (t = 0.05 j) the last hit is k = j / 2: the counter shows k
   and the hold [0.1 k, 3] (the clock at the hit, k T; 1e-12). */
void test_discrete_counter(void)
{
    int rc, stride = 0, count, first, second;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_counter.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "count", &stride, &rows, &count);
    column(r, "sc", "hold[1]", &stride, &rows, &first);
    column(r, "sc", "hold[2]", &stride, &rows, &second);
    CHECK(rows == 21);
    double worst = 0;
    for (long j = 0; d && first > 0 && second > 0 && j < rows; j++) {
        const double *row = d + j * stride;
        long k = j / 2;
        worst = fmax(worst, fabs(row[count] - (double)k));
        worst = fmax(worst, fabs(row[first] - 0.1 * (double)k));
        worst = fmax(worst, fabs(row[second] - 3));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-12);
    bs_results_free(r);
}

/* Started at 0.5: at output time t (ms = 500 + 10 i) the hold from 0
   shows its last hit 0.1 floor(ms / 100) -- 0.5 itself from the start --
   and the one from 0.05 its last, 0.05 + 0.1 floor((ms - 50) / 100), from
   0.55 on (1e-12). */
void test_discrete_late_start(void)
{
    int rc, stride = 0, even, odd;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_late_start.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "even", &stride, &rows, &even);
    column(r, "sc", "odd", &stride, &rows, &odd);
    CHECK(rows == 51);
    double worst = 0;
    for (long i = 0; d && odd > 0 && i < rows; i++) {
        const double *row = d + i * stride;
        long ms = 500 + 10 * i;
        worst = fmax(worst, fabs(row[even] - 0.1 * (double)(ms / 100)));
        if (ms >= 550)
            worst = fmax(worst, fabs(row[odd] - (0.05 + 0.1 * (double)((ms - 50) / 100))));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-12);
    bs_results_free(r);
}

/* ---- Several rates ------------------------------------------------------------------ */

/* A 10 ms hold of t into a unit delay hit every 25 ms from 5 ms (x0 -1),
   sampled every 5 ms: at t the delay shows the hold's value at the slow
   hit before the last one at or before t, and the hold shows the last
   10 ms hit -- where both hit at once, the hold first.  1e-12. */
void test_discrete_multirate(void)
{
    int rc, stride = 0, cf, cs;
    long rows = 0;
    bs_error err;
    bs_results *r = bs_test_run_memory("tests/models/discrete_multirate.yaml", NULL, &rc, &err);
    CHECK(rc == 0);
    const double *d = column(r, "sc", "fast", &stride, &rows, &cf);
    column(r, "sc", "slow", &stride, &rows, &cs);
    CHECK(rows == 201);
    double worst = 0;
    for (long i = 0; d && i < rows; i++) {
        long ms = 5 * i;                              /* the output time, in ms */
        long fast = ms / 10 * 10;
        long j = ms < 5 ? -1 : (ms - 5) / 25;         /* the last slow hit */
        double slow = j < 1 ? -1 : (double)((5 + 25 * (j - 1)) / 10 * 10) / 1000;
        worst = fmax(worst, fabs(d[i * stride + cf] - fast / 1000.0));
        worst = fmax(worst, fabs(d[i * stride + cs] - slow));
    }
    CHECK_CLOSE(worst, 0, 0, 1e-12);
    bs_results_free(r);
}
