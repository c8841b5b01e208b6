/*
 * family_lti.c -- the state-space and transfer-function arithmetic and
 * checks that the continuous and the discrete blocks share (see
 * family_lti.h for the forms).
 *
 * The state space reads its matrices from the block's parameters, which
 * are row-major as the engine resolves them; the transfer function
 * normalises its coefficients once, in lti_tf_new, so that the per-step
 * functions are two short loops.  Nothing here allocates in the
 * per-step path.
 */
#include <stdlib.h>

#include "family_lti.h"

/* ---- State space --------------------------------------------------------- */

/* A flat B of n > 1 elements is the column n x 1 (a single input); one
   written as a list of rows ([[0, 1]]) means what it says. */
static int b_is_column(const bs_value *a, const bs_value *b)
{
    return a->rows > 1 && !b->nested && b->rows == 1 && b->cols == a->rows;
}

int lti_ss_input_width(const bs_value *a, const bs_value *b)
{
    return b_is_column(a, b) ? 1 : b->cols;
}

int lti_any_nonzero(const bs_value *matrix)
{
    for (int i = 0; i < matrix->n; i++)
        if (matrix->v[i] != 0.0)
            return 1;
    return 0;
}

int lti_ss_check(bs_setup *s)
{
    const bs_value *a = bs_setup_param(s, LTI_A), *b = bs_setup_param(s, LTI_B);
    const bs_value *c = bs_setup_param(s, LTI_C), *d = bs_setup_param(s, LTI_D);
    const bs_value *x0 = bs_setup_param(s, LTI_X0);
    int n = a->rows, m = lti_ss_input_width(a, b);
    if (n < 1 || a->cols != n)
        return bs_setup_error(s, a, "A must be square and not empty; it is %dx%d",
                              a->rows, a->cols);
    if (!b_is_column(a, b) && b->rows != n)
        return bs_setup_error(s, b, "B is %dx%d but A is %dx%d: B needs %d rows",
                              b->rows, b->cols, n, n, n);
    if (c->cols != n)
        return bs_setup_error(s, c, "C is %dx%d but A is %dx%d: C needs %d columns",
                              c->rows, c->cols, n, n, n);
    if (d->n != 0 && (d->rows != c->rows || d->cols != m))
        return bs_setup_error(s, d, "D is %dx%d but must be %dx%d (C's rows x B's columns)",
                              d->rows, d->cols, c->rows, m);
    if (x0->n != 0 && x0->n != n)
        return bs_setup_error(s, x0, "x0 has %d elements but A is %dx%d", x0->n, n, n);
    return 0;
}

int lti_ss_widths(bs_setup *s)
{
    const bs_value *a = bs_setup_param(s, LTI_A), *b = bs_setup_param(s, LTI_B);
    int m = lti_ss_input_width(a, b);
    bs_set_output_width(s, 0, bs_setup_param(s, LTI_C)->rows);
    if (bs_setup_is_final(s) && bs_input_width(s, 0) != m)
        return bs_setup_error(s, b, "the input is %d wide but B has %d column%s",
                              bs_input_width(s, 0), m, m == 1 ? "" : "s");
    return 0;
}

void lti_ss_shape(lti_ss *ss, const bs_value *p)
{
    ss->n = p[LTI_A].rows;
    ss->m = lti_ss_input_width(&p[LTI_A], &p[LTI_B]);
    ss->p = p[LTI_C].rows;
    ss->direct = lti_any_nonzero(&p[LTI_D]);
}

/* out = M1 x + M2 u for row-major M1 (rows x n) and M2 (rows x m);
   M2 == NULL: no u term. */
static void affine(double *out, int rows, const double *m1, const double *x, int n,
                   const double *m2, const double *u, int m)
{
    for (int r = 0; r < rows; r++) {
        double acc = 0.0;
        for (int j = 0; j < n; j++)
            acc += m1[r * n + j] * x[j];
        if (m2)
            for (int j = 0; j < m; j++)
                acc += m2[r * m + j] * u[j];
        out[r] = acc;
    }
}

void lti_ss_output(const lti_ss *ss, const bs_value *p, const double *x, const double *u,
                   double *y)
{
    affine(y, ss->p, p[LTI_C].v, x, ss->n, ss->direct ? p[LTI_D].v : NULL, u, ss->m);
}

void lti_ss_state(const lti_ss *ss, const bs_value *p, const double *x, const double *u,
                  double *next)
{
    affine(next, ss->n, p[LTI_A].v, x, ss->n, p[LTI_B].v, u, ss->m);
}

/* ---- Transfer function --------------------------------------------------- */

/* Number of coefficients of num after its leading zeros (at least 1
   when num is not empty). */
static int num_length(const bs_value *num)
{
    int lead = 0;
    while (lead < num->n - 1 && num->v[lead] == 0.0)
        lead++;
    return num->n - lead;
}

/* Normalised numerator coefficient b_i (0 <= i <= n), padded with zeros. */
static double b_coef(const bs_value *num, const bs_value *den, int i)
{
    int pad = den->n - num_length(num);
    return i < pad ? 0.0 : num->v[num->n - den->n + i] / den->v[0];
}

int lti_tf_check(bs_setup *s, const bs_value *num, const bs_value *den, const char *improper)
{
    int den_zero = 1;
    for (int i = 0; i < den->n; i++)
        den_zero &= den->v[i] == 0.0;
    if (den->n == 0 || den_zero)
        return bs_setup_error(s, den, "the denominator is zero");
    if (den->v[0] == 0.0)
        return bs_setup_error(s, den, "the leading denominator coefficient is zero "
                              "(write den without leading zeros)");
    if (num_length(num) > den->n)
        return bs_setup_error(s, num, "%s transfer function: numerator degree %d exceeds "
                              "denominator degree %d", improper, num_length(num) - 1,
                              den->n - 1);
    return 0;
}

int lti_tf_widths(bs_setup *s)
{
    bs_set_output_width(s, 0, 1);
    if (bs_setup_is_final(s) && bs_input_width(s, 0) != 1)
        return bs_setup_error(s, NULL, "the input is %d wide; a transfer function takes a "
                              "scalar", bs_input_width(s, 0));
    return 0;
}

double lti_tf_direct(const bs_value *num, const bs_value *den)
{
    return b_coef(num, den, 0);
}

double lti_tf_a(const bs_value *den, int k)
{
    return den->v[den->n - 1 - k] / den->v[0];
}

double lti_tf_row(const bs_value *num, const bs_value *den, int k)
{
    int n = den->n - 1;
    return b_coef(num, den, n - k) - lti_tf_direct(num, den) * lti_tf_a(den, k);
}

lti_tf *lti_tf_new(const bs_value *num, const bs_value *den)
{
    int n = den->n - 1;
    lti_tf *tf = calloc(1, sizeof *tf + 2 * (size_t)n * sizeof(double));
    if (!tf)
        return NULL;
    tf->order = n;
    tf->direct = lti_tf_direct(num, den);
    for (int k = 0; k < n; k++) {
        tf->coef[k] = lti_tf_a(den, k);
        tf->coef[n + k] = lti_tf_row(num, den, k);
    }
    return tf;
}

double lti_tf_output(const lti_tf *tf, const double *x, const double *u)
{
    const double *row = tf->coef + tf->order;
    double y = tf->direct != 0.0 ? tf->direct * u[0] : 0.0;
    for (int k = 0; k < tf->order; k++)
        y += row[k] * x[k];
    return y;
}

void lti_tf_state(const lti_tf *tf, const double *x, const double *u, double *next)
{
    int n = tf->order;
    if (n == 0)
        return;
    double top = u[0];
    for (int k = 0; k < n; k++)
        top -= tf->coef[k] * x[k];
    for (int k = 0; k + 1 < n; k++)
        next[k] = x[k + 1];
    next[n - 1] = top;
}
