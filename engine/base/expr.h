/*
 * expr.h -- parameter expressions and polynomials in s.
 *
 * Grammar (precedence low to high, as in C):
 *   expr    := or ('?' expr ':' expr)?      right-associative
 *   or      := and ('||' and)*
 *   and     := compare ('&&' compare)*
 *   compare := sum (('<' | '<=' | '>' | '>=' | '==' | '!=') sum)?   no chains
 *   sum     := term (('+' | '-') term)*
 *   term    := unary (('*' | '/') unary)*
 *   unary   := '-' unary | '+' unary | '!' unary | power
 *   power   := atom ('^' unary)?             right-associative; -2^2 = -4
 *   atom    := number | name | name '(' expr (',' expr)* ')' | name '[' expr ']'
 *            | '(' expr ')'
 * Numbers: 12, 1.5, .5, 3e-4.  Names: [A-Za-z_][A-Za-z0-9_]*.
 * Constants pi and e; functions sqrt sin cos tan asin acos atan atan2 exp
 * log log10 abs floor ceil min max (any count >= 1) hypot pow sign noevent.
 * Comparisons, !, && and || give 1 or 0; a condition is true when it is
 * not 0; && and || short-circuit and c ? a : b evaluates only the branch
 * it takes (every name is checked first, in every branch).  An index
 * name[k] is only for signals (an fcn block's inputs, engine/base/
 * expr_program.h); noevent(x) is x here.
 *
 * The same parser evaluates over polynomials: with a variable name (say
 * "s") the name denotes the polynomial s, and + - * and ^ (non-negative
 * integer exponent) work on polynomials; division only by a constant;
 * functions only on constants.
 */
#ifndef BS_EXPR_H
#define BS_EXPR_H

#include <stddef.h>

/* A table of named numbers (the model's parameters). */
typedef struct bs_vars bs_vars;

bs_vars *bs_vars_new(void);
void bs_vars_free(bs_vars *v);                      /* NULL is fine */
int bs_vars_set(bs_vars *v, const char *name, double value); /* 0 or -1 (OOM) */
int bs_vars_get(const bs_vars *v, const char *name, double *value); /* 0 or -1 */
/* Same for a name of `length` bytes that need not be NUL-terminated. */
int bs_vars_getn(const bs_vars *v, const char *name, size_t length, double *value);
size_t bs_vars_count(const bs_vars *v);
const char *bs_vars_name(const bs_vars *v, size_t i);   /* insertion order */

/* What went wrong, and where: offset is a 0-based byte index into text. */
typedef struct {
    int offset;
    char message[256];
} bs_expr_error;

/* Evaluate text to a number.  Returns 0, or -1 with *err filled: syntax
   errors, unknown names (message suggests the closest known name, e.g.
   "unknown name 'k3' (did you mean 'k1'?)"), wrong argument counts,
   non-finite results ("division by zero", "sqrt of a negative number"...). */
int bs_expr_eval(const char *text, const bs_vars *vars, double *out,
                 bs_expr_error *err);

/* Evaluate text as a polynomial in `var`.  On success *coef is a malloc'd
   array of *n coefficients, highest power first, with leading zeros
   trimmed (the zero polynomial is n == 1, {0}).  Caller frees *coef. */
int bs_expr_eval_poly(const char *text, const bs_vars *vars, const char *var,
                      double **coef, int *n, bs_expr_error *err);

/* Edit-distance suggestion: the candidate closest to word, or NULL if none
   is close enough to be a plausible typo (distance <= max(1, len/3)+1;
   never for one-letter words). */
const char *bs_closest_name(const char *word, const char *const *candidates,
                            size_t n);

#endif
