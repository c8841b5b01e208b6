/*
 * expr_program.h -- expressions of signals, compiled once for the
 * per-step path (engine-private; blocks see the opaque bs_program and the
 * bs_program_* functions of block.h).
 *
 * An fcn block's expression names its inputs (u, or u1 .. uN; elements
 * u[k], u2[k], 1-based), the time t, and the model's parameters.  The
 * compiler (expr_compile.c) resolves every name once: a parameter becomes
 * a constant, and every subtree that uses no signal is folded to a number
 * with the parameter evaluator's own errors; what is left is a short
 * program for a stack machine (expr_program.c) that reads inputs by port
 * and element and allocates nothing.
 *
 * Switches.  Every non-smooth point of the expression -- abs, sign, min,
 * max, floor, ceil, a comparison, and a value used as a condition (of
 * c ? a : b, &&, ||, !: "x != 0") -- is a switch with a mode of its own and
 * zero-crossing functions: for abs(x) and sign(x) x; for max(a, b) and
 * min(a, b) a - b (more arguments fold left, one switch per pair); for a
 * comparison a - b; for floor(x) and ceil(x) two, x - lo (falling) and
 * x - hi (rising) around the whole numbers lo, hi the mode sits between.
 * Evaluated with its modes held, the expression is smooth between events:
 * max(0, x) in the mode "x below 0" is 0 even where the solver tries an x a
 * little above.  A switch inside noevent(...) is evaluated as written, with
 * no mode and no function.  A switch the present modes do not reach (in a
 * branch not taken) keeps its functions at 1: it cannot cross until an
 * event makes it reachable, and there the modes settle again.
 */
#ifndef BS_EXPR_PROGRAM_H
#define BS_EXPR_PROGRAM_H

#include "base/arena.h"
#include "base/expr.h"

/* A mode before anything set it: the switch is evaluated as written. */
#define BS_MODE_UNSET (-2147483647 - 1)
/* A floor or ceil beyond +-2^30: evaluated as written, no events. */
#define BS_MODE_LITERAL (BS_MODE_UNSET + 1)

enum bs_op {
    OP_PUSH,        /* push k                                              */
    OP_INPUT,       /* push input a, element b (-1: the element computed,
                       or 0 where the input is 1 wide)                     */
    OP_TIME,        /* push t                                              */
    OP_NEGATE,      /* x -> -x                                             */
    OP_ADD, OP_SUBTRACT, OP_MULTIPLY, OP_DIVIDE, OP_POWER,  /* a, b -> a op b */
    OP_CALL1,       /* x -> one(x)                                         */
    OP_CALL2,       /* a, b -> two(a, b)                                   */
    OP_COMPARE,     /* a, b -> a <relation> b as written (noevent)        */
    OP_NOT,         /* x -> x == 0                                         */
    OP_TRUTH,       /* x -> x != 0 as written (noevent)                    */
    OP_SWITCH,      /* switch a: x -> value, or a, b -> value (see above)  */
    OP_JUMP,        /* go to a                                             */
    OP_JUMP_FALSE,  /* pop; go to a if it was 0                            */
    OP_JUMP_TRUE    /* pop; go to a if it was not 0                        */
};

struct bs_instr {
    unsigned char op;          /* enum bs_op                                  */
    int a, b;                  /* operands, as the op says                    */
    union {
        double k;              /* OP_PUSH                                     */
        double (*one)(double); /* OP_CALL1                                    */
        double (*two)(double, double); /* OP_CALL2                            */
        char relation;         /* OP_COMPARE: BS_CMP_*                        */
    } u;
};

enum bs_switch_kind { SW_ABS, SW_SIGN, SW_MIN, SW_MAX, SW_FLOOR, SW_CEIL, SW_COMPARE };

struct bs_switch {
    unsigned char kind;        /* enum bs_switch_kind                         */
    char relation;             /* SW_COMPARE: BS_CMP_*                        */
    int zc;                    /* its first zero-crossing function            */
};

/* An input the program reads, for the width checks. */
struct bs_input_ref {
    int port;                  /* 0-based input                               */
    int element;               /* 0-based, or -1: elementwise                 */
    int offset;                /* where it is written in the text             */
};

struct bs_program {
    const struct bs_instr *code;
    int n_code;
    const struct bs_switch *switches;  /* one mode each, per element          */
    int n_switches;
    int n_zc;                  /* zero-crossing functions per element         */
    int stack;                 /* the deepest the stack gets                  */
    const struct bs_input_ref *refs;
    int n_refs;
    int param, item;           /* the text: item `item` of parameter `param`
                                  of the block that compiled it               */
};

/* Compile text as an expression of n_inputs inputs (1: u; more: u1 ..
   uN), t and vars (constants now), into the arena.  0, or -1 with *err at
   the offending byte. */
int bs_expr_compile(const char *text, const bs_vars *vars, int n_inputs, bs_arena *arena,
                    struct bs_program **out, bs_expr_error *err);

#endif
