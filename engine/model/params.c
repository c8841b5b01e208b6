/*
 * params.c -- a block's diagram values -> typed parameter values.
 *
 * The block type's schema (bs_param_spec, data) drives everything: keys
 * are checked against it, each value is read by its kind, defaults come
 * from the schema's fallback text, and missing required parameters are
 * reported here -- so no block re-checks any of this.  Numbers anywhere
 * (scalars, vector and matrix elements, polynomial coefficients) are
 * expressions of the model's parameters, evaluated now; the expressions
 * themselves stay in the diagram, which is what lets a model be rebuilt
 * with other parameter values without reading the file again.
 *
 * Values live in the model's arena; texts point into the diagram (or at
 * the schema's own fallback strings), which outlive the model.
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

/* No single value may hold more numbers than this (a matrix built from
   aliases can ask for billions). */
#define BS_MAX_VALUE_NUMBERS (1L << 26)

static int nomem(const bs_model *m, bs_error *err)
{
    return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
}

static int value_error(const bs_model *m, const bs_node *n, bs_error *err, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int value_error(const bs_model *m, const bs_node *n, bs_error *err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    bs_error_setv(err, BS_E_MODEL, bs_node_file(m->diagram, n), n ? (int)n->line : 0,
                  n ? bs_node_column(n) : 0, fmt, ap);
    va_end(ap);
    if (n)
        bs_diagram_explain(m->diagram, bs_node_file_index(n), err);
    return BS_E_MODEL;
}

/* An expression's error at its character (a quoted text starts one
   column after its mark), with the chain of inclusions. */
static int expr_error(const bs_model *m, const bs_node *n, const bs_expr_error *e,
                      bs_error *err)
{
    bs_error_set(err, BS_E_MODEL, bs_node_file(m->diagram, n), (int)n->line,
                 bs_node_column(n) + bs_node_quoted(n) + e->offset, "%s", e->message);
    bs_diagram_explain(m->diagram, bs_node_file_index(n), err);
    return BS_E_MODEL;
}

int bs_node_eval(const bs_model *m, const bs_node *n, double *out, bs_error *err)
{
    if (!n || bs_node_kind(n) != BS_NODE_TEXT)
        return value_error(m, n, err, "expected a number or an expression");
    if (n->u.text[0] == 0)
        return value_error(m, n, err, "empty value: expected a number or an expression");
    bs_expr_error e;
    if (bs_expr_eval(n->u.text, m->eval_vars ? m->eval_vars : m->vars, out, &e) == 0)
        return 0;
    return expr_error(m, n, &e, err);
}

static int node_poly(const bs_model *m, const bs_node *n, const char *var, double **coef,
                     int *nc, bs_error *err)
{
    if (!n || bs_node_kind(n) != BS_NODE_TEXT)
        return value_error(m, n, err, "expected a number or an expression");
    if (n->u.text[0] == 0)
        return value_error(m, n, err, "empty value: expected a number or an expression");
    bs_expr_error e;
    if (bs_expr_eval_poly(n->u.text, m->eval_vars ? m->eval_vars : m->vars, var, coef, nc,
                          &e) == 0)
        return 0;
    return expr_error(m, n, &e, err);
}

static double *numbers(bs_model *m, size_t n)
{
    return bs_arena_array(&m->arena, n ? n : 1, sizeof(double));
}

static int eval_items(const bs_model *m, const bs_node *list, double *dst, bs_error *err)
{
    for (uint32_t i = 0; i < bs_node_count(list); i++)
        if (bs_node_eval(m, list->u.items[i], &dst[i], err))
            return BS_E_MODEL;
    return 0;
}

static int read_numbers(bs_model *m, const bs_node *n, const bs_param_spec *sp, bs_value *v,
                        bs_error *err)
{
    size_t rows = 1, cols = 1;
    double *buf;
    if (bs_node_kind(n) == BS_NODE_TEXT) {
        if (!(buf = numbers(m, 1)))
            return nomem(m, err);
        if (bs_node_eval(m, n, buf, err))
            return BS_E_MODEL;
    } else if (bs_node_kind(n) == BS_NODE_LIST) {
        if (bs_node_count(n) == 0)
            return value_error(m, n, err, "empty list");
        const bs_node *first = n->u.items[0];
        if (bs_node_kind(first) == BS_NODE_LIST) { /* a list of rows */
            if (sp->kind != BS_P_MATRIX)
                return value_error(m, n, err, "expected a list of numbers, not a list of lists");
            rows = bs_node_count(n);
            cols = bs_node_count(first);
            v->nested = 1;
            if (cols == 0)
                return value_error(m, first, err, "empty row");
            if (rows * cols > BS_MAX_VALUE_NUMBERS) /* both < 2^32: no overflow */
                return value_error(m, n, err, "a matrix of %zu x %zu numbers: more than %ld",
                                   rows, cols, BS_MAX_VALUE_NUMBERS);
            if (!(buf = numbers(m, rows * cols)))
                return nomem(m, err);
            for (size_t r = 0; r < rows; r++) {
                const bs_node *row = n->u.items[r];
                if (bs_node_kind(row) != BS_NODE_LIST || bs_node_count(row) != cols)
                    return value_error(m, row, err, "row %zu has %u elements, row 1 has %zu",
                                       r + 1, bs_node_kind(row) == BS_NODE_LIST
                                                      ? bs_node_count(row) : 1, cols);
                if (eval_items(m, row, buf + r * cols, err))
                    return BS_E_MODEL;
            }
        } else {
            cols = bs_node_count(n);
            if (cols > BS_MAX_VALUE_NUMBERS)
                return value_error(m, n, err, "a list of %zu numbers: more than %ld", cols,
                                   BS_MAX_VALUE_NUMBERS);
            if (!(buf = numbers(m, cols)))
                return nomem(m, err);
            if (eval_items(m, n, buf, err))
                return BS_E_MODEL;
        }
    } else {
        return value_error(m, n, err, "expected a number or a list");
    }
    if (sp->kind == BS_P_VECTOR) {
        rows = rows * cols;
        cols = 1;
    }
    if (sp->kind == BS_P_NUMBER && rows * cols != 1)
        return value_error(m, n, err, "expected one number, got a list");
    v->v = buf;
    v->rows = (int)rows;
    v->cols = (int)cols;
    v->n = (int)(rows * cols);
    v->num = buf[0];
    return 0;
}

static int read_poly(bs_model *m, const bs_node *n, const char *var, bs_value *v,
                     bs_error *err)
{
    double *buf;
    int len;
    if (bs_node_kind(n) == BS_NODE_TEXT) {
        double *heap;
        if (node_poly(m, n, var, &heap, &len, err))
            return BS_E_MODEL;
        buf = numbers(m, (size_t)len);
        if (buf)
            memcpy(buf, heap, (size_t)len * sizeof *buf);
        free(heap);
        if (!buf)
            return nomem(m, err);
    } else if (bs_node_kind(n) == BS_NODE_LIST && bs_node_count(n) > 0) {
        if (bs_node_count(n) > BS_MAX_VALUE_NUMBERS)
            return value_error(m, n, err, "a polynomial of %u coefficients: more than %ld",
                               bs_node_count(n), BS_MAX_VALUE_NUMBERS);
        len = (int)bs_node_count(n);
        if (!(buf = numbers(m, (size_t)len)))
            return nomem(m, err);
        if (eval_items(m, n, buf, err))
            return BS_E_MODEL;
        /* kept as written: a zero leading coefficient is the block's to judge */
    } else {
        return value_error(m, n, err, "expected a coefficient list (highest power first) or "
                           "a polynomial in %s", var);
    }
    v->v = buf;
    v->rows = 1;
    v->cols = v->n = len;
    v->num = buf[0];
    return 0;
}

/* Texts point at the node's own text; `copy` when the node is temporary. */
static const char *text_of(bs_model *m, const bs_node *n, int copy)
{
    return copy ? bs_arena_strdup(&m->arena, n->u.text) : n->u.text;
}

static int read_strings(bs_model *m, const bs_node *n, const bs_param_spec *sp, bs_value *v,
                        int copy, bs_error *err)
{
    if (sp->kind == BS_P_STRING) {
        if (bs_node_kind(n) != BS_NODE_TEXT)
            return value_error(m, n, err, "expected a text, not a %s",
                               bs_node_kind(n) == BS_NODE_LIST ? "list" : "mapping");
        if (!(v->str = text_of(m, n, copy)))
            return nomem(m, err);
        v->n = 1;
        return 0;
    }
    if (bs_node_kind(n) == BS_NODE_MAP ||
        (bs_node_kind(n) == BS_NODE_LIST && bs_node_count(n) == 0))
        return value_error(m, n, err, "expected a list of texts");
    size_t len = bs_node_kind(n) == BS_NODE_TEXT ? 1 : bs_node_count(n);
    const char **strs = bs_arena_array(&m->arena, len + 1, sizeof *strs);
    if (!strs)
        return nomem(m, err);
    for (size_t i = 0; i < len; i++) {
        const bs_node *e = bs_node_kind(n) == BS_NODE_TEXT ? n : n->u.items[i];
        if (bs_node_kind(e) != BS_NODE_TEXT)
            return value_error(m, e, err, "element %zu is not text", i + 1);
        if (!(strs[i] = text_of(m, e, copy)))
            return nomem(m, err);
    }
    v->strs = strs;
    v->n = (int)len;
    return 0;
}

/* A text among the parameter's choices (`sp->choices`, "a|b|c"), or an
   error at the text that is not, listing them and the closest. */
static int check_choice(bs_model *m, const bs_block *b, const bs_param_spec *sp,
                        const bs_node *n, const char *text, bs_error *err)
{
    char copy[256], list[512] = "";
    const char *choice[32];
    size_t n_choices = 0;
    snprintf(copy, sizeof copy, "%s", sp->choices);
    for (char *c = copy, *bar; c && n_choices < 32; c = bar ? bar + 1 : NULL) {
        if ((bar = strchr(c, '|')) != NULL)
            *bar = 0;
        choice[n_choices++] = c;
    }
    for (size_t i = 0; i < n_choices; i++)
        if (strcmp(text, choice[i]) == 0)
            return 0;
    for (size_t i = 0; i < n_choices; i++) {
        size_t len = strlen(list);
        int plain = strspn(choice[i], "abcdefghijklmnopqrstuvwxyz0123456789_") ==
                    strlen(choice[i]);
        snprintf(list + len, sizeof list - len, "%s%s%s%s",
                 i == 0 ? "" : i + 1 == n_choices ? " or " : ", ", plain ? "" : "\"",
                 choice[i], plain ? "" : "\"");
    }
    const char *near = bs_closest_name(text, choice, n_choices);
    char hint[300] = "";
    if (near)
        snprintf(hint, sizeof hint, " (did you mean '%s'?)", near);
    return value_error(m, n, err, "block '%s' (%s): %s must be %s, not '%s'%s", b->name,
                       b->type->name, sp->name, list, text, hint);
}

static int check_choices(bs_model *m, const bs_block *b, const bs_param_spec *sp,
                         const bs_node *n, const bs_value *v, bs_error *err)
{
    if (!sp->choices || (sp->kind != BS_P_STRING && sp->kind != BS_P_STRINGS))
        return 0;
    if (sp->kind == BS_P_STRING)
        return v->str ? check_choice(m, b, sp, n, v->str, err) : 0;
    for (int i = 0; i < v->n; i++) {
        const bs_node *e = n && bs_node_kind(n) == BS_NODE_LIST ? n->u.items[i] : n;
        if (check_choice(m, b, sp, e, v->strs[i], err))
            return BS_E_MODEL;
    }
    return 0;
}

static int read_value(bs_model *m, const bs_node *n, const bs_param_spec *sp, bs_value *v,
                      int copy, bs_error *err)
{
    if (sp->kind == BS_P_POLY || sp->kind == BS_P_POLY_Z)
        return read_poly(m, n, sp->kind == BS_P_POLY ? "s" : "z", v, err);
    if (sp->kind == BS_P_STRING || sp->kind == BS_P_STRINGS)
        return read_strings(m, n, sp, v, copy, err);
    return read_numbers(m, n, sp, v, err);
}

/* Defaults are written as YAML values in the schema.  A plain one ("0",
   "hann", and any default of a text parameter) is read as the text it is;
   one with brackets goes through the YAML reader, in a scratch diagram,
   so that it follows exactly the file's rules. */
static int read_fallback(bs_model *m, const bs_block *b, const bs_param_spec *sp, bs_value *v,
                         bs_error *err)
{
    int rc;
    /* a text default is its text ("**" is not an alias); other plain ones
       ("0", "hann") are read as the text they are */
    if (sp->kind == BS_P_STRING || !strpbrk(sp->fallback, "[]{}\"'&*!#:,")) {
        bs_node n = {.line = (uint32_t)b->mark.line,
                     .packed = bs_node_pack((uint32_t)b->mark.column, b->file, BS_NODE_TEXT, 0),
                     .u.text = sp->fallback};
        rc = read_value(m, &n, sp, v, 0, err);
    } else {
        bs_diagram *scratch = bs_diagram_alloc(b->type->name);
        const bs_node *n = scratch ? bs_yaml_parse_value(scratch, sp->fallback, err) : NULL;
        rc = !scratch ? nomem(m, err) : n ? read_value(m, n, sp, v, 1, err) : BS_E_MODEL;
        bs_diagram_unref(scratch);
    }
    if (rc) { /* a default that does not read is a bug in the block type, not the model */
        snprintf(err->file, sizeof err->file, "%s", bs_block_file(b));
        err->line = b->mark.line, err->column = b->mark.column;
    }
    return rc;
}

static int check_keys(const bs_model *m, const bs_block *b, const bs_node *body,
                      const bs_param_spec *specs, bs_error *err)
{
    const bs_dpair *pairs = bs_node_pairs(body);
    int n_pairs = (int)bs_node_count(body);
    for (int i = 0; i < n_pairs; i++) {
        const bs_node *kn = pairs[i].key;
        const char *k = kn->u.text;
        int known = strcmp(k, "type") == 0;
        for (int s = 0; specs && specs[s].name && !known; s++)
            known = strcmp(specs[s].name, k) == 0;
        if (!known) {
            const char *allowed[64];
            size_t n = 0;
            allowed[n++] = "type";
            for (int s = 0; specs && specs[s].name && n < 64; s++)
                allowed[n++] = specs[s].name;
            const char *near = bs_closest_name(k, allowed, n);
            if (near)
                return value_error(m, kn, err, "block '%s' (%s): unknown key '%s' (did you mean "
                                   "'%s'?)", b->name, b->type->name, k, near);
            char list[512] = "";
            for (size_t a = 0; a < n; a++) {
                size_t len = strlen(list);
                snprintf(list + len, sizeof list - len, "%s%s", a ? ", " : "", allowed[a]);
            }
            return value_error(m, kn, err, "block '%s' (%s): unknown key '%s' (expected one "
                               "of: %s)", b->name, b->type->name, k, list);
        }
        for (int j = 0; j < i; j++)
            if (strcmp(pairs[j].key->u.text, k) == 0)
                return value_error(m, kn, err, "block '%s' (%s): key '%s' given twice",
                                   b->name, b->type->name, k);
    }
    return 0;
}

int bs_params_resolve(bs_model *m, bs_block *b, const bs_node *body, bs_error *err)
{
    const bs_param_spec *specs = b->type->params;
    int np = 0;
    while (specs && specs[np].name)
        np++;
    b->n_params = np;
    b->params = bs_arena_array(&m->arena, (size_t)np, sizeof *b->params);
    if (!b->params)
        return nomem(m, err);
    if (check_keys(m, b, body, specs, err))
        return BS_E_MODEL;
    for (int i = 0; i < np; i++) {
        const bs_param_spec *sp = &specs[i];
        bs_value *v = &b->params[i];
        const bs_node *node = bs_node_lookup(body, sp->name);
        int rc = 0;
        v->mark = b->mark;
        if (node) {
            v->given = 1;
            v->mark = bs_node_mark(node);
            rc = read_value(m, node, sp, v, 0, err);
            if (rc == 0)
                rc = check_choices(m, b, sp, node, v, err);
        } else if (sp->required) {
            rc = bs_error_set(err, BS_E_MODEL, bs_block_file(b), b->mark.line, b->mark.column,
                              "block '%s' (%s): missing required parameter '%s'", b->name,
                              b->type->name, sp->name);
            bs_block_explain(b, err);
        } else if (sp->fallback) {
            rc = read_fallback(m, b, sp, v, err);
        }
        if (rc) {
            if (node && strncmp(err->message, "block '", 7) != 0) {
                /* say which parameter an expression error belongs to */
                char msg[sizeof err->message];
                snprintf(msg, sizeof msg, "%s", err->message);
                snprintf(err->message, sizeof err->message, "block '%s', parameter '%s': %.900s",
                         b->name, sp->name, msg);
            }
            return rc;
        }
    }
    return 0;
}
