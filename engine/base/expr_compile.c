/*
 * expr_compile.c -- an expression of signals -> a program (expr_program.h).
 *
 * How it works, in passes over the tree expr_parse.c makes:
 *   1. input names beyond the block's inputs (u3 of two), with a message
 *      that says how many there are; then every name and call checked as
 *      the parameter evaluator checks them (expr.c), the inputs and t
 *      counted as known, so unknown names get the same "did you mean";
 *   2. which nodes are constant (use no signal), bottom up, with the
 *      checks that need it: an index is a constant whole number >= 1, t
 *      takes none; a choice whose condition is constant is as constant as
 *      the branch it takes;
 *   3. emission: a constant subtree is evaluated once by the parameter
 *      evaluator (its errors, at their offsets, are the program's: a
 *      sqrt(-1) of parameters is a mistake in the model) and pushed; the
 *      rest becomes stack code, a switch for every non-smooth point
 *      outside noevent(...), jumps for c ? a : b, && and ||.
 * Temporary arrays grow with realloc; the program is copied into the
 * caller's arena at the end.  The tree is as deep as the parser allows,
 * so the passes may recurse.
 */
#include "base/expr_program.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/expr_tree.h"

enum { MAX_INPUT_NAMES = 1024 };   /* u1 .. u1024 */

struct compiler {
    const char *text;          /* the expression                             */
    struct node *pool;         /* its nodes (index = node - pool)            */
    const bs_vars *vars;       /* the parameters                             */
    int n_inputs;              /* 0: none; 1: u; more: u1 .. uN               */
    bs_expr_error *err;
    unsigned char *constant;   /* per node: uses no signal                   */
    struct bs_instr *code;     /* the program so far                         */
    int n_code, cap_code;
    struct bs_switch *switches;
    int n_switches, cap_switches;
    struct bs_input_ref *refs;
    int n_refs, cap_refs;
    int n_zc;                  /* zero-crossing functions so far             */
    int depth, max_depth;      /* the stack now, and at its deepest          */
    int failed;                /* out of memory                              */
};

/* ---- Names --------------------------------------------------------------- */

static int name_is(const char *s, int length, const char *name)
{
    return strlen(name) == (size_t)length && memcmp(s, name, (size_t)length) == 0;
}

/* Input port of a name (0-based), -1 if it is none; *number gets k of
   "u<k>" (0 for "u"; -1 if the name is not of that shape). */
static int input_port(const struct compiler *cc, const char *s, int length, long *number)
{
    *number = -1;
    if (length < 1 || s[0] != 'u')
        return -1;
    if (length == 1) {
        *number = 0;
        return cc->n_inputs == 1 ? 0 : -1;
    }
    long k = 0;
    for (int i = 1; i < length; i++) {
        if (s[i] < '0' || s[i] > '9' || i > 9)
            return -1;
        k = 10 * k + (s[i] - '0');
    }
    if (s[1] == '0')
        return -1;
    *number = k;
    return cc->n_inputs > 1 && k <= cc->n_inputs ? (int)k - 1 : -1;
}

static int is_time(const char *s, int length) { return name_is(s, length, "t"); }

static int is_parameter(const struct compiler *cc, const char *s, int length)
{
    double value;
    return bs_vars_getn(cc->vars, s, (size_t)length, &value) == 0;
}

/* Pass 1a: an input name the block does not have (u3 of two inputs, u of
   several, u1 of one), unless a parameter has that name. */
static int check_inputs(struct compiler *cc, const struct node *nd)
{
    if (nd->kind == NODE_NAME || nd->kind == NODE_INDEX) {
        const char *s = cc->text + nd->pos;
        long k;
        if (input_port(cc, s, nd->length, &k) < 0 && k >= 0 && !is_parameter(cc, s, nd->length)) {
            if (cc->n_inputs == 0)
                bs_expr_set_error(cc->err, nd->pos, "'%.*s': the block has no inputs "
                                  "(inputs: 1 gives it u)", nd->length, s);
            else if (cc->n_inputs == 1)
                bs_expr_set_error(cc->err, nd->pos, "'%.*s': the block has one input, u "
                                  "(inputs: N gives it u1 .. uN)", nd->length, s);
            else if (k == 0)
                bs_expr_set_error(cc->err, nd->pos, "'u': the block has %d inputs, u1 .. u%d",
                                  cc->n_inputs, cc->n_inputs);
            else
                bs_expr_set_error(cc->err, nd->pos, "'%.*s': the block has %d inputs, u1 .. u%d "
                                  "(inputs: %ld gives it a %.*s)", nd->length, s, cc->n_inputs,
                                  cc->n_inputs, k, nd->length, s);
            return -1;
        }
    }
    for (const struct node *child = nd->child; child; child = child->next)
        if (check_inputs(cc, child) < 0)
            return -1;
    return 0;
}

/* Pass 1b: every name, as the parameter evaluator checks them. */
static int check_names(struct compiler *cc, const struct node *root)
{
    int n = cc->n_inputs;
    char *buffer = malloc((size_t)n * 16 + 16);
    const char **names = malloc(((size_t)n + 1) * sizeof *names);
    int rc = -1;
    if (!buffer || !names) {
        bs_expr_set_error(cc->err, 0, "out of memory");
    } else {
        names[0] = "t";
        for (int i = 0; i < n; i++) {
            char *at = buffer + (size_t)i * 16;
            if (n == 1)
                snprintf(at, 16, "u");
            else
                snprintf(at, 16, "u%d", i + 1);
            names[i + 1] = at;
        }
        rc = bs_expr_check_names(cc->text, root, cc->vars, NULL, names, (size_t)n + 1, cc->err);
    }
    free(buffer);
    free(names);
    return rc;
}

/* ---- Pass 2: what is constant ---------------------------------------------- */

static unsigned char *constant_of(struct compiler *cc, const struct node *nd)
{
    return &cc->constant[nd - cc->pool];
}

/* The whole number an index stands for, into nd->number. */
static int read_index(struct compiler *cc, struct node *nd)
{
    const struct node *k = nd->child;
    if (!*constant_of(cc, k)) {
        bs_expr_set_error(cc->err, k->start, "an index must be a constant (a number or an "
                          "expression of parameters)");
        return -1;
    }
    double value;
    if (bs_expr_eval_node(cc->text, k, cc->vars, &value, cc->err) < 0)
        return -1;
    if (!(value >= 1 && value <= 1 << 24) || value != floor(value)) {
        bs_expr_set_error(cc->err, k->start, "an index must be a whole number from 1, not %g",
                          value);
        return -1;
    }
    nd->number = value;
    return 0;
}

static int classify(struct compiler *cc, struct node *nd)
{
    int all = 1;
    for (struct node *child = nd->child; child; child = child->next) {
        if (classify(cc, child) < 0)
            return -1;
        all &= *constant_of(cc, child);
    }
    const char *s = cc->text + nd->pos;
    long k;
    switch (nd->kind) {
    case NODE_NAME:
        all = !(is_time(s, nd->length) || input_port(cc, s, nd->length, &k) >= 0);
        break;
    case NODE_INDEX:
        if (is_time(s, nd->length)) {
            bs_expr_set_error(cc->err, nd->pos, "'t' is the time: it takes no index");
            return -1;
        }
        if (read_index(cc, nd) < 0)
            return -1;
        all = 0;
        break;
    case NODE_CHOICE:
        if (*constant_of(cc, nd->child)) {
            double c;
            if (bs_expr_eval_node(cc->text, nd->child, cc->vars, &c, cc->err) < 0)
                return -1;
            all = *constant_of(cc, c != 0 ? nd->child->next : nd->child->next->next);
        }
        break;
    default:
        break;
    }
    *constant_of(cc, nd) = (unsigned char)all;
    return 0;
}

/* ---- Pass 3: emission ------------------------------------------------------ */

static int grow(struct compiler *cc, void **array, int *cap, int n, size_t size)
{
    if (n < *cap)
        return 0;
    int more = *cap ? 2 * *cap : 16;
    void *bigger = realloc(*array, (size_t)more * size);
    if (!bigger) {
        cc->failed = 1;
        bs_expr_set_error(cc->err, 0, "out of memory");
        return -1;
    }
    *array = bigger;
    *cap = more;
    return 0;
}

/* Append an instruction that leaves the stack `effect` deeper; its index. */
static int emit_op(struct compiler *cc, int op, int a, int b, int effect)
{
    if (grow(cc, (void **)&cc->code, &cc->cap_code, cc->n_code, sizeof *cc->code) < 0)
        return -1;
    struct bs_instr *in = &cc->code[cc->n_code];
    memset(in, 0, sizeof *in);
    in->op = (unsigned char)op;
    in->a = a;
    in->b = b;
    cc->depth += effect;
    if (cc->depth > cc->max_depth)
        cc->max_depth = cc->depth;
    return cc->n_code++;
}

static int emit_push(struct compiler *cc, double k)
{
    int i = emit_op(cc, OP_PUSH, 0, 0, 1);
    if (i >= 0)
        cc->code[i].u.k = k;
    return i;
}

/* A switch of `kind` over the value(s) on the stack (`arguments` of them). */
static int emit_switch(struct compiler *cc, int kind, char relation, int arguments)
{
    if (grow(cc, (void **)&cc->switches, &cc->cap_switches, cc->n_switches,
             sizeof *cc->switches) < 0)
        return -1;
    struct bs_switch *sw = &cc->switches[cc->n_switches];
    sw->kind = (unsigned char)kind;
    sw->relation = relation;
    sw->zc = cc->n_zc;
    cc->n_zc += kind == SW_FLOOR || kind == SW_CEIL ? 2 : 1;
    return emit_op(cc, OP_SWITCH, cc->n_switches++, 0, 1 - arguments);
}

static int emit_input(struct compiler *cc, int port, int element, int offset)
{
    if (grow(cc, (void **)&cc->refs, &cc->cap_refs, cc->n_refs, sizeof *cc->refs) < 0)
        return -1;
    cc->refs[cc->n_refs++] = (struct bs_input_ref){port, element, offset};
    return emit_op(cc, OP_INPUT, port, element, 1);
}

static int emit(struct compiler *cc, const struct node *nd, int noevent);

/* Is the node's value already 0 or 1 (a comparison or logic)? */
static int is_boolean(const struct node *nd)
{
    return nd->kind == NODE_COMPARE || nd->kind == NODE_NOT || nd->kind == NODE_AND ||
           nd->kind == NODE_OR;
}

/* A value used as a condition: 1 or 0 on the stack.  A number that is not
   a comparison is "x != 0", a switch of its own unless in noevent. */
static int emit_condition(struct compiler *cc, const struct node *nd, int noevent)
{
    if (*constant_of(cc, nd) || is_boolean(nd)) {
        if (emit(cc, nd, noevent) < 0)
            return -1;
        return *constant_of(cc, nd) ? emit_op(cc, OP_TRUTH, 0, 0, 0) : 0;
    }
    if (emit(cc, nd, noevent) < 0)
        return -1;
    if (noevent)
        return emit_op(cc, OP_TRUTH, 0, 0, 0);
    if (emit_push(cc, 0) < 0)
        return -1;
    return emit_switch(cc, SW_COMPARE, BS_CMP_NE, 2);
}

static void patch(struct compiler *cc, int at)
{
    cc->code[at].a = cc->n_code;
}

/* c ? a : b, and the short-circuit && and ||. */
static int emit_branches(struct compiler *cc, const struct node *nd, int noevent)
{
    int depth = cc->depth, skip, done;
    if (nd->kind == NODE_CHOICE) {
        const struct node *c = nd->child;
        if (emit_condition(cc, c, noevent) < 0 ||
            (skip = emit_op(cc, OP_JUMP_FALSE, 0, 0, -1)) < 0 || emit(cc, c->next, noevent) < 0 ||
            (done = emit_op(cc, OP_JUMP, 0, 0, 0)) < 0)
            return -1;
        patch(cc, skip);
        cc->depth = depth;
        if (emit(cc, c->next->next, noevent) < 0)
            return -1;
        patch(cc, done);
        return 0;
    }
    /* a && b && c: each but the last jumps to "push 0" when false (|| to
       "push 1" when true); the pending jumps are a list through their
       targets until the label is known */
    int is_and = nd->kind == NODE_AND, pending = -1;
    for (const struct node *a = nd->child; a; a = a->next) {
        if (emit_condition(cc, a, noevent) < 0)
            return -1;
        if (!a->next)
            break;
        int j = emit_op(cc, is_and ? OP_JUMP_FALSE : OP_JUMP_TRUE, pending, 0, -1);
        if (j < 0)
            return -1;
        pending = j;
    }
    if ((done = emit_op(cc, OP_JUMP, 0, 0, 0)) < 0)
        return -1;
    while (pending >= 0) {
        int previous = cc->code[pending].a;
        patch(cc, pending);
        pending = previous;
    }
    cc->depth = depth;
    if (emit_push(cc, !is_and) < 0)
        return -1;
    patch(cc, done);
    return 0;
}

static int emit_call(struct compiler *cc, const struct node *nd, int noevent)
{
    const struct bs_expr_function *f = bs_expr_function(cc->text + nd->pos, nd->length);
    const char *name = f->name;
    if (strcmp(name, "noevent") == 0)
        return emit(cc, nd->child, 1);
    static const struct { const char *name; int kind; } kinds[] = {
        {"abs", SW_ABS}, {"sign", SW_SIGN}, {"floor", SW_FLOOR}, {"ceil", SW_CEIL},
        {"min", SW_MIN}, {"max", SW_MAX},
    };
    int kind = -1;
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (strcmp(name, kinds[i].name) == 0)
            kind = kinds[i].kind;
    if (emit(cc, nd->child, noevent) < 0)
        return -1;
    if (f->arity == 1) {
        if (kind >= 0 && !noevent)
            return emit_switch(cc, kind, 0, 1);
        int i = emit_op(cc, OP_CALL1, 0, 0, 0);
        if (i >= 0)
            cc->code[i].u.one = f->one;
        return i;
    }
    for (const struct node *arg = nd->child->next; arg; arg = arg->next) {
        if (emit(cc, arg, noevent) < 0)
            return -1;
        if (kind >= 0 && !noevent) {
            if (emit_switch(cc, kind, 0, 2) < 0)
                return -1;
            continue;
        }
        int i = emit_op(cc, OP_CALL2, 0, 0, -1);
        if (i < 0)
            return -1;
        cc->code[i].u.two = f->two;
    }
    return 0;
}

static int emit(struct compiler *cc, const struct node *nd, int noevent)
{
    if (*constant_of(cc, nd)) {
        double value;
        if (bs_expr_eval_node(cc->text, nd, cc->vars, &value, cc->err) < 0)
            return -1;
        return emit_push(cc, value);
    }
    const struct node *a = nd->child;
    const char *s = cc->text + nd->pos;
    long k;
    switch (nd->kind) {
    case NODE_NAME:
        if (is_time(s, nd->length))
            return emit_op(cc, OP_TIME, 0, 0, 1);
        return emit_input(cc, input_port(cc, s, nd->length, &k), -1, nd->pos);
    case NODE_INDEX:
        return emit_input(cc, input_port(cc, s, nd->length, &k), (int)nd->number - 1, nd->pos);
    case NODE_NEGATE:
        return emit(cc, a, noevent) < 0 ? -1 : emit_op(cc, OP_NEGATE, 0, 0, 0);
    case NODE_NOT:
        return emit_condition(cc, a, noevent) < 0 ? -1 : emit_op(cc, OP_NOT, 0, 0, 0);
    case NODE_POWER:
        if (emit(cc, a, noevent) < 0 || emit(cc, a->next, noevent) < 0)
            return -1;
        return emit_op(cc, OP_POWER, 0, 0, -1);
    case NODE_SUM:
    case NODE_PRODUCT:
        if (emit(cc, a, noevent) < 0)
            return -1;
        for (const struct node *b = a->next; b; b = b->next) {
            int op = b->op == '+' ? OP_ADD : b->op == '-' ? OP_SUBTRACT
                     : b->op == '*' ? OP_MULTIPLY : OP_DIVIDE;
            if (emit(cc, b, noevent) < 0 || emit_op(cc, op, 0, 0, -1) < 0)
                return -1;
        }
        return 0;
    case NODE_CALL:
        return emit_call(cc, nd, noevent);
    case NODE_COMPARE:
        if (emit(cc, a, noevent) < 0 || emit(cc, a->next, noevent) < 0)
            return -1;
        if (!noevent)
            return emit_switch(cc, SW_COMPARE, nd->relation, 2);
        int i = emit_op(cc, OP_COMPARE, 0, 0, -1);
        if (i >= 0)
            cc->code[i].u.relation = nd->relation;
        return i;
    case NODE_CHOICE:
        if (*constant_of(cc, a)) {           /* a constant condition: one branch */
            double c;
            if (bs_expr_eval_node(cc->text, a, cc->vars, &c, cc->err) < 0)
                return -1;
            return emit(cc, c != 0 ? a->next : a->next->next, noevent);
        }
        return emit_branches(cc, nd, noevent);
    case NODE_AND:
    case NODE_OR:
        return emit_branches(cc, nd, noevent);
    case NODE_NUMBER:                        /* constant: handled above */
        break;
    }
    return -1;
}

/* ---- The program --------------------------------------------------------- */

static void *copy(bs_arena *arena, const void *from, size_t n, size_t size)
{
    void *to = bs_arena_array(arena, n ? n : 1, size);
    if (to && n)
        memcpy(to, from, n * size);
    return to;
}

int bs_expr_compile(const char *text, const bs_vars *vars, int n_inputs, bs_arena *arena,
                    struct bs_program **out, bs_expr_error *err)
{
    err->offset = 0;
    err->message[0] = '\0';
    *out = NULL;
    if (n_inputs < 0 || n_inputs > MAX_INPUT_NAMES) {
        bs_expr_set_error(err, 0, "%d inputs: from 0 to %d", n_inputs, MAX_INPUT_NAMES);
        return -1;
    }
    struct compiler cc = {.text = text, .vars = vars, .n_inputs = n_inputs, .err = err};
    struct node *root = bs_expr_parse(text, &cc.pool, err);
    if (!root)
        return -1;
    size_t n_nodes = strlen(text) + 1;
    cc.constant = calloc(n_nodes, 1);
    int rc = cc.constant ? 0 : -1;
    if (rc)
        bs_expr_set_error(err, 0, "out of memory");
    if (rc == 0)
        rc = check_inputs(&cc, root);
    if (rc == 0)
        rc = check_names(&cc, root);
    if (rc == 0)
        rc = classify(&cc, root);
    if (rc == 0)
        rc = emit(&cc, root, 0) < 0 ? -1 : 0;
    struct bs_program *p = NULL;
    if (rc == 0) {
        p = bs_arena_alloc(arena, sizeof *p);
        struct bs_instr *code = p ? copy(arena, cc.code, (size_t)cc.n_code, sizeof *cc.code)
                                  : NULL;
        struct bs_switch *sw = p ? copy(arena, cc.switches, (size_t)cc.n_switches,
                                        sizeof *cc.switches) : NULL;
        struct bs_input_ref *refs = p ? copy(arena, cc.refs, (size_t)cc.n_refs,
                                             sizeof *cc.refs) : NULL;
        if (!p || !code || !sw || !refs) {
            bs_expr_set_error(err, 0, "out of memory");
            rc = -1;
        } else {
            *p = (struct bs_program){code, cc.n_code, sw, cc.n_switches, cc.n_zc,
                                     cc.max_depth, refs, cc.n_refs, 0, 0};
            *out = p;
        }
    }
    free(cc.constant);
    free(cc.code);
    free(cc.switches);
    free(cc.refs);
    free(cc.pool);
    return rc;
}
