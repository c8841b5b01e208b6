/*
 * expr_tree.h -- the parse tree shared by expr_parse.c and expr.c
 * (engine-private: nothing outside those two files includes it).
 *
 * expr_parse.c turns the text of an expression into a tree of struct node;
 * expr.c walks it.  All nodes of one parse sit in a single pool array, so
 * the tree is freed with one free() of that pool.  Every node records byte
 * offsets into the text, which is how an evaluation error still points at
 * its token.  The error record helpers live with the parser and are shared.
 */
#ifndef BS_EXPR_TREE_H
#define BS_EXPR_TREE_H

#include "base/expr.h"

/* The tree.  Sums and products keep their operands in a sibling list; each
   operand records the operator that joins it to the ones before. */
enum node_kind {
    NODE_NUMBER,   /* a literal */
    NODE_NAME,     /* a variable or constant */
    NODE_CALL,     /* name(args...) */
    NODE_NEGATE,   /* -child */
    NODE_POWER,    /* child ^ child->next */
    NODE_SUM,      /* terms joined by + and - */
    NODE_PRODUCT,  /* factors joined by * and / */
    NODE_INDEX,    /* name[child]: an element of a signal */
    NODE_COMPARE,  /* child <relation> child->next */
    NODE_NOT,      /* !child */
    NODE_AND,      /* operands joined by && */
    NODE_OR,       /* operands joined by || */
    NODE_CHOICE    /* child ? child->next : child->next->next */
};

/* The relation of a NODE_COMPARE. */
enum {
    BS_CMP_LT = '<',  /* <  */
    BS_CMP_LE = 'l',  /* <= */
    BS_CMP_GT = '>',  /* >  */
    BS_CMP_GE = 'g',  /* >= */
    BS_CMP_EQ = '=',  /* == */
    BS_CMP_NE = '!'   /* != */
};

struct node {
    enum node_kind kind;  /* what it is */
    int start;            /* offset of its first byte, an opening '(' included */
    int pos;              /* offset of its own token: the number, name, '-', '^',
                             '!', the comparison or the '?' */
    int length;           /* NODE_NAME, NODE_CALL, NODE_INDEX: bytes of the name
                             at pos */
    double number;        /* NODE_NUMBER: the value */
    int count;            /* NODE_CALL: number of arguments */
    char op;              /* in a sum or product: '+', '-', '*' or '/' before it */
    char relation;        /* NODE_COMPARE: its BS_CMP_* code */
    int op_pos;           /* offset of that operator */
    struct node *child;   /* first operand, argument, term or factor */
    struct node *next;    /* next sibling in the parent's list */
};

/* Parse the whole text (non-NULL): an expression and nothing after it.
   Returns the root, with *pool set to the node array that holds the whole
   tree; the caller frees *pool once done with the tree.  On failure returns
   NULL with *pool NULL and *err filled. */
struct node *bs_expr_parse(const char *text, struct node **pool, bs_expr_error *err);

/* Record an error unless one is already recorded: the first one wins, so
   a parser that trips over a token the lexer already rejected, or over a
   full node pool, need not know why. */
void bs_expr_set_error(bs_expr_error *err, int offset, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* How many bytes of a name or token of `length` bytes to quote in a message. */
int bs_expr_quoted_length(int length);

/* ---- Shared with the compiler (expr_compile.c) ---------------------------- */

/* What arguments a function accepts; checked before it is called. */
enum bs_expr_domain {
    DOMAIN_ANY,          /* every finite number */
    DOMAIN_NON_NEGATIVE, /* x >= 0 */
    DOMAIN_POSITIVE,     /* x > 0 */
    DOMAIN_UNIT,         /* -1 <= x <= 1 */
    DOMAIN_POWER         /* (base, exponent) as for '^' */
};

struct bs_expr_function {
    const char *name;               /* as written in an expression */
    int arity;                      /* argument count; -1: one or more */
    double (*one)(double);          /* unary functions */
    double (*two)(double, double);  /* binary ones, and the fold of min/max */
    enum bs_expr_domain domain;     /* checked on the first argument(s) */
};

/* The function of that name (`length` bytes), or NULL. */
const struct bs_expr_function *bs_expr_function(const char *name, int length);

/* Check every name of the tree at nd before anything is evaluated, so that
   a typo in a branch never taken is still an error: each name must be one
   of `signals` (names that stand for values known only later, which may
   take an index), the polynomial variable `var` (or NULL), a variable of
   vars or a constant; each call a known function with its number of
   arguments.  0, or -1 with *err filled (with the closest name). */
int bs_expr_check_names(const char *text, const struct node *nd, const bs_vars *vars,
                        const char *var, const char *const *signals, size_t n_signals,
                        bs_expr_error *err);

/* The number a subtree stands for (one that uses no signal), with the
   errors bs_expr_eval reports, at their offsets in text. */
int bs_expr_eval_node(const char *text, const struct node *nd, const bs_vars *vars,
                      double *out, bs_expr_error *err);

#endif
