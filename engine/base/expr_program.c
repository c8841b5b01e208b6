/*
 * expr_program.c -- running a compiled expression (expr_program.h): the
 * per-step half, behind the bs_program_* functions of block.h.
 *
 * How it works: one loop over the instructions with a stack the caller
 * owns (bs_program_stack doubles), no allocation, no name.  A switch
 * reads its argument(s) off the stack and pushes its value in its mode:
 *
 *   switch      mode                 value in the mode      functions
 *   abs(x)      +1 / -1              mode * x               x
 *   sign(x)     +1 / -1 / 0          mode                   x
 *   max(a, b)   0: a, 1: b           a or b                 a - b
 *   min(a, b)   0: a, 1: b           a or b                 a - b
 *   a < b ...   1 true, 0 false      mode                   a - b
 *   floor(x)    L, x in [L, L+1]     L                      x - L, x - (L+1)
 *   ceil(x)     L, x in [L-1, L]     L                      x - (L-1), x - L
 *
 * Settling (bs_program_set_mode) decides each mode from the signs it
 * sees, in program order, so that a switch in a branch follows the mode
 * of the condition just decided; a tie (a function exactly 0) keeps the
 * mode, as block.h asks: the crossing's direction decides those.  == and
 * != are the exception: they are decided as written (equality holds on no
 * interval of a continuous signal, but does on a held one).  A mode not
 * yet set (BS_MODE_UNSET) is evaluated and decided as written, ties
 * included: u <= 0 with u = 0 starts true.  At a located crossing
 * (bs_program_crossing) the direction alone sets the mode.
 */
#include "base/expr_program.h"

#include <math.h>
#include <string.h>

#include "base/expr_tree.h"
#include "blocksim/block.h"

#define FLOOR_LIMIT 1073741824.0   /* 2^30: a floor or ceil past it is literal */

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

static int is_two(int kind) { return kind == SW_MIN || kind == SW_MAX || kind == SW_COMPARE; }

/* The whole number a floor or ceil of x gives, as a mode. */
static int level_of(int kind, double x)
{
    double level = kind == SW_FLOOR ? floor(x) : ceil(x);
    return fabs(level) < FLOOR_LIMIT ? (int)level : BS_MODE_LITERAL;
}

/* The mode the arguments say, m the present one (ties keep it). */
static int decide(const struct bs_switch *sw, double a, double b, int m)
{
    int unset = m == BS_MODE_UNSET;
    double g = a - b;
    switch (sw->kind) {
    case SW_ABS:
    case SW_SIGN:
        return a > 0 ? 1 : a < 0 ? -1 : !unset ? m : sw->kind == SW_ABS;
    case SW_MAX:
        return g > 0 ? 0 : g < 0 ? 1 : !unset ? m : 0;
    case SW_MIN:
        return g < 0 ? 0 : g > 0 ? 1 : !unset ? m : 0;
    case SW_COMPARE:
        switch (sw->relation) {
        case BS_CMP_LT:
        case BS_CMP_LE:
            return g < 0 ? 1 : g > 0 ? 0 : !unset ? m : sw->relation == BS_CMP_LE;
        case BS_CMP_GT:
        case BS_CMP_GE:
            return g > 0 ? 1 : g < 0 ? 0 : !unset ? m : sw->relation == BS_CMP_GE;
        default:                             /* == and != as written */
            return (int)compare(sw->relation, a, b);
        }
    default: {                               /* floor, ceil */
        if (!unset && m != BS_MODE_LITERAL) {
            double lo = sw->kind == SW_FLOOR ? m : m - 1.0;
            if (a >= lo && a <= lo + 1)
                return m;
        }
        return level_of(sw->kind, a);
    }
    }
}

/* The switch's value in mode m. */
static double value_in(const struct bs_switch *sw, double a, double b, int m)
{
    if (m == BS_MODE_UNSET) {                /* as written */
        switch (sw->kind) {
        case SW_ABS: return fabs(a);
        case SW_SIGN: return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0;
        case SW_MAX: return fmax(a, b);
        case SW_MIN: return fmin(a, b);
        case SW_COMPARE: return compare(sw->relation, a, b);
        case SW_FLOOR: return floor(a);
        default: return ceil(a);
        }
    }
    switch (sw->kind) {
    case SW_ABS: return m * a;
    case SW_SIGN:
    case SW_COMPARE: return m;
    case SW_MAX:
    case SW_MIN: return m == 0 ? a : b;
    default:
        return m != BS_MODE_LITERAL ? (double)m : sw->kind == SW_FLOOR ? floor(a) : ceil(a);
    }
}

static void functions(const struct bs_switch *sw, double a, double b, int m, double *zc)
{
    if (sw->kind == SW_FLOOR || sw->kind == SW_CEIL) {
        int known = m != BS_MODE_UNSET && m != BS_MODE_LITERAL;
        double lo = sw->kind == SW_FLOOR ? m : m - 1.0;
        zc[sw->zc] = known ? a - lo : 1.0;
        zc[sw->zc + 1] = known ? a - (lo + 1) : 1.0;
    } else {
        zc[sw->zc] = is_two(sw->kind) ? a - b : a;
    }
}

/* One evaluation of element e.  set: NULL, or the modes to settle (the
   same array as mode), *changed set when one changes; zc: NULL, or the
   functions, every one not reached left at 1. */
static double run(const struct bs_program *p, const bs_ctx *c, int e, const int *mode,
                  int *set, double *zc, double *stack, int *changed)
{
    double *top = stack;
    if (zc)
        for (int i = 0; i < p->n_zc; i++)
            zc[i] = 1.0;
    for (int pc = 0; pc < p->n_code; pc++) {
        const struct bs_instr *in = &p->code[pc];
        switch ((enum bs_op)in->op) {
        case OP_PUSH: *top++ = in->u.k; break;
        case OP_INPUT:
            *top++ = c->u[in->a][in->b >= 0 ? in->b : c->uw[in->a] == 1 ? 0 : e];
            break;
        case OP_TIME: *top++ = c->t; break;
        case OP_NEGATE: top[-1] = -top[-1]; break;
        case OP_ADD: top--; top[-1] += top[0]; break;
        case OP_SUBTRACT: top--; top[-1] -= top[0]; break;
        case OP_MULTIPLY: top--; top[-1] *= top[0]; break;
        case OP_DIVIDE: top--; top[-1] /= top[0]; break;
        case OP_POWER: top--; top[-1] = pow(top[-1], top[0]); break;
        case OP_CALL1: top[-1] = in->u.one(top[-1]); break;
        case OP_CALL2: top--; top[-1] = in->u.two(top[-1], top[0]); break;
        case OP_COMPARE: top--; top[-1] = compare(in->u.relation, top[-1], top[0]); break;
        case OP_NOT: top[-1] = top[-1] == 0; break;
        case OP_TRUTH: top[-1] = top[-1] != 0; break;
        case OP_SWITCH: {
            const struct bs_switch *sw = &p->switches[in->a];
            double b = is_two(sw->kind) ? *--top : 0, a = top[-1];
            int m = mode[in->a];
            if (set) {
                int now = decide(sw, a, b, m);
                if (now != m) {
                    set[in->a] = m = now;
                    *changed = 1;
                }
            }
            top[-1] = value_in(sw, a, b, m);
            if (zc)
                functions(sw, a, b, m, zc);
            break;
        }
        case OP_JUMP: pc = in->a - 1; break;
        case OP_JUMP_FALSE: top--; if (top[0] == 0) pc = in->a - 1; break;
        case OP_JUMP_TRUE: top--; if (top[0] != 0) pc = in->a - 1; break;
        }
    }
    return stack[0];
}

/* ---- The block API (block.h) ------------------------------------------- */

int bs_program_modes(const bs_program *p) { return p->n_switches; }
int bs_program_zero_crossings(const bs_program *p) { return p->n_zc; }
int bs_program_stack(const bs_program *p) { return p->stack; }

int bs_program_width(const bs_program *p, const bs_ctx *c)
{
    int width = 1;
    for (int r = 0; r < p->n_refs; r++)
        if (p->refs[r].element < 0 && c->uw[p->refs[r].port] > 1)
            width = c->uw[p->refs[r].port];
    return width;
}

int bs_program_zero_crossing_direction(const bs_program *p, int i)
{
    for (int k = 0; k < p->n_switches; k++) {
        const struct bs_switch *sw = &p->switches[k];
        if ((sw->kind == SW_FLOOR || sw->kind == SW_CEIL) && (i == sw->zc || i == sw->zc + 1))
            return i == sw->zc ? -1 : 1;
    }
    return 0;
}

void bs_program_init_modes(const bs_program *p, int *mode)
{
    for (int k = 0; k < p->n_switches; k++)
        mode[k] = BS_MODE_UNSET;
}

double bs_program_eval(const bs_program *p, const bs_ctx *c, int element, const int *mode,
                       double *zc, double *stack)
{
    return run(p, c, element, mode, NULL, zc, stack, NULL);
}

int bs_program_set_mode(const bs_program *p, const bs_ctx *c, int element, int *mode,
                        double *stack)
{
    int changed = 0;
    run(p, c, element, mode, mode, NULL, stack, &changed);
    return changed;
}

void bs_program_crossing(const bs_program *p, int *mode, const int *direction)
{
    for (int k = 0; k < p->n_switches; k++) {
        const struct bs_switch *sw = &p->switches[k];
        int d = direction[sw->zc];
        switch (sw->kind) {
        case SW_ABS:
        case SW_SIGN:
            if (d)
                mode[k] = d;
            break;
        case SW_MAX:
        case SW_MIN:
            if (d)
                mode[k] = (d > 0) == (sw->kind == SW_MIN);  /* max: a rises above b */
            break;
        case SW_COMPARE:
            if (!d)
                break;
            if (sw->relation == BS_CMP_EQ || sw->relation == BS_CMP_NE)
                mode[k] = sw->relation == BS_CMP_NE;        /* a and b differ now */
            else if (sw->relation == BS_CMP_GT || sw->relation == BS_CMP_GE)
                mode[k] = d > 0;
            else
                mode[k] = d < 0;
            break;
        default:                             /* floor, ceil: one whole number on */
            if (mode[k] == BS_MODE_UNSET || mode[k] == BS_MODE_LITERAL)
                break;
            if (d < 0)
                mode[k]--;
            if (direction[sw->zc + 1] > 0)
                mode[k]++;
            break;
        }
    }
}
