/*
 * test_expr.c -- expressions and polynomials (engine/expr.c).
 *
 * Numbers are checked against values worked out by hand, with a relative
 * tolerance of 1e-15 (exact in practice) and an absolute one of 1e-15
 * for results that are zero only up to rounding, such as cos(pi/2).
 * Every error case asserts the exact message and its byte offset.
 * Polynomials are checked coefficient by coefficient, highest power first.
 */
#include "test.h"
#include "base/expr.h"
#include "base/expr_program.h"

#include <stdlib.h>
#include <string.h>

#define RTOL 1e-15
#define ATOL 1e-15

/* ---- Helpers: each reports the caller's file and line -------------------- */

static void expect_value(const char *file, int line, const char *text,
                         const bs_vars *vars, double want)
{
    double got = NAN;
    bs_expr_error err;
    if (bs_expr_eval(text, vars, &got, &err) != 0) {
        bs_test_fail(file, line, "\"%s\": unexpected error at %d: %s", text, err.offset, err.message);
        return;
    }
    if (!(fabs(got - want) <= ATOL + RTOL * fabs(want)))
        bs_test_fail(file, line, "\"%s\" = %.17g, want %.17g (rtol %g, atol %g)",
                     text, got, want, RTOL, ATOL);
}

static void expect_error(const char *file, int line, const char *text, const bs_vars *vars,
                         int offset, const char *message)
{
    double got = 12345;
    bs_expr_error err;
    if (bs_expr_eval(text, vars, &got, &err) == 0) {
        bs_test_fail(file, line, "\"%s\" = %.17g, want error \"%s\"", text, got, message);
        return;
    }
    if (err.offset != offset || strcmp(err.message, message) != 0)
        bs_test_fail(file, line, "\"%s\": error at %d \"%s\", want at %d \"%s\"",
                     text, err.offset, err.message, offset, message);
}

static void expect_poly(const char *file, int line, const char *text, const bs_vars *vars,
                        const double *want, int n_want, double rtol)
{
    double *coef = NULL;
    int n = -1;
    bs_expr_error err;
    if (bs_expr_eval_poly(text, vars, "s", &coef, &n, &err) != 0) {
        bs_test_fail(file, line, "\"%s\": unexpected error at %d: %s", text, err.offset, err.message);
        return;
    }
    if (n != n_want) {
        bs_test_fail(file, line, "\"%s\": %d coefficients, want %d", text, n, n_want);
    } else {
        for (int i = 0; i < n; i++)
            if (!(fabs(coef[i] - want[i]) <= rtol * fabs(want[i])))
                bs_test_fail(file, line, "\"%s\": coef[%d] = %.17g, want %.17g (rtol %g, atol 0)",
                             text, i, coef[i], want[i], rtol);
    }
    free(coef);
}

static void expect_poly_error(const char *file, int line, const char *text, const bs_vars *vars,
                              int offset, const char *message)
{
    double *coef = NULL;
    int n = -1;
    bs_expr_error err;
    if (bs_expr_eval_poly(text, vars, "s", &coef, &n, &err) == 0) {
        bs_test_fail(file, line, "\"%s\": got %d coefficients, want error \"%s\"", text, n, message);
        free(coef);
        return;
    }
    if (coef != NULL || n != 0)
        bs_test_fail(file, line, "\"%s\": failed but left coef=%p n=%d", text, (void *)coef, n);
    if (err.offset != offset || strcmp(err.message, message) != 0)
        bs_test_fail(file, line, "\"%s\": error at %d \"%s\", want at %d \"%s\"",
                     text, err.offset, err.message, offset, message);
}

#define VALUE(text, vars, want) expect_value(__FILE__, __LINE__, text, vars, want)
#define ERROR(text, vars, offset, message) expect_error(__FILE__, __LINE__, text, vars, offset, message)
#define POLY(text, vars, rtol, ...) do { \
        const double want_[] = {__VA_ARGS__}; \
        expect_poly(__FILE__, __LINE__, text, vars, want_, (int)(sizeof want_ / sizeof want_[0]), rtol); \
    } while (0)
#define POLY_ERROR(text, vars, offset, message) \
    expect_poly_error(__FILE__, __LINE__, text, vars, offset, message)

/* The suspension's parameters, shared by the tests that need them. */
static bs_vars *suspension_vars(void)
{
    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    if (!v)
        return NULL;
    CHECK(bs_vars_set(v, "m", 2000) == 0);
    CHECK(bs_vars_set(v, "J", 2500) == 0);
    CHECK(bs_vars_set(v, "k1", 30000) == 0);
    CHECK(bs_vars_set(v, "k2", 30000) == 0);
    CHECK(bs_vars_set(v, "c1", 3000) == 0);
    CHECK(bs_vars_set(v, "c2", 3000) == 0);
    CHECK(bs_vars_set(v, "l1", 1) == 0);
    CHECK(bs_vars_set(v, "l2", 1.5) == 0);
    return v;
}

/* ---- Numbers ------------------------------------------------------------- */

void test_expr_numbers(void)
{
    VALUE("12", NULL, 12);
    VALUE("1.5", NULL, 1.5);
    VALUE(".5", NULL, 0.5);
    VALUE("3e-4", NULL, 3e-4);
    VALUE("2.5E+3", NULL, 2500);
    VALUE("7.", NULL, 7);
    VALUE("  \t42\n ", NULL, 42);
    VALUE("1e-400", NULL, 0);                /* underflow is not an error */
}

void test_expr_precedence(void)
{
    VALUE("2+3*4", NULL, 14);
    VALUE("2*3+4", NULL, 10);
    VALUE("(1+2)*3", NULL, 9);
    VALUE("-2^2", NULL, -4);
    VALUE("(-2)^2", NULL, 4);
    VALUE("2^3^2", NULL, 512);
    VALUE("2*3^2", NULL, 18);
    VALUE("2^-1", NULL, 0.5);
    VALUE("2^-1^2", NULL, 0.5);              /* 2^(-(1^2)) */
    VALUE("10-4-3", NULL, 3);
    VALUE("8/4/2", NULL, 1);
    VALUE("2*-3", NULL, -6);
    VALUE("--3", NULL, 3);
    VALUE("+5", NULL, 5);
    VALUE("-(1-4)*2", NULL, 6);
    VALUE("((((7))))", NULL, 7);
    VALUE("1 - 2 + 3 - 4 + 5", NULL, 3);
}

void test_expr_functions(void)
{
    VALUE("sqrt(16)", NULL, 4);
    VALUE("sqrt(2)^2", NULL, 2.0000000000000004);  /* sqrt(2) rounds up */
    VALUE("sin(pi/2)", NULL, 1);
    VALUE("cos(0)", NULL, 1);
    VALUE("cos(pi/2)", NULL, 0);
    VALUE("tan(pi/4)", NULL, 1);
    VALUE("asin(1)", NULL, 1.5707963267948966);
    VALUE("acos(-1)", NULL, 3.141592653589793);
    VALUE("atan(1)*4", NULL, 3.141592653589793);
    VALUE("atan2(1, -1)", NULL, 2.356194490192345);
    VALUE("exp(0)", NULL, 1);
    VALUE("log(e)", NULL, 1);
    VALUE("log10(1000)", NULL, 3);
    VALUE("abs(-2.5)", NULL, 2.5);
    VALUE("floor(-2.5)", NULL, -3);
    VALUE("ceil(-2.5)", NULL, -2);
    VALUE("min(3, 1, 2)", NULL, 1);
    VALUE("max(3, 1, 2)", NULL, 3);
    VALUE("max(4)", NULL, 4);
    VALUE("hypot(3, 4)", NULL, 5);
    VALUE("pow(2, 10)", NULL, 1024);
    VALUE("pow(-8, 1/3*3)", NULL, -8);
    VALUE("2*sqrt(9)+1", NULL, 7);
    /* the edges of the domains: a root and a fractional power of zero are 0 */
    VALUE("sqrt(0)", NULL, 0);
    VALUE("0^0.5", NULL, 0);
    VALUE("pow(0, 0.5)", NULL, 0);
    VALUE("0^0", NULL, 1);
}

void test_expr_constants(void)
{
    VALUE("pi", NULL, 3.141592653589793);
    VALUE("e", NULL, 2.718281828459045);
    VALUE("2*pi", NULL, 6.283185307179586);

    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    CHECK(bs_vars_set(v, "e", 0.5) == 0);    /* a parameter named e wins */
    VALUE("e*4", v, 2);
    VALUE("pi", v, 3.141592653589793);
    bs_vars_free(v);
}

void test_expr_variables(void)
{
    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    if (!v)
        return;
    CHECK(bs_vars_count(v) == 0);
    CHECK(bs_vars_name(v, 0) == NULL);

    char name[8] = "mass";                   /* names are copied */
    CHECK(bs_vars_set(v, name, 2000) == 0);
    strcpy(name, "xxxx");
    CHECK(bs_vars_set(v, "g", 9.81) == 0);
    CHECK(bs_vars_set(v, "k_2", 30000) == 0);
    CHECK(bs_vars_count(v) == 3);
    CHECK_STR(bs_vars_name(v, 0), "mass");
    CHECK_STR(bs_vars_name(v, 1), "g");
    CHECK_STR(bs_vars_name(v, 2), "k_2");
    CHECK(bs_vars_name(v, 3) == NULL);

    double x = 0;
    CHECK(bs_vars_get(v, "mass", &x) == 0);
    CHECK_CLOSE(x, 2000, 0, 0);
    CHECK(bs_vars_get(v, "mas", &x) == -1);
    CHECK(bs_vars_get(v, "xxxx", &x) == -1);

    CHECK(bs_vars_set(v, "g", 10) == 0);    /* overwrite keeps the slot */
    CHECK(bs_vars_count(v) == 3);
    CHECK(bs_vars_get(v, "g", &x) == 0);
    CHECK_CLOSE(x, 10, 0, 0);
    CHECK_STR(bs_vars_name(v, 1), "g");

    for (int i = 0; i < 100; i++) {          /* growth past the first block */
        char n[16];
        snprintf(n, sizeof n, "p%d", i);
        CHECK(bs_vars_set(v, n, i) == 0);
    }
    CHECK(bs_vars_count(v) == 103);
    CHECK(bs_vars_get(v, "p77", &x) == 0);
    CHECK_CLOSE(x, 77, 0, 0);

    VALUE("mass*g", v, 20000);
    VALUE("k_2/mass + p3", v, 18);
    VALUE("sqrt(k_2/mass)", v, 3.872983346207417);

    CHECK(bs_vars_count(NULL) == 0);
    CHECK(bs_vars_get(NULL, "g", &x) == -1);
    bs_vars_free(v);
    bs_vars_free(NULL);
}

/* ---- Errors -------------------------------------------------------------- */

void test_expr_syntax_errors(void)
{
    ERROR("", NULL, 0, "empty expression");
    ERROR("   ", NULL, 3, "empty expression");
    ERROR("1 + #", NULL, 4, "unexpected character '#'");
    ERROR("2 * 3 $", NULL, 6, "unexpected character '$'");
    ERROR("1 +", NULL, 3, "unexpected end of expression");
    ERROR("-", NULL, 1, "unexpected end of expression");
    ERROR("(1+2", NULL, 4, "expected ')'");
    ERROR("(1+2 3", NULL, 5, "expected ')'");
    ERROR("1 2", NULL, 2, "unexpected '2' (missing operator?)");
    ERROR("2 pi", NULL, 2, "unexpected 'pi' (missing operator?)");
    ERROR("2(3)", NULL, 1, "unexpected '(' (missing operator?)");
    ERROR("(1))", NULL, 3, "unexpected ')'");
    ERROR("2*)", NULL, 2, "unexpected ')'");
    ERROR("()", NULL, 1, "unexpected ')'");
    ERROR("*3", NULL, 0, "unexpected '*'");
    ERROR("1,2", NULL, 1, "unexpected ','");
    ERROR("max(1 2)", NULL, 6, "expected ',' or ')'");
    ERROR("max(1,", NULL, 6, "unexpected end of expression");
    ERROR("1e", NULL, 0, "malformed number '1e'");
    ERROR("3 + 2e+", NULL, 4, "malformed number '2e+'");
    ERROR("1.5.2", NULL, 3, "unexpected '.2' (missing operator?)");
    ERROR("0x10", NULL, 1, "unexpected 'x10' (missing operator?)");
    ERROR("1e400", NULL, 0, "number out of range '1e400'");
    ERROR("1 + \x01", NULL, 4, "unexpected byte 0x01");
    /* Syntax is checked before evaluation: the '#' is reported, not 1/0. */
    ERROR("1/0 + #", NULL, 6, "unexpected character '#'");

    char deep[1024];                         /* nesting is bounded, no crash */
    memset(deep, '(', 500);
    strcpy(deep + 500, "1");
    memset(deep + 501, ')', 500);
    deep[1001] = '\0';
    ERROR(deep, NULL, 200, "expression is nested too deeply (more than 200 levels)");

    double x = 0;                            /* err may be NULL */
    CHECK(bs_expr_eval("1 +", NULL, &x, NULL) == -1);
}

void test_expr_name_errors(void)
{
    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    CHECK(bs_vars_set(v, "k1", 1) == 0);
    CHECK(bs_vars_set(v, "k2", 2) == 0);
    CHECK(bs_vars_set(v, "mass", 3) == 0);

    ERROR("k3 + 1", v, 0, "unknown name 'k3' (did you mean 'k1'?)");  /* tie: first */
    ERROR("2*mas", v, 2, "unknown name 'mas' (did you mean 'mass'?)");
    ERROR("amss", v, 0, "unknown name 'amss' (did you mean 'mass'?)");
    ERROR("1 + pie", v, 4, "unknown name 'pie' (did you mean 'pi'?)");
    ERROR("zzzzzz", v, 0, "unknown name 'zzzzzz'");
    ERROR("s + 1", NULL, 0, "unknown name 's'");  /* no variable in numbers */
    ERROR("2*sinn(1)", v, 2, "unknown function 'sinn' (did you mean 'sin'?)");
    ERROR("sqr(4)", v, 0, "unknown function 'sqr' (did you mean 'sqrt'?)");
    ERROR("frobnicate(4)", v, 0, "unknown function 'frobnicate'");
    ERROR("k1(2)", v, 0, "'k1' is not a function");
    ERROR("pi(2)", v, 0, "'pi' is not a function");
    ERROR("sin + 1", v, 0, "'sin' is a function: write sin(...)");
    ERROR("sqrt(1, 2)", v, 0, "sqrt takes 1 argument, got 2");
    ERROR("1 + sqrt()", v, 4, "sqrt takes 1 argument, got 0");
    ERROR("atan2(1)", v, 0, "atan2 takes 2 arguments, got 1");
    ERROR("hypot(1, 2, 3)", v, 0, "hypot takes 2 arguments, got 3");
    ERROR("min()", v, 0, "min takes at least 1 argument, got 0");
    ERROR("max(1, k4)", v, 7, "unknown name 'k4' (did you mean 'k1'?)");
    bs_vars_free(v);
}

void test_expr_math_errors(void)
{
    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    CHECK(bs_vars_set(v, "a", 2) == 0);

    ERROR("1/0", v, 2, "division by zero");
    ERROR("1 / (a - 2)", v, 4, "division by zero");
    ERROR("sqrt(-1)", v, 0, "sqrt of a negative number");
    ERROR("2 + sqrt(1 - a)", v, 4, "sqrt of a negative number");
    ERROR("log(0)", v, 0, "log of a non-positive number");
    ERROR("log10(-a)", v, 0, "log10 of a non-positive number");
    ERROR("asin(a)", v, 0, "asin of a number outside [-1, 1]");
    ERROR("acos(-1.5)", v, 0, "acos of a number outside [-1, 1]");
    ERROR("exp(1000)", v, 0, "result is not finite");
    ERROR("1e308 * 10", v, 6, "result is not finite");
    ERROR("1e308 + 1e308", v, 6, "result is not finite");
    ERROR("10^400", v, 2, "result is not finite");
    ERROR("(-8)^(1/3)", v, 4, "negative base with a non-integer exponent");
    ERROR("0^-1", v, 1, "zero to a negative power");
    ERROR("pow(-8, 0.5)", v, 0, "pow: negative base with a non-integer exponent");
    ERROR("pow(0, -2)", v, 0, "pow: zero to a negative power");
    VALUE("(-8)^(1/3*3)", v, -8);            /* a whole exponent is fine */
    VALUE("0^0", v, 1);
    bs_vars_free(v);
}

/* ---- Comparisons, logic and choices ------------------------------------- */

/* Comparisons are 1 or 0; && and || short-circuit, c ? a : b takes one
   branch (so a guarded sqrt of a negative number is no error), and their
   precedence is C's below the arithmetic; sign and noevent are functions
   of numbers too. */
void test_expr_logic(void)
{
    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    CHECK(bs_vars_set(v, "a", 2) == 0);
    CHECK(bs_vars_set(v, "b", -1) == 0);
    VALUE("a < 3", v, 1);
    VALUE("a <= 2", v, 1);
    VALUE("a > 2", v, 0);
    VALUE("a >= 2", v, 1);
    VALUE("a == 2", v, 1);
    VALUE("a != 2", v, 0);
    VALUE("1 + 2 < 4", v, 1);                /* arithmetic binds tighter */
    VALUE("2*(a > 1) + 1", v, 3);
    VALUE("a > 1 && b > 0", v, 0);
    VALUE("a > 1 || b > 0", v, 1);
    VALUE("a > 1 && b < 0 && 3", v, 1);
    VALUE("0 || 0 || 5", v, 1);
    VALUE("0 || a < 1 && 1", v, 0);          /* && binds tighter than || */
    VALUE("!0", v, 1);
    VALUE("!a", v, 0);
    VALUE("!!a", v, 1);
    VALUE("!a + 1", v, 1);                   /* ! is unary, as in C */
    VALUE("a > 0 ? 10 : 20", v, 10);
    VALUE("b > 0 ? 10 : 20", v, 20);
    VALUE("b ? 10 : 20", v, 10);             /* a number as a condition: not 0 */
    VALUE("a > 3 ? 1 : a > 1 ? 2 : 3", v, 2);  /* right-associative */
    VALUE("a > 0 || b > 0 ? 1 : 2", v, 1);
    VALUE("1 + (a > 0 ? 1 : 2) * 3", v, 4);
    VALUE("b >= 0 ? sqrt(b) : -b", v, 1);     /* the branch not taken is not evaluated */
    VALUE("b > 0 && sqrt(b) > 1", v, 0);
    VALUE("sign(-3) + 2*sign(0) + 4*sign(a)", v, 3);
    VALUE("noevent(max(a, 3))", v, 3);
    ERROR("1 < 2 < 3", v, 6, "comparisons do not chain: write a < b && b < c");
    ERROR("a = 2", v, 2, "unexpected character '=' ('==' compares)");
    ERROR("a & b", v, 2, "unexpected character '&' ('&&' is and)");
    ERROR("a | b", v, 2, "unexpected character '|' ('||' is or)");
    ERROR("a ? 1", v, 5, "expected ':' (a ? b : c)");
    ERROR("a ? 1 : ", v, 8, "unexpected end of expression");
    ERROR("a > 0 ? 1 : zzzz", v, 12, "unknown name 'zzzz'");  /* checked, though not taken */
    ERROR("0 && sqr(4)", v, 5, "unknown function 'sqr' (did you mean 'sqrt'?)");
    ERROR("a[1]", v, 0, "'a' is a number: it takes no index");
    ERROR("u[1]", v, 0, "unknown name 'u'");
    ERROR("a[1", v, 3, "expected ']'");
    ERROR("a <= ", v, 5, "unexpected end of expression");
    ERROR("a && || b", v, 5, "unexpected '||'");
    ERROR(":", v, 0, "unexpected ':'");
    ERROR("noevent(1, 2)", v, 0, "noevent takes 1 argument, got 2");
    char deep[1200];                         /* nested choices are bounded too */
    size_t n = 0;
    for (int i = 0; i < 300; i++)
        n += (size_t)snprintf(deep + n, sizeof deep - n, "a?");
    strcpy(deep + n, "1:2");
    ERROR(deep, v, 400, "expression is nested too deeply (more than 200 levels)");
    POLY("(a > 1 ? s : 1) + 1", v, 0, 1, 1);
    POLY_ERROR("s < 1", v, 0, "cannot compare a polynomial in s");
    POLY_ERROR("s ? 1 : 2", v, 0, "cannot test a polynomial in s");
    POLY_ERROR("1 && s", v, 5, "cannot apply && to a polynomial in s");
    POLY_ERROR("!s", v, 1, "cannot apply ! to a polynomial in s");
    bs_vars_free(v);
}

void test_expr_closest_name(void)
{
    const char *const names[] = {"k1", "k2", "mass", "damping", "pi"};
    size_t n = sizeof names / sizeof names[0];
    CHECK_STR(bs_closest_name("k3", names, n), "k1");          /* tie: first */
    CHECK_STR(bs_closest_name("k2", names, n), "k2");          /* exact */
    CHECK_STR(bs_closest_name("mas", names, n), "mass");       /* deletion */
    CHECK_STR(bs_closest_name("masss", names, n), "mass");     /* insertion */
    CHECK_STR(bs_closest_name("amss", names, n), "mass");      /* transposition */
    CHECK_STR(bs_closest_name("dampnig", names, n), "damping");
    CHECK_STR(bs_closest_name("dmpng", names, n), "damping");  /* two insertions */
    CHECK(bs_closest_name("zzzzzz", names, n) == NULL);
    CHECK(bs_closest_name("k3", names, 0) == NULL);

    /* The threshold is max(1, len/3) + 1: 3 for a six-letter word. */
    const char *const six[] = {"abcxyz"};
    const char *const far[] = {"axxxxf"};
    CHECK_STR(bs_closest_name("abcdef", six, 1), "abcxyz");    /* distance 3 */
    CHECK(bs_closest_name("abcdef", far, 1) == NULL);          /* distance 4 */
    const char *const one[] = {"xy"};
    CHECK(bs_closest_name("a", one, 1) == NULL);               /* one letter: never */
    const char *const three[] = {"xyz"};
    CHECK(bs_closest_name("a", three, 1) == NULL);             /* distance 3 */
}

/* ---- Polynomials --------------------------------------------------------- */

void test_expr_poly_expand(void)
{
    POLY("(2*s^2 + 3*s + 1)*(s - 1)", NULL, 0, 2, 1, -2, -1);
    POLY("(s+1)^3", NULL, 0, 1, 3, 3, 1);
    POLY("(s-2)^2*(s+2)^2", NULL, 0, 1, 0, -8, 0, 16);
    POLY("s*0", NULL, 0, 0);
    POLY("s - s", NULL, 0, 0);
    POLY("s^2 + 1 - s^2", NULL, 0, 1);
    POLY("5", NULL, 0, 5);
    POLY("s", NULL, 0, 1, 0);
    POLY("s^0", NULL, 0, 1);
    POLY("-s^2", NULL, 0, -1, 0, 0);
    POLY("s/2 + 1", NULL, 0, 0.5, 1);
    POLY("(s^2 + 2*s)/4", NULL, 0, 0.25, 0.5, 0);
    POLY("2^3*s", NULL, 0, 8, 0);
    POLY("sqrt(4)*s + pi", NULL, 0, 2, 3.141592653589793);
    POLY("s^(1+1)", NULL, 0, 1, 0, 0);
    POLY("(s^2)^3", NULL, 0, 1, 0, 0, 0, 0, 0, 0);
    POLY("(1 - s)^2", NULL, 0, 1, -2, 1);

    bs_vars *v = bs_vars_new();
    CHECK(v != NULL);
    CHECK(bs_vars_set(v, "m", 2) == 0);
    CHECK(bs_vars_set(v, "c", 3) == 0);
    CHECK(bs_vars_set(v, "k", 4) == 0);
    CHECK(bs_vars_set(v, "s", 99) == 0);     /* the variable wins over a parameter */
    POLY("m*s^2 + c*s + k", v, 0, 2, 3, 4);
    POLY("(m*s^2 + c*s + k)/m", v, 0, 1, 1.5, 2);
    bs_vars_free(v);

    double *coef = NULL;                     /* another variable name */
    int n = 0;
    bs_expr_error err;
    CHECK(bs_expr_eval_poly("(z + 1)*(z - 1)", NULL, "z", &coef, &n, &err) == 0);
    CHECK(n == 3);
    if (n == 3) {
        CHECK_CLOSE(coef[0], 1, 0, 0);
        CHECK_CLOSE(coef[1], 0, 0, 0);
        CHECK_CLOSE(coef[2], -1, 0, 0);
    }
    free(coef);
}

/* The denominator of the half-car suspension's transfer functions, by
   Cramer's rule on the 2x2 system in s; all coefficients are exact in
   binary floating point. */
void test_expr_poly_suspension(void)
{
    bs_vars *v = suspension_vars();
    POLY("(m*s^2+(c1+c2)*s+k1+k2)*(J*s^2+(c2*l2^2+c1*l1^2)*s+k2*l2^2+k1*l1^2)"
         " - ((c2*l2-c1*l1)*s+k2*l2-k1*l1)^2", v, 1e-15,
         5e6, 3.45e7, 4.0125e8, 1.125e9, 5.625e9);
    /* The numerators share the same parameters. */
    POLY("J*s^2+(c2*l2^2+c1*l1^2)*s+k2*l2^2+k1*l1^2", v, 1e-15, 2500, 9750, 97500);
    bs_vars_free(v);
}

void test_expr_poly_errors(void)
{
    bs_vars *v = suspension_vars();
    POLY_ERROR("1/s", v, 2, "cannot divide by a polynomial in s");
    POLY_ERROR("m / (s + 1)", v, 4, "cannot divide by a polynomial in s");
    POLY_ERROR("s/0", v, 2, "division by zero");
    POLY_ERROR("s/(k1 - k2)", v, 2, "division by zero");
    POLY_ERROR("s^0.5", v, 2,
               "cannot raise a polynomial in s to the power 0.5: the exponent must be"
               " a whole number from 0 to 64");
    POLY_ERROR("s^-1", v, 2,
               "cannot raise a polynomial in s to the power -1: the exponent must be"
               " a whole number from 0 to 64");
    POLY_ERROR("(s+1)^65", v, 6,
               "cannot raise a polynomial in s to the power 65: the exponent must be"
               " a whole number from 0 to 64");
    POLY_ERROR("2^s", v, 2, "cannot use a polynomial in s as an exponent");
    POLY_ERROR("sin(s)", v, 4, "cannot take sin of a polynomial in s");
    POLY_ERROR("max(1, 2*s)", v, 7, "cannot take max of a polynomial in s");
    POLY_ERROR("(s^64)^4*s^64", v, 8, "polynomial degree 320 exceeds the limit of 256");
    POLY_ERROR("k3*s", v, 0, "unknown name 'k3' (did you mean 'k1'?)");
    POLY_ERROR("t + 1", NULL, 0, "unknown name 't'");
    POLY_ERROR("(s + 1", v, 6, "expected ')'");
    POLY_ERROR("s^2 + #", v, 6, "unexpected character '#'");
    POLY_ERROR("1e300*s^2*1e300", v, 9, "result is not finite");
    POLY_ERROR("", v, 0, "empty expression");
    bs_vars_free(v);
}

/* ---- Compiled programs (expr_compile.c): what becomes a switch ---------- */

/* Compile text with k = 3 and two inputs (u1 [unless one], u2); check the
   switches, zero-crossing functions and stack depth the program has. */
static void expect_program(const char *file, int line, const char *text, int n_inputs,
                           int switches, int functions, int stack)
{
    bs_vars *v = bs_vars_new();
    bs_arena arena = {0};
    struct bs_program *p = NULL;
    bs_expr_error err;
    if (!v || bs_vars_set(v, "k", 3) != 0) {
        bs_test_fail(file, line, "out of memory");
    } else if (bs_expr_compile(text, v, n_inputs, &arena, &p, &err) != 0) {
        bs_test_fail(file, line, "\"%s\": unexpected error at %d: %s", text, err.offset,
                     err.message);
    } else if (p->n_switches != switches || p->n_zc != functions || p->stack != stack) {
        bs_test_fail(file, line, "\"%s\": %d switches, %d functions, stack %d; want %d, %d, %d",
                     text, p->n_switches, p->n_zc, p->stack, switches, functions, stack);
    }
    bs_arena_free(&arena);
    bs_vars_free(v);
}
#define EXPECT_PROGRAM(text, n, sw, zc, st) expect_program(__FILE__, __LINE__, text, n, sw, zc, st)

void test_expr_programs(void)
{
    EXPECT_PROGRAM("k*u^2 + sin(t)", 1, 0, 0, 3);            /* smooth: no switch */
    EXPECT_PROGRAM("max(0, k*u)", 1, 1, 1, 3);
    EXPECT_PROGRAM("max(0, u, -u)", 1, 2, 2, 2);              /* folded left: two pairs */
    EXPECT_PROGRAM("abs(u1) + sign(u2)", 2, 2, 2, 2);
    EXPECT_PROGRAM("floor(t) + ceil(t)", 0, 2, 4, 2);         /* two functions each */
    EXPECT_PROGRAM("u > 0 ? 2*u : 0", 1, 1, 1, 2);
    EXPECT_PROGRAM("u1 > 0 && u2 < 1 ? 1 : 0", 2, 2, 2, 2);
    EXPECT_PROGRAM("u ? 1 : 2", 1, 1, 1, 2);                  /* u != 0 */
    EXPECT_PROGRAM("noevent(max(0, u) + abs(u))", 1, 0, 0, 2);
    EXPECT_PROGRAM("k > 1 ? abs(u) : max(0, u)", 1, 1, 1, 1); /* a constant condition: one branch */
    EXPECT_PROGRAM("sqrt(k^2 + 16) * u", 1, 0, 0, 2);         /* folded to 5 */
    EXPECT_PROGRAM("k*t", 0, 0, 0, 2);
}

void test_expr_program_errors(void)
{
    static const struct { const char *text; int n, offset; const char *message; } cases[] = {
        {"u + 1", 0, 0, "'u': the block has no inputs (inputs: 1 gives it u)"},
        {"u1 + 1", 1, 0, "'u1': the block has one input, u (inputs: N gives it u1 .. uN)"},
        {"u1 - u", 2, 5, "'u': the block has 2 inputs, u1 .. u2"},
        {"u1 + u3", 2, 5, "'u3': the block has 2 inputs, u1 .. u2 (inputs: 3 gives it a u3)"},
        {"u[u]", 1, 2, "an index must be a constant (a number or an expression of parameters)"},
        {"u[0]", 1, 2, "an index must be a whole number from 1, not 0"},
        {"t[1]", 1, 0, "'t' is the time: it takes no index"},
        {"kk*u", 1, 0, "unknown name 'kk' (did you mean 'k'?)"},
        {"u + sqrt(-k)", 1, 4, "sqrt of a negative number"},
    };
    bs_vars *v = bs_vars_new();
    CHECK(v && bs_vars_set(v, "k", 3) == 0);
    for (size_t i = 0; v && i < sizeof cases / sizeof cases[0]; i++) {
        bs_arena arena = {0};
        struct bs_program *p = NULL;
        bs_expr_error err;
        if (bs_expr_compile(cases[i].text, v, cases[i].n, &arena, &p, &err) == 0)
            bs_test_fail(__FILE__, __LINE__, "\"%s\" compiled", cases[i].text);
        else if (err.offset != cases[i].offset || strcmp(err.message, cases[i].message) != 0)
            bs_test_fail(__FILE__, __LINE__, "\"%s\": at %d \"%s\", want at %d \"%s\"",
                         cases[i].text, err.offset, err.message, cases[i].offset,
                         cases[i].message);
        bs_arena_free(&arena);
    }
    bs_vars_free(v);
}
