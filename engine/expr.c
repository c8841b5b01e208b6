/*
 * expr.c -- parameter expressions and polynomials in s.
 *
 * How it works: a hand-written lexer and a recursive-descent parser (one
 * function per rule of the grammar in expr.h) turn the text into a small
 * tree.  Its nodes live in one array sized by the length of the text --
 * every node owns at least one byte of it -- so a parse makes a single
 * allocation and the whole tree is freed at once.  Sums and products are
 * n-ary nodes ("a + b - c" is one node with three terms), so the tree is
 * only as deep as the nesting of parentheses, signs and powers, which the
 * parser bounds; nothing recurses once per term.  Syntax is checked in
 * full before anything is evaluated.
 *
 * One evaluator then walks the tree over polynomials: dense coefficient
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
 * Numbers are read with strtod, so the C locale's '.' is assumed.
 */
#include "expr.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))

enum {
    MAX_DEPTH = 200,    /* nesting of parentheses, signs and powers */
    MAX_EXPONENT = 64,  /* largest power of a non-constant polynomial */
    MAX_DEGREE = 256,   /* largest degree of any intermediate polynomial */
    MAX_QUOTED = 40     /* longest name or token quoted in a message */
};

/* ---- Error record -------------------------------------------------------- */

/* Record an error unless one is already recorded: the first one wins, so
   a parser that trips over a token the lexer already rejected, or over a
   full node pool, need not know why. */
static void set_error(bs_expr_error *err, int offset, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void set_error(bs_expr_error *err, int offset, const char *fmt, ...)
{
    if (err->message[0] != '\0')
        return;
    va_list ap;
    va_start(ap, fmt);
    err->offset = offset;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
}

/* Does the name of `length` bytes at `text` spell `name`? */
static int name_is(const char *text, int length, const char *name)
{
    return strlen(name) == (size_t)length && memcmp(text, name, (size_t)length) == 0;
}

static int quoted_length(int length)
{
    return length < MAX_QUOTED ? length : MAX_QUOTED;
}

/* ---- Constants and functions (data) -------------------------------------- */

static const struct constant {
    const char *name;   /* as written in an expression */
    double value;       /* its value */
} constants[] = {
    {"pi", 3.14159265358979323846},
    {"e", 2.71828182845904523536},
};

/* What arguments a function accepts; checked before it is called. */
enum domain {
    DOMAIN_ANY,          /* every finite number */
    DOMAIN_NON_NEGATIVE, /* x >= 0 */
    DOMAIN_POSITIVE,     /* x > 0 */
    DOMAIN_UNIT,         /* -1 <= x <= 1 */
    DOMAIN_POWER         /* (base, exponent) as for '^' */
};

static const struct function {
    const char *name;               /* as written in an expression */
    int arity;                      /* argument count; -1: one or more */
    double (*one)(double);          /* unary functions */
    double (*two)(double, double);  /* binary ones, and the fold of min/max */
    enum domain domain;             /* checked on the first argument(s) */
} functions[] = {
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
};

static const struct function *find_function(const char *name, int length)
{
    for (size_t i = 0; i < COUNT_OF(functions); i++)
        if (name_is(name, length, functions[i].name))
            return &functions[i];
    return NULL;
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
static int check_domain(bs_expr_error *err, int pos, const struct function *f, const double *args)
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
            set_error(err, pos, "%s: %s", f->name, why);
        return why ? -1 : 0;
    }
    if (why)
        set_error(err, pos, "%s %s", f->name, why);
    return why ? -1 : 0;
}

/* ---- Lexer --------------------------------------------------------------- */

/* Token kinds: a punctuation token is its own character. */
enum { TOKEN_END = 256, TOKEN_NUMBER, TOKEN_NAME, TOKEN_ERROR };

struct token {
    int kind;       /* TOKEN_* or one of + - * / ^ ( ) , */
    int pos;        /* byte offset of its first character */
    int length;     /* bytes it spans */
    double number;  /* TOKEN_NUMBER: its value */
};

/* The tree.  Sums and products keep their operands in a sibling list; each
   operand records the operator that joins it to the ones before. */
enum node_kind {
    NODE_NUMBER,   /* a literal */
    NODE_NAME,     /* a variable or constant */
    NODE_CALL,     /* name(args...) */
    NODE_NEGATE,   /* -child */
    NODE_POWER,    /* child ^ child->next */
    NODE_SUM,      /* terms joined by + and - */
    NODE_PRODUCT   /* factors joined by * and / */
};

struct node {
    enum node_kind kind;  /* what it is */
    int start;            /* offset of its first byte, an opening '(' included */
    int pos;              /* offset of its own token: the number, name, '-' or '^' */
    int length;           /* NODE_NAME, NODE_CALL: bytes of the name at pos */
    double number;        /* NODE_NUMBER: the value */
    int count;            /* NODE_CALL: number of arguments */
    char op;              /* in a sum or product: '+', '-', '*' or '/' before it */
    int op_pos;           /* offset of that operator */
    struct node *child;   /* first operand, argument, term or factor */
    struct node *next;    /* next sibling in the parent's list */
};

struct parser {
    const char *text;     /* the expression */
    int cursor;           /* offset where the next token starts */
    struct token tok;     /* the current token */
    struct node *nodes;   /* the pool */
    int used;             /* nodes handed out */
    int capacity;         /* nodes in the pool */
    int depth;            /* current nesting, bounded by MAX_DEPTH */
    bs_expr_error *err;   /* where errors go */
};

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_name_start(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
static int is_name_char(char c) { return is_name_start(c) || is_digit(c); }

/* strtod on a span that is known to be a well-formed decimal number
   (copied out so that strtod cannot read past it, e.g. "0x10"). */
static void read_number(struct parser *p, struct token *t)
{
    char small[64];
    char *buffer = t->length < (int)sizeof small ? small : malloc((size_t)t->length + 1);
    if (!buffer) {
        set_error(p->err, t->pos, "out of memory");
        t->kind = TOKEN_ERROR;
        return;
    }
    memcpy(buffer, p->text + t->pos, (size_t)t->length);
    buffer[t->length] = '\0';
    t->number = strtod(buffer, NULL);
    if (buffer != small)
        free(buffer);
    if (isinf(t->number)) {
        set_error(p->err, t->pos, "number out of range '%.*s'", quoted_length(t->length), p->text + t->pos);
        t->kind = TOKEN_ERROR;
    }
}

/* number := digits ['.' digits] [('e'|'E') ['+'|'-'] digits], or '.' digits */
static void lex_number(struct parser *p, struct token *t)
{
    const char *s = p->text;
    int i = t->pos;
    while (is_digit(s[i]))
        i++;
    if (s[i] == '.') {
        i++;
        while (is_digit(s[i]))
            i++;
    }
    if (s[i] == 'e' || s[i] == 'E') {
        int j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (!is_digit(s[j])) {
            t->kind = TOKEN_ERROR;
            t->length = j - t->pos;
            set_error(p->err, t->pos, "malformed number '%.*s'", quoted_length(j - t->pos), s + t->pos);
            return;
        }
        i = j;
        while (is_digit(s[i]))
            i++;
    }
    t->kind = TOKEN_NUMBER;
    t->length = i - t->pos;
    read_number(p, t);
}

static void advance(struct parser *p)
{
    const char *s = p->text;
    int i = p->cursor;
    while (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')
        i++;
    struct token t = {TOKEN_END, i, 0, 0.0};
    char c = s[i];
    if (c == '\0') {
        t.kind = TOKEN_END;
    } else if (is_digit(c) || (c == '.' && is_digit(s[i + 1]))) {
        lex_number(p, &t);
    } else if (is_name_start(c)) {
        while (is_name_char(s[i + t.length]))
            t.length++;
        t.kind = TOKEN_NAME;
    } else if (strchr("+-*/^(),", c)) {
        t.kind = c;
        t.length = 1;
    } else {
        t.kind = TOKEN_ERROR;
        t.length = 1;
        if (c > ' ' && c < 127)
            set_error(p->err, i, "unexpected character '%c'", c);
        else
            set_error(p->err, i, "unexpected byte 0x%02x", (unsigned)(unsigned char)c);
    }
    p->cursor = i + t.length;
    p->tok = t;
}

/* Report the current token as out of place (a TOKEN_ERROR is already
   reported).  `after` says a complete expression precedes it, where a
   number, name or '(' means a missing operator. */
static void unexpected(struct parser *p, int after)
{
    const struct token *t = &p->tok;
    const char *hint = after ? " (missing operator?)" : "";
    switch (t->kind) {
    case TOKEN_END:
        set_error(p->err, t->pos, "unexpected end of expression");
        return;
    case TOKEN_NUMBER:
    case TOKEN_NAME:
        set_error(p->err, t->pos, "unexpected '%.*s'%s", quoted_length(t->length), p->text + t->pos, hint);
        return;
    default:
        set_error(p->err, t->pos, "unexpected '%c'%s", (char)t->kind, t->kind == '(' ? hint : "");
        return;
    }
}

/* ---- Parser -------------------------------------------------------------- */

static struct node *new_node(struct parser *p, enum node_kind kind, int start, int pos)
{
    if (p->used == p->capacity) {            /* cannot happen: one node per byte */
        set_error(p->err, pos, "expression is too complex");
        return NULL;
    }
    struct node *nd = &p->nodes[p->used++];
    memset(nd, 0, sizeof *nd);
    nd->kind = kind;
    nd->start = start;
    nd->pos = pos;
    return nd;
}

static struct node *parse_expr(struct parser *p);
static struct node *parse_unary(struct parser *p);

/* name '(' [expr (',' expr)*] ')' -- the name token is already consumed.
   An empty list is accepted here so that "sqrt()" gets the arity message. */
static struct node *parse_call(struct parser *p, const struct token *name)
{
    struct node *call = new_node(p, NODE_CALL, name->pos, name->pos);
    if (!call)
        return NULL;
    call->length = name->length;
    advance(p);                              /* '(' */
    if (p->tok.kind == ')') {
        advance(p);
        return call;
    }
    struct node **link = &call->child;
    for (;;) {
        struct node *arg = parse_expr(p);
        if (!arg)
            return NULL;
        *link = arg;
        link = &arg->next;
        call->count++;
        if (p->tok.kind == ')')
            break;
        if (p->tok.kind != ',') {
            set_error(p->err, p->tok.pos, "expected ',' or ')'");
            return NULL;
        }
        advance(p);
    }
    advance(p);
    return call;
}

/* atom := number | name | name '(' args ')' | '(' expr ')' */
static struct node *parse_atom(struct parser *p)
{
    struct token t = p->tok;
    if (t.kind == TOKEN_NUMBER) {
        struct node *nd = new_node(p, NODE_NUMBER, t.pos, t.pos);
        if (nd)
            nd->number = t.number;
        advance(p);
        return nd;
    }
    if (t.kind == TOKEN_NAME) {
        advance(p);
        if (p->tok.kind == '(')
            return parse_call(p, &t);
        struct node *nd = new_node(p, NODE_NAME, t.pos, t.pos);
        if (nd)
            nd->length = t.length;
        return nd;
    }
    if (t.kind == '(') {
        advance(p);
        struct node *inner = parse_expr(p);
        if (!inner)
            return NULL;
        if (p->tok.kind != ')') {
            set_error(p->err, p->tok.pos, "expected ')'");
            return NULL;
        }
        advance(p);
        inner->start = t.pos;
        return inner;
    }
    unexpected(p, 0);
    return NULL;
}

/* power := atom ('^' unary)? -- through unary, so right-associative */
static struct node *parse_power(struct parser *p)
{
    struct node *base = parse_atom(p);
    if (!base || p->tok.kind != '^')
        return base;
    int pos = p->tok.pos;
    advance(p);
    struct node *exponent = parse_unary(p);
    if (!exponent)
        return NULL;
    struct node *nd = new_node(p, NODE_POWER, base->start, pos);
    if (!nd)
        return NULL;
    nd->child = base;
    base->next = exponent;
    return nd;
}

/* unary := '-' unary | '+' unary | power.  Every recursion of the parser
   passes through here, so this is where nesting is bounded. */
static struct node *parse_unary(struct parser *p)
{
    if (++p->depth > MAX_DEPTH) {
        set_error(p->err, p->tok.pos, "expression is nested too deeply (more than %d levels)",
                  MAX_DEPTH);
        return NULL;
    }
    struct node *nd;
    int pos = p->tok.pos;
    if (p->tok.kind == '-' || p->tok.kind == '+') {
        int negate = p->tok.kind == '-';
        advance(p);
        struct node *operand = parse_unary(p);
        nd = operand;
        if (operand && negate) {
            nd = new_node(p, NODE_NEGATE, pos, pos);
            if (nd)
                nd->child = operand;
        } else if (operand) {
            operand->start = pos;
        }
    } else {
        nd = parse_power(p);
    }
    p->depth--;
    return nd;
}

/* One operand, or an n-ary node of `kind` when `op1`/`op2` follow. */
static struct node *parse_chain(struct parser *p, enum node_kind kind, char op1, char op2,
                                struct node *(*operand)(struct parser *))
{
    struct node *first = operand(p);
    if (!first || (p->tok.kind != op1 && p->tok.kind != op2))
        return first;
    struct node *chain = new_node(p, kind, first->start, p->tok.pos);
    if (!chain)
        return NULL;
    first->op = kind == NODE_PRODUCT ? '*' : '+';
    chain->child = first;
    struct node *last = first;
    while (p->tok.kind == op1 || p->tok.kind == op2) {
        char op = (char)p->tok.kind;
        int op_pos = p->tok.pos;
        advance(p);
        struct node *next = operand(p);
        if (!next)
            return NULL;
        next->op = op;
        next->op_pos = op_pos;
        last->next = next;
        last = next;
    }
    return chain;
}

/* term := unary (('*' | '/') unary)* */
static struct node *parse_term(struct parser *p)
{
    return parse_chain(p, NODE_PRODUCT, '*', '/', parse_unary);
}

/* expr := term (('+' | '-') term)* */
static struct node *parse_expr(struct parser *p)
{
    return parse_chain(p, NODE_SUM, '+', '-', parse_term);
}

/* The whole text: an expression and nothing after it.  On success the
   caller frees p->nodes; on failure it is already freed. */
static struct node *parse(struct parser *p, const char *text, bs_expr_error *err)
{
    memset(p, 0, sizeof *p);
    p->text = text;
    p->err = err;
    size_t length = strlen(text);
    if (length > INT_MAX / 2) {
        set_error(p->err, 0, "expression is too long");
        return NULL;
    }
    p->capacity = (int)length + 1;
    p->nodes = malloc((size_t)p->capacity * sizeof *p->nodes);
    if (!p->nodes) {
        set_error(p->err, 0, "out of memory");
        return NULL;
    }
    advance(p);
    struct node *root = NULL;
    if (p->tok.kind == TOKEN_END)
        set_error(p->err, p->tok.pos, "empty expression");
    else
        root = parse_expr(p);
    if (root && p->tok.kind != TOKEN_END) {
        unexpected(p, 1);
        root = NULL;
    }
    if (!root) {
        free(p->nodes);
        p->nodes = NULL;
    }
    return root;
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
        set_error(ev->err, pos, "out of memory");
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
            set_error(ev->err, pos, "result is not finite");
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
            set_error(ev->err, pos, "out of memory");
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
        set_error(ev->err, pos, "polynomial degree %d exceeds the limit of %d", degree, MAX_DEGREE);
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
        set_error(ev->err, nd->start, "cannot %sa polynomial in %s%s", before, ev->var, after);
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
        set_error(ev->err, nd->pos, "unknown %s '%.*s' (did you mean '%s'?)", kind,
                  quoted_length(nd->length), name, guess);
    else
        set_error(ev->err, nd->pos, "unknown %s '%.*s'", kind, quoted_length(nd->length), name);
    return -1;
}

static int unknown_name(struct evaluator *ev, const struct node *nd)
{
    size_t nvars = bs_vars_count(ev->vars), n = 0;
    const char **candidates = malloc((nvars + 1 + COUNT_OF(constants)) * sizeof *candidates);
    if (candidates) {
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
        set_error(ev->err, nd->pos, "'%.*s' is a function: write %.*s(...)",
                  nd->length, name, nd->length, name);
        return -1;
    }
    return unknown_name(ev, nd);
}

static int check_arity(struct evaluator *ev, const struct function *f, const struct node *nd)
{
    if (f->arity < 0 && nd->count < 1) {
        set_error(ev->err, nd->pos, "%s takes at least 1 argument, got %d", f->name, nd->count);
        return -1;
    }
    if (f->arity >= 0 && nd->count != f->arity) {
        set_error(ev->err, nd->pos, "%s takes %d argument%s, got %d", f->name, f->arity,
                  f->arity == 1 ? "" : "s", nd->count);
        return -1;
    }
    return 0;
}

static int eval_call(struct evaluator *ev, const struct node *nd, struct poly *out)
{
    const char *name = ev->text + nd->pos;
    const struct function *f = find_function(name, nd->length);
    if (!f) {
        if ((ev->var && name_is(name, nd->length, ev->var))
            || bs_vars_getn(ev->vars, name, (size_t)nd->length, &(double){0}) == 0
            || find_constant(name, nd->length)) {
            set_error(ev->err, nd->pos, "'%.*s' is not a function", quoted_length(nd->length),
                      name);
            return -1;
        }
        const char *names[COUNT_OF(functions)];
        for (size_t i = 0; i < COUNT_OF(functions); i++)
            names[i] = functions[i].name;
        return unknown(ev, nd, "function", names, COUNT_OF(functions));
    }
    if (check_arity(ev, f, nd) < 0)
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
            set_error(ev->err, nd->pos, "%s", why);
            return -1;
        }
        out->c[0] = pow(out->c[0], exponent);
        return poly_settle(ev, out, nd->pos);
    }
    if (exponent != floor(exponent) || exponent < 0 || exponent > MAX_EXPONENT) {
        poly_free(out);
        set_error(ev->err, exponent_node->start,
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
            set_error(ev->err, operand->start, "cannot divide by a polynomial in %s", ev->var);
            return -1;
        }
        if (b->c[0] == 0) {
            set_error(ev->err, operand->start, "division by zero");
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
        set_error(err, 0, "no expression");
        return -1;
    }
    struct parser p;
    struct node *root = parse(&p, text, err);
    if (!root)
        return -1;
    struct evaluator ev = {text, vars, var, err};
    int rc = eval(&ev, root, out);
    free(p.nodes);
    return rc;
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
