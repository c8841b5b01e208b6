/*
 * expr_parse.c -- the lexer and parser of parameter expressions.
 *
 * How it works: a hand-written lexer and a recursive-descent parser (one
 * function per rule of the grammar in expr.h) turn the text into a small
 * tree (expr_tree.h), which expr.c evaluates.  Its nodes live in one array
 * sized by the length of the text -- every node owns at least one byte of
 * it -- so a parse makes a single allocation and the whole tree is freed at
 * once.  Sums, products, && and || are n-ary nodes ("a + b - c" is one
 * node with three terms), so the tree is only as deep as the nesting of
 * parentheses, signs, powers and choices (c ? a : b), which the parser
 * bounds; nothing recurses once per term.  Syntax is checked in full before anything is evaluated, and every
 * error carries the byte offset of the offending token.  Names are not
 * looked up here: a name is just a span of the text until expr.c resolves
 * it.  Numbers are read with strtod, so the C locale's '.' is assumed.
 */
#include "base/expr_tree.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    MAX_DEPTH = 200,    /* nesting of parentheses, signs and powers */
    MAX_QUOTED = 40     /* longest name or token quoted in a message */
};

/* ---- Error record -------------------------------------------------------- */

void bs_expr_set_error(bs_expr_error *err, int offset, const char *fmt, ...)
{
    if (err->message[0] != '\0')
        return;
    va_list ap;
    va_start(ap, fmt);
    err->offset = offset;
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
}

int bs_expr_quoted_length(int length)
{
    return length < MAX_QUOTED ? length : MAX_QUOTED;
}

/* ---- Lexer --------------------------------------------------------------- */

/* Token kinds: a one-character token is its own character. */
enum {
    TOKEN_END = 256, TOKEN_NUMBER, TOKEN_NAME, TOKEN_ERROR,
    TOKEN_LE, TOKEN_GE, TOKEN_EQ, TOKEN_NE, TOKEN_AND, TOKEN_OR  /* <= >= == != && || */
};

struct token {
    int kind;       /* TOKEN_* or one of + - * / ^ ( ) , < > ! ? : [ ] */
    int pos;        /* byte offset of its first character */
    int length;     /* bytes it spans */
    double number;  /* TOKEN_NUMBER: its value */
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
        bs_expr_set_error(p->err, t->pos, "out of memory");
        t->kind = TOKEN_ERROR;
        return;
    }
    memcpy(buffer, p->text + t->pos, (size_t)t->length);
    buffer[t->length] = '\0';
    t->number = strtod(buffer, NULL);
    if (buffer != small)
        free(buffer);
    if (isinf(t->number)) {
        bs_expr_set_error(p->err, t->pos, "number out of range '%.*s'",
                          bs_expr_quoted_length(t->length), p->text + t->pos);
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
            bs_expr_set_error(p->err, t->pos, "malformed number '%.*s'",
                              bs_expr_quoted_length(j - t->pos), s + t->pos);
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

/* The two-character operators: <= >= == != && ||, or 0. */
static int two_char_token(const char *s)
{
    static const struct { char text[3]; int kind; } ops[] = {
        {"<=", TOKEN_LE}, {">=", TOKEN_GE}, {"==", TOKEN_EQ},
        {"!=", TOKEN_NE}, {"&&", TOKEN_AND}, {"||", TOKEN_OR},
    };
    for (size_t k = 0; k < sizeof ops / sizeof ops[0]; k++)
        if (s[0] == ops[k].text[0] && s[1] == ops[k].text[1])
            return ops[k].kind;
    return 0;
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
    } else if (two_char_token(s + i) != 0) {
        t.kind = two_char_token(s + i);
        t.length = 2;
    } else if (strchr("+-*/^(),<>!?:[]", c)) {
        t.kind = c;
        t.length = 1;
    } else if (c == '=' || c == '&' || c == '|') {
        t.kind = TOKEN_ERROR;
        t.length = 1;
        bs_expr_set_error(p->err, i, "unexpected character '%c' (%s)", c,
                          c == '=' ? "'==' compares" : c == '&' ? "'&&' is and" : "'||' is or");
    } else {
        t.kind = TOKEN_ERROR;
        t.length = 1;
        if (c > ' ' && c < 127)
            bs_expr_set_error(p->err, i, "unexpected character '%c'", c);
        else
            bs_expr_set_error(p->err, i, "unexpected byte 0x%02x", (unsigned)(unsigned char)c);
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
        bs_expr_set_error(p->err, t->pos, "unexpected end of expression");
        return;
    case TOKEN_NUMBER:
    case TOKEN_NAME:
        bs_expr_set_error(p->err, t->pos, "unexpected '%.*s'%s", bs_expr_quoted_length(t->length),
                          p->text + t->pos, hint);
        return;
    default:                                 /* an operator or punctuation */
        bs_expr_set_error(p->err, t->pos, "unexpected '%.*s'%s", t->length, p->text + t->pos,
                          t->kind == '(' ? hint : "");
        return;
    }
}

/* ---- Parser -------------------------------------------------------------- */

static struct node *new_node(struct parser *p, enum node_kind kind, int start, int pos)
{
    if (p->used == p->capacity) {            /* cannot happen: one node per byte */
        bs_expr_set_error(p->err, pos, "expression is too complex");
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
            bs_expr_set_error(p->err, p->tok.pos, "expected ',' or ')'");
            return NULL;
        }
        advance(p);
    }
    advance(p);
    return call;
}

/* name '[' expr ']' -- the name token is already consumed. */
static struct node *parse_index(struct parser *p, const struct token *name)
{
    struct node *nd = new_node(p, NODE_INDEX, name->pos, name->pos);
    if (!nd)
        return NULL;
    nd->length = name->length;
    advance(p);                              /* '[' */
    if (!(nd->child = parse_expr(p)))
        return NULL;
    if (p->tok.kind != ']') {
        bs_expr_set_error(p->err, p->tok.pos, "expected ']'");
        return NULL;
    }
    advance(p);
    return nd;
}

/* atom := number | name | name '(' args ')' | name '[' expr ']' | '(' expr ')' */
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
        if (p->tok.kind == '[')
            return parse_index(p, &t);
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
            bs_expr_set_error(p->err, p->tok.pos, "expected ')'");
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

/* unary := '-' unary | '+' unary | '!' unary | power.  Every recursion of the parser
   passes through here, so this is where nesting is bounded. */
static struct node *parse_unary(struct parser *p)
{
    if (++p->depth > MAX_DEPTH) {
        bs_expr_set_error(p->err, p->tok.pos,
                          "expression is nested too deeply (more than %d levels)", MAX_DEPTH);
        return NULL;
    }
    struct node *nd;
    int pos = p->tok.pos;
    if (p->tok.kind == '-' || p->tok.kind == '+' || p->tok.kind == '!') {
        int kind = p->tok.kind;
        advance(p);
        struct node *operand = parse_unary(p);
        nd = operand;
        if (operand && kind != '+') {
            nd = new_node(p, kind == '-' ? NODE_NEGATE : NODE_NOT, pos, pos);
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

/* One operand, or an n-ary node of `kind` when `op1`/`op2` follow; each
   operand after the first records its operator (&& and || as '&', '|'). */
static struct node *parse_chain(struct parser *p, enum node_kind kind, int op1, int op2,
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
        int tok = p->tok.kind;
        char op = tok == TOKEN_AND ? '&' : tok == TOKEN_OR ? '|' : (char)tok;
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

/* sum := term (('+' | '-') term)* */
static struct node *parse_sum(struct parser *p)
{
    return parse_chain(p, NODE_SUM, '+', '-', parse_term);
}

/* The relation a comparison token stands for, or 0. */
static char relation_of(int kind)
{
    switch (kind) {
    case '<': return BS_CMP_LT;
    case TOKEN_LE: return BS_CMP_LE;
    case '>': return BS_CMP_GT;
    case TOKEN_GE: return BS_CMP_GE;
    case TOKEN_EQ: return BS_CMP_EQ;
    case TOKEN_NE: return BS_CMP_NE;
    default: return 0;
    }
}

/* compare := sum (('<' | '<=' | '>' | '>=' | '==' | '!=') sum)?  Comparisons
   do not chain: "a < b < c" is an error, not C's (a < b) < c. */
static struct node *parse_compare(struct parser *p)
{
    struct node *left = parse_sum(p);
    char relation = relation_of(p->tok.kind);
    if (!left || !relation)
        return left;
    int pos = p->tok.pos;
    advance(p);
    struct node *right = parse_sum(p);
    if (!right)
        return NULL;
    if (relation_of(p->tok.kind)) {
        bs_expr_set_error(p->err, p->tok.pos, "comparisons do not chain: write "
                          "a < b && b < c");
        return NULL;
    }
    struct node *nd = new_node(p, NODE_COMPARE, left->start, pos);
    if (!nd)
        return NULL;
    nd->relation = relation;
    nd->child = left;
    left->next = right;
    return nd;
}

/* and := compare ('&&' compare)* */
static struct node *parse_and(struct parser *p)
{
    return parse_chain(p, NODE_AND, TOKEN_AND, TOKEN_AND, parse_compare);
}

/* or := and ('||' and)* */
static struct node *parse_or(struct parser *p)
{
    return parse_chain(p, NODE_OR, TOKEN_OR, TOKEN_OR, parse_and);
}

/* expr := or ('?' expr ':' expr)? -- right-associative, so its nesting is
   bounded here as parse_unary bounds the rest. */
static struct node *parse_expr(struct parser *p)
{
    struct node *condition = parse_or(p);
    if (!condition || p->tok.kind != '?')
        return condition;
    int pos = p->tok.pos;
    if (++p->depth > MAX_DEPTH) {
        bs_expr_set_error(p->err, pos, "expression is nested too deeply (more than %d levels)",
                          MAX_DEPTH);
        return NULL;
    }
    advance(p);
    struct node *yes = parse_expr(p);
    if (!yes)
        return NULL;
    if (p->tok.kind != ':') {
        bs_expr_set_error(p->err, p->tok.pos, "expected ':' (a ? b : c)");
        return NULL;
    }
    advance(p);
    struct node *no = parse_expr(p);
    if (!no)
        return NULL;
    p->depth--;
    struct node *nd = new_node(p, NODE_CHOICE, condition->start, pos);
    if (!nd)
        return NULL;
    nd->child = condition;
    condition->next = yes;
    yes->next = no;
    return nd;
}

/* The whole text: an expression and nothing after it.  On success the
   caller frees *pool; on failure it is already freed. */
struct node *bs_expr_parse(const char *text, struct node **pool, bs_expr_error *err)
{
    struct parser parser;
    struct parser *p = &parser;
    *pool = NULL;
    memset(p, 0, sizeof *p);
    p->text = text;
    p->err = err;
    size_t length = strlen(text);
    if (length > INT_MAX / 2) {
        bs_expr_set_error(p->err, 0, "expression is too long");
        return NULL;
    }
    p->capacity = (int)length + 1;
    p->nodes = malloc((size_t)p->capacity * sizeof *p->nodes);
    if (!p->nodes) {
        bs_expr_set_error(p->err, 0, "out of memory");
        return NULL;
    }
    advance(p);
    struct node *root = NULL;
    if (p->tok.kind == TOKEN_END)
        bs_expr_set_error(p->err, p->tok.pos, "empty expression");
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
    *pool = p->nodes;
    return root;
}
