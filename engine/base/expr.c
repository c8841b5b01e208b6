/*
 * expr.c -- evaluating parameter expressions and polynomials in s.
 *
 * How it works: expr_parse.c turns the text into a tree (expr_tree.h);
 * one evaluator here then walks it over polynomials: dense coefficient
 * arrays, lowest power first inside this file.  A number is a polynomial
 * of degree 0 and the variable, when there is one, is the polynomial
 * [0, 1].  bs_expr_eval is the same walk with no variable, so every value
 * stays a constant.  Each operation checks what it may do with a
 * non-constant operand (divide only by a constant, raise only to a whole
 * power, call functions only on constants) and that its result is finite,
 * and every error carries the byte offset of the offending token.
 *
 * Names resolve in this order: the polynomial variable, the caller's
 * variables, the constants pi and e; function names are a separate space.
 * Every name and call of the tree is checked before anything is
 * evaluated, because c ? a : b, && and || evaluate only what they need:
 * a typo in a branch not taken is still an error.  Comparisons and logic
 * work on numbers (1 and 0) and refuse polynomials.
 */
#include "base/expr_tree.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))

enum {
    MAX_EXPONENT = 64,  /* largest power of a non-constant polynomial */
    MAX_DEGREE = 256    /* largest degree of any intermediate polynomial */
};

/* Does the name of `length` bytes at `text` spell `name`? */
static int name_is(const char *text, int length, const char *name)
{
    return strlen(name) == (size_t)length && memcmp(text, name, (size_t)length) == 0;
}

/* ---- Constants and functions (data) -------------------------------------- */

static const struct constant {
    const char *name;   /* as written in an expression */
    double value;       /* its value */
} constants[] = {
    {"pi", 3.14159265358979323846},
    {"e", 2.71828182845904523536},
};

static double sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
static double same(double x) { return x; }

static const struct bs_expr_function functions[] = {
    {"sqrt", 1, sqrt, NULL, DOMAIN_NON_NEGATIVE},
    {"sin", 1, sin, NULL, DOMAIN_ANY},
    {"cos", 1, cos, NULL, DOMAIN_ANY},
    {"tan", 1, tan, NULL, DOMAIN_ANY},
    {"asin", 1, asin, NULL, DOMAIN_UNIT},
    {"acos", 1, acos, NULL, DOMAIN_UNIT},
    {"atan", 1, atan, NULL, DOMAIN_ANY},
    {"atan2", 2, NULL, atan2, DOMAIN_ANY},
    {"exp", 1, exp, NULL, DOMAIN_ANY},
    {"log", 1, log, NULL, DOMAIN_POSITIVE},
    {"log10", 1, log10, NULL, DOMAIN_POSITIVE},
    {"abs", 1, fabs, NULL, DOMAIN_ANY},
    {"floor", 1, floor, NULL, DOMAIN_ANY},
    {"ceil", 1, ceil, NULL, DOMAIN_ANY},
    {"min", -1, NULL, fmin, DOMAIN_ANY},
    {"max", -1, NULL, fmax, DOMAIN_ANY},
    {"hypot", 2, NULL, hypot, DOMAIN_ANY},
    {"pow", 2, NULL, pow, DOMAIN_POWER},
    {"sign", 1, sign, NULL, DOMAIN_ANY},
    {"noevent", 1, same, NULL, DOMAIN_ANY},
};

static const struct bs_expr_function *find_function(const char *name, int length)
{
    for (size_t i = 0; i < COUNT_OF(functions); i++)
        if (name_is(name, length, functions[i].name))
            return &functions[i];
    return NULL;
}

const struct bs_expr_function *bs_expr_function(const char *name, int length)
{
    return find_function(name, length);
}

static const struct constant *find_constant(const char *name, int length)
{
    for (size_t i = 0; i < COUNT_OF(constants); i++)
        if (name_is(name, length, constants[i].name))
            return &constants[i];
    return NULL;
}

/* Why base^exponent has no real value, or NULL if it may have one. */
static const char *power_error(double base, double exponent)
{
    if (base < 0 && exponent != floor(exponent))
        return "negative base with a non-integer exponent";
    if (base == 0 && exponent < 0)
        return "zero to a negative power";
    return NULL;
}

/* 0, or -1 with the error recorded at pos if args are outside f's domain. */
static int check_domain(bs_expr_error *err, int pos, const struct bs_expr_function *f,
                        const double *args)
{
    const char *why = NULL;
    switch (f->domain) {
    case DOMAIN_ANY:
        break;
    case DOMAIN_NON_NEGATIVE:
        why = args[0] < 0 ? "of a negative number" : NULL;
        break;
    case DOMAIN_POSITIVE:
        why = args[0] <= 0 ? "of a non-positive number" : NULL;
        break;
    case DOMAIN_UNIT:
        why = fabs(args[0]) > 1 ? "of a number outside [-1, 1]" : NULL;
        break;
    case DOMAIN_POWER:
        why = power_error(args[0], args[1]);
        if (why)
            bs_expr_set_error(err, pos, "%s: %s", f->name, why);
        return why ? -1 : 0;
    }
    if (why)
        bs_expr_set_error(err, pos, "%s %s", f->name, why);
    return why ? -1 : 0;
}

/* ---- Polynomials --------------------------------------------------------- */

/* c[i] is the coefficient of var^i; n >= 1 and c[n-1] != 0 unless n == 1. */
struct poly {
    double *c;  /* malloc'd coefficients, lowest power first */
    int n;      /* how many */
};

struct evaluator {
    const char *text;     /* the expression, for names */
    const bs_vars *vars;  /* the caller's variables, may be NULL */
    const char *var;      /* the polynomial variable, or NULL for numbers */
    bs_expr_error *err;   /* where errors go */
    const char *const *signals; /* names checked but not evaluated here */
    size_t n_signals;
};

static void poly_free(struct poly *a)
{
    free(a->c);
    a->c = NULL;
    a->n = 0;
}

static int poly_alloc(struct evaluator *ev, struct poly *a, int n, int pos)
{
    a->c = calloc((size_t)n, sizeof *a->c);
    a->n = a->c ? n : 0;
    if (!a->c)
        bs_expr_set_error(ev->err, pos, "out of memory");
    return a->c ? 0 : -1;
}

static int poly_constant(struct evaluator *ev, struct poly *a, double value, int pos)
{
    if (poly_alloc(ev, a, 1, pos) < 0)
        return -1;
    a->c[0] = value;
    return 0;
}

/* Trim, then insist every coefficient is finite (frees a if not). */
static int poly_settle(struct evaluator *ev, struct poly *a, int pos)
{
    while (a->n > 1 && a->c[a->n - 1] == 0)
        a->n--;
    for (int i = 0; i < a->n; i++) {
        if (!isfinite(a->c[i])) {
            poly_free(a);
            bs_expr_set_error(ev->err, pos, "result is not finite");
            return -1;
        }
    }
    return 0;
}

/* acc += sign * b */
static int poly_add(struct evaluator *ev, struct poly *acc, const struct poly *b, double sign,
                    int pos)
{
    if (b->n > acc->n) {
        double *c = realloc(acc->c, (size_t)b->n * sizeof *c);
        if (!c) {
            bs_expr_set_error(ev->err, pos, "out of memory");
            return -1;
        }
        for (int i = acc->n; i < b->n; i++)
            c[i] = 0;
        acc->c = c;
        acc->n = b->n;
    }
    for (int i = 0; i < b->n; i++)
        acc->c[i] += sign * b->c[i];
    return poly_settle(ev, acc, pos);
}

/* acc *= b */
static int poly_multiply(struct evaluator *ev, struct poly *acc, const struct poly *b, int pos)
{
    int degree = (acc->n - 1) + (b->n - 1);
    if (degree > MAX_DEGREE) {
        bs_expr_set_error(ev->err, pos, "polynomial degree %d exceeds the limit of %d", degree,
                          MAX_DEGREE);
        return -1;
    }
    struct poly product;
    if (poly_alloc(ev, &product, degree + 1, pos) < 0)
        return -1;
    for (int i = 0; i < acc->n; i++)
        for (int j = 0; j < b->n; j++)
            product.c[i + j] += acc->c[i] * b->c[j];
    poly_free(acc);
    *acc = product;
    return poly_settle(ev, acc, pos);
}

/* ---- Evaluator ----------------------------------------------------------- */

static int eval(struct evaluator *ev, const struct node *nd, struct poly *out);
static int eval_logic(struct evaluator *ev, const struct node *nd, struct poly *out);

/* The value of a node that must be constant; when it is not, the message
   is "cannot <before>a polynomial in s<after>". */
static int eval_constant(struct evaluator *ev, const struct node *nd, const char *before,
                         const char *after, double *value)
{
    struct poly a;
    if (eval(ev, nd, &a) < 0)
        return -1;
    int constant = a.n == 1;
    *value = a.c[0];
    poly_free(&a);
    if (!constant) {
        bs_expr_set_error(ev->err, nd->start, "cannot %sa polynomial in %s%s", before, ev->var,
                          after);
        return -1;
    }
    return 0;
}

/* Suggest among `candidates` for the name at nd, and report it unknown. */
static int unknown(struct evaluator *ev, const struct node *nd, const char *kind,
                   const char *const *candidates, size_t n)
{
    const char *name = ev->text + nd->pos;
    char *word = malloc((size_t)nd->length + 1);
    const char *guess = NULL;
    if (word) {
        memcpy(word, name, (size_t)nd->length);
        word[nd->length] = '\0';
        guess = bs_closest_name(word, candidates, n);
        free(word);
    }
    if (guess)
        bs_expr_set_error(ev->err, nd->pos, "unknown %s '%.*s' (did you mean '%s'?)", kind,
                          bs_expr_quoted_length(nd->length), name, guess);
    else
        bs_expr_set_error(ev->err, nd->pos, "unknown %s '%.*s'", kind,
                          bs_expr_quoted_length(nd->length), name);
    return -1;
}

static int unknown_name(struct evaluator *ev, const struct node *nd)
{
    size_t nvars = bs_vars_count(ev->vars), n = 0;
    const char **candidates =
        malloc((ev->n_signals + nvars + 1 + COUNT_OF(constants)) * sizeof *candidates);
    if (candidates) {
        for (size_t i = 0; i < ev->n_signals; i++)
            candidates[n++] = ev->signals[i];
        for (size_t i = 0; i < nvars; i++)
            candidates[n++] = bs_vars_name(ev->vars, i);
        if (ev->var)
            candidates[n++] = ev->var;
        for (size_t i = 0; i < COUNT_OF(constants); i++)
            candidates[n++] = constants[i].name;
    }
    unknown(ev, nd, "name", candidates, n);
    free(candidates);
    return -1;
}

/* ---- Names, checked before anything is evaluated ------------------------- */

static int is_signal(const struct evaluator *ev, const char *name, int length)
{
    for (size_t i = 0; i < ev->n_signals; i++)
        if (name_is(name, length, ev->signals[i]))
            return 1;
    return 0;
}

/* A name that stands for a number: the variable, a caller's, a constant. */
static int is_number(const struct evaluator *ev, const char *name, int length)
{
    return (ev->var && name_is(name, length, ev->var)) ||
           bs_vars_getn(ev->vars, name, (size_t)length, &(double){0}) == 0 ||
           find_constant(name, length) != NULL;
}

/* A NODE_NAME or the name of a NODE_INDEX. */
static int check_name(struct evaluator *ev, const struct node *nd)
{
    const char *name = ev->text + nd->pos;
    if (is_signal(ev, name, nd->length))
        return 0;
    if (is_number(ev, name, nd->length)) {
        if (nd->kind != NODE_INDEX)
            return 0;
        bs_expr_set_error(ev->err, nd->pos, "'%.*s' is a number: it takes no index",
                          bs_expr_quoted_length(nd->length), name);
        return -1;
    }
    if (find_function(name, nd->length)) {
        bs_expr_set_error(ev->err, nd->pos, "'%.*s' is a function: write %.*s(...)",
                          nd->length, name, nd->length, name);
        return -1;
    }
    return unknown_name(ev, nd);
}

static int check_arity(struct evaluator *ev, const struct bs_expr_function *f,
                       const struct node *nd);

/* The function a NODE_CALL calls, or NULL with the error recorded. */
static const struct bs_expr_function *check_call(struct evaluator *ev, const struct node *nd)
{
    const char *name = ev->text + nd->pos;
    const struct bs_expr_function *f = find_function(name, nd->length);
    if (!f) {
        if (is_signal(ev, name, nd->length) || is_number(ev, name, nd->length)) {
            bs_expr_set_error(ev->err, nd->pos, "'%.*s' is not a function",
                              bs_expr_quoted_length(nd->length), name);
            return NULL;
        }
        const char *names[COUNT_OF(functions)];
        for (size_t i = 0; i < COUNT_OF(functions); i++)
            names[i] = functions[i].name;
        unknown(ev, nd, "function", names, COUNT_OF(functions));
        return NULL;
    }
    return check_arity(ev, f, nd) < 0 ? NULL : f;
}

static int check_names(struct evaluator *ev, const struct node *nd)
{
    if ((nd->kind == NODE_NAME || nd->kind == NODE_INDEX) && check_name(ev, nd) < 0)
        return -1;
    if (nd->kind == NODE_CALL && !check_call(ev, nd))
        return -1;
    for (const struct node *child = nd->child; child; child = child->next)
        if (check_names(ev, child) < 0)
            return -1;
    return 0;
}

static int eval_name(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    const char *name = ev->text + nd->pos;
    if (ev->var && name_is(name, nd->length, ev->var)) {
        if (poly_alloc(ev, out, 2, nd->pos) < 0)
            return -1;
        out->c[1] = 1;                       /* the polynomial var: [0, 1] */
        return 0;
    }
    double value;
    if (bs_vars_getn(ev->vars, name, (size_t)nd->length, &value) == 0)
        return poly_constant(ev, out, value, nd->pos);
    const struct constant *k = find_constant(name, nd->length);
    if (k)
        return poly_constant(ev, out, k->value, nd->pos);
    if (find_function(name, nd->length)) {
        bs_expr_set_error(ev->err, nd->pos, "'%.*s' is a function: write %.*s(...)",
                          nd->length, name, nd->length, name);
        return -1;
    }
    return unknown_name(ev, nd);
}

static int check_arity(struct evaluator *ev, const struct bs_expr_function *f,
                       const struct node *nd)
{
    if (f->arity < 0 && nd->count < 1) {
        bs_expr_set_error(ev->err, nd->pos, "%s takes at least 1 argument, got %d", f->name,
                          nd->count);
        return -1;
    }
    if (f->arity >= 0 && nd->count != f->arity) {
        bs_expr_set_error(ev->err, nd->pos, "%s takes %d argument%s, got %d", f->name, f->arity,
                          f->arity == 1 ? "" : "s", nd->count);
        return -1;
    }
    return 0;
}

static int eval_call(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    const struct bs_expr_function *f = check_call(ev, nd);
    if (!f)
        return -1;
    char what[32];
    snprintf(what, sizeof what, "take %s of ", f->name);
    double args[2] = {0, 0}, fold = 0;
    int i = 0;
    for (const struct node *arg = nd->child; arg; arg = arg->next, i++) {
        double x;
        if (eval_constant(ev, arg, what, "", &x) < 0)
            return -1;
        if (f->arity < 0)
            fold = i == 0 ? x : f->two(fold, x);
        else
            args[i] = x;
    }
    if (check_domain(ev->err, nd->pos, f, args) < 0)
        return -1;
    double y = f->arity < 0 ? fold : f->arity == 1 ? f->one(args[0]) : f->two(args[0], args[1]);
    if (poly_constant(ev, out, y, nd->pos) < 0)
        return -1;
    return poly_settle(ev, out, nd->pos);
}

static int eval_power(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    const struct node *base_node = nd->child, *exponent_node = nd->child->next;
    double exponent;
    if (eval(ev, base_node, out) < 0)
        return -1;
    if (eval_constant(ev, exponent_node, "use ", " as an exponent", &exponent) < 0) {
        poly_free(out);
        return -1;
    }
    if (out->n == 1) {                       /* a number: any real power */
        const char *why = power_error(out->c[0], exponent);
        if (why) {
            poly_free(out);
            bs_expr_set_error(ev->err, nd->pos, "%s", why);
            return -1;
        }
        out->c[0] = pow(out->c[0], exponent);
        return poly_settle(ev, out, nd->pos);
    }
    if (exponent != floor(exponent) || exponent < 0 || exponent > MAX_EXPONENT) {
        poly_free(out);
        bs_expr_set_error(ev->err, exponent_node->start,
                          "cannot raise a polynomial in %s to the power %g: the exponent must be"
                          " a whole number from 0 to %d", ev->var, exponent, MAX_EXPONENT);
        return -1;
    }
    /* Repeated multiplication: the same rounding as writing it out. */
    struct poly base = *out;
    if (poly_constant(ev, out, 1, nd->pos) < 0) {
        poly_free(&base);
        return -1;
    }
    int rc = 0;
    for (int k = 0; k < (int)exponent && rc == 0; k++)
        rc = poly_multiply(ev, out, &base, nd->pos);
    poly_free(&base);
    if (rc < 0)
        poly_free(out);
    return rc;
}

/* acc = acc <op> b, for an operand of a sum or product. */
static int apply(struct evaluator *ev, const struct node *operand, struct poly *acc,
                 const struct poly *b)
{
    switch (operand->op) {
    case '+':
        return poly_add(ev, acc, b, 1.0, operand->op_pos);
    case '-':
        return poly_add(ev, acc, b, -1.0, operand->op_pos);
    case '*':
        return poly_multiply(ev, acc, b, operand->op_pos);
    default:                                 /* '/' */
        if (b->n != 1) {
            bs_expr_set_error(ev->err, operand->start, "cannot divide by a polynomial in %s",
                              ev->var);
            return -1;
        }
        if (b->c[0] == 0) {
            bs_expr_set_error(ev->err, operand->start, "division by zero");
            return -1;
        }
        for (int i = 0; i < acc->n; i++)
            acc->c[i] /= b->c[0];
        return poly_settle(ev, acc, operand->op_pos);
    }
}

static int eval_chain(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    if (eval(ev, nd->child, out) < 0)
        return -1;
    for (const struct node *operand = nd->child->next; operand; operand = operand->next) {
        struct poly b = {NULL, 0};
        int rc = eval(ev, operand, &b);
        if (rc == 0)
            rc = apply(ev, operand, out, &b);
        poly_free(&b);
        if (rc < 0) {
            poly_free(out);
            return -1;
        }
    }
    return 0;
}

/* a <relation> b, 1 or 0. */
static double compare(char relation, double a, double b)
{
    switch (relation) {
    case BS_CMP_LT: return a < b;
    case BS_CMP_LE: return a <= b;
    case BS_CMP_GT: return a > b;
    case BS_CMP_GE: return a >= b;
    case BS_CMP_EQ: return a == b;
    default: return a != b;
    }
}

/* Comparisons, !, && and || (both short-circuit), and c ? a : b, which
   evaluates only the branch it takes (its names are checked beforehand):
   on numbers, with 1 for true and 0 for false. */
static int eval_logic(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    const struct node *a = nd->child;
    double x, y, value;
    switch (nd->kind) {
    case NODE_COMPARE:
        if (eval_constant(ev, a, "compare ", "", &x) < 0 ||
            eval_constant(ev, a->next, "compare ", "", &y) < 0)
            return -1;
        value = compare(nd->relation, x, y);
        break;
    case NODE_NOT:
        if (eval_constant(ev, a, "apply ! to ", "", &x) < 0)
            return -1;
        value = x == 0;
        break;
    case NODE_CHOICE:
        if (eval_constant(ev, a, "test ", "", &x) < 0)
            return -1;
        return eval(ev, x != 0 ? a->next : a->next->next, out);
    default: {                               /* && and || */
        int is_and = nd->kind == NODE_AND;
        value = is_and;
        for (; a; a = a->next) {
            if (eval_constant(ev, a, is_and ? "apply && to " : "apply || to ", "", &x) < 0)
                return -1;
            if ((x != 0) != is_and) {        /* false for &&, true for || */
                value = !is_and;
                break;
            }
        }
        break;
    }
    }
    return poly_constant(ev, out, value, nd->pos);
}

/* On failure *out is left empty (nothing to free). */
static int eval(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    out->c = NULL;
    out->n = 0;
    switch (nd->kind) {
    case NODE_NUMBER:
        return poly_constant(ev, out, nd->number, nd->pos);
    case NODE_NAME:
        return eval_name(ev, nd, out);
    case NODE_CALL:
        return eval_call(ev, nd, out);
    case NODE_NEGATE:
        if (eval(ev, nd->child, out) < 0)
            return -1;
        for (int i = 0; i < out->n; i++)
            out->c[i] = -out->c[i];
        return 0;
    case NODE_POWER:
        return eval_power(ev, nd, out);
    case NODE_SUM:
    case NODE_PRODUCT:
        return eval_chain(ev, nd, out);
    case NODE_INDEX:                         /* the name check reports it */
        bs_expr_set_error(ev->err, nd->pos, "'%.*s' takes no index",
                          bs_expr_quoted_length(nd->length), ev->text + nd->pos);
        return -1;
    case NODE_COMPARE:
    case NODE_NOT:
    case NODE_AND:
    case NODE_OR:
    case NODE_CHOICE:
        return eval_logic(ev, nd, out);
    }
    return -1;
}

/* ---- Entry points -------------------------------------------------------- */

static int evaluate(const char *text, const bs_vars *vars, const char *var,
                    struct poly *out, bs_expr_error *err)
{
    err->offset = 0;
    err->message[0] = '\0';
    out->c = NULL;
    out->n = 0;
    if (!text) {
        bs_expr_set_error(err, 0, "no expression");
        return -1;
    }
    struct node *pool;
    struct node *root = bs_expr_parse(text, &pool, err);
    if (!root)
        return -1;
    struct evaluator ev = {text, vars, var, err, NULL, 0};
    int rc = check_names(&ev, root);
    if (rc == 0)
        rc = eval(&ev, root, out);
    free(pool);
    return rc;
}

int bs_expr_check_names(const char *text, const struct node *nd, const bs_vars *vars,
                        const char *var, const char *const *signals, size_t n_signals,
                        bs_expr_error *err)
{
    struct evaluator ev = {text, vars, var, err, signals, n_signals};
    return check_names(&ev, nd);
}

int bs_expr_eval_node(const char *text, const struct node *nd, const bs_vars *vars,
                      double *out, bs_expr_error *err)
{
    struct evaluator ev = {text, vars, NULL, err, NULL, 0};
    struct poly value;
    if (eval(&ev, nd, &value) < 0)
        return -1;
    *out = value.c[0];                       /* no variable: always a constant */
    poly_free(&value);
    return 0;
}

int bs_expr_eval(const char *text, const bs_vars *vars, double *out, bs_expr_error *err)
{
    bs_expr_error scratch;
    struct poly value;
    if (evaluate(text, vars, NULL, &value, err ? err : &scratch) < 0)
        return -1;
    *out = value.c[0];                       /* no variable: always a constant */
    poly_free(&value);
    return 0;
}

int bs_expr_eval_poly(const char *text, const bs_vars *vars, const char *var,
                      double **coef, int *n, bs_expr_error *err)
{
    bs_expr_error scratch;
    struct poly value;
    *coef = NULL;
    *n = 0;
    if (evaluate(text, vars, var, &value, err ? err : &scratch) < 0)
        return -1;
    for (int i = 0, j = value.n - 1; i < j; i++, j--) {  /* highest power first */
        double t = value.c[i];
        value.c[i] = value.c[j];
        value.c[j] = t;
    }
    *coef = value.c;
    *n = value.n;
    return 0;
}
