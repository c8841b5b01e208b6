/*
 * build.c -- diagram + overrides -> model: the whole build, and the
 * model's accessors.
 *
 * bs_model_build runs the second stage of the data path in order:
 * parameters (in file order, each an expression of the ones above it; an
 * override replaces a value and everything below follows) -> simulation
 * settings -> blocks (type from the registry, values by the type's schema,
 * params.c) -> ports, wires bound to them, widths and states (ports.c) ->
 * schedule (schedule.c) -> the layout of signals and states.
 * It reads only the diagram and writes only the model; an error anywhere
 * frees what was built and points into the diagram's file.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"

static int nomem(const bs_model *m, bs_error *err)
{
    return bs_error_set(err, BS_E_NOMEM, m->path, 0, 0, "out of memory");
}

/* ---- Blocks by name ------------------------------------------------------------ */

/* Names are looked up once per block and per wire end while building: a
   small open-addressing hash index keeps that linear in the model's size. */
static unsigned name_hash(const char *s, size_t n)
{
    unsigned h = 2166136261u; /* FNV-1a */
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static int index_blocks(bs_model *m, int capacity)
{
    int cap = 16;
    while (cap < 2 * capacity)
        cap *= 2;
    m->name_slots = bs_arena_array(&m->arena, (size_t)cap, sizeof *m->name_slots);
    m->name_cap = m->name_slots ? cap : 0;
    return m->name_slots ? 0 : -1;
}

/* A slot holds the name's hash beside the block's index, so that a probe
   compares names only when the hashes agree: on a large model every name
   compared is a cache miss. */
int bs_block_findn(const bs_model *m, const char *name, size_t length)
{
    unsigned mask = (unsigned)m->name_cap - 1, h = name_hash(name, length);
    for (unsigned k = h & mask; m->name_slots[k].index; k = (k + 1) & mask) {
        if (m->name_slots[k].hash != h)
            continue;
        const char *s = m->blocks[m->name_slots[k].index - 1].name;
        if (strncmp(s, name, length) == 0 && s[length] == 0)
            return m->name_slots[k].index - 1;
    }
    return -1;
}

int bs_block_find(const bs_model *m, const char *name)
{
    return bs_block_findn(m, name, strlen(name));
}

/* Add block i to the index; -1 if the name is taken. */
static int index_add(bs_model *m, int i)
{
    const char *name = m->blocks[i].name;
    size_t len = strlen(name);
    unsigned mask = (unsigned)m->name_cap - 1, h = name_hash(name, len);
    unsigned k = h & mask;
    for (; m->name_slots[k].index; k = (k + 1) & mask)
        if (m->name_slots[k].hash == h &&
            strcmp(m->blocks[m->name_slots[k].index - 1].name, name) == 0)
            return -1;
    m->name_slots[k].index = i + 1;
    m->name_slots[k].hash = h;
    return 0;
}

/* ---- Parameters -------------------------------------------------------------------- */

static const char *const reserved_names[] = {"pi", "e", "s", NULL};

/* Say which parameter an error belongs to; a name defined further down is
   the usual cause of "unknown name", so say so. */
static void explain_parameter_error(const bs_diagram *d, int at, const char *name,
                                    bs_error *err)
{
    char msg[sizeof err->message], unknown[128] = "";
    const char *prefix = "unknown name '";
    if (strncmp(err->message, prefix, strlen(prefix)) == 0) {
        const char *s = err->message + strlen(prefix);
        size_t len = strcspn(s, "'");
        if (len < sizeof unknown)
            memcpy(unknown, s, len), unknown[len] = 0;
    }
    for (int p = at + 1; unknown[0] && p < d->n_params; p++)
        if (strcmp(d->params[p].key->u.text, unknown) == 0) {
            snprintf(msg, sizeof msg, "parameter '%s': '%s' is defined below it; a parameter "
                     "may only use the ones above it", name, unknown);
            memcpy(err->message, msg, sizeof msg);
            return;
        }
    snprintf(msg, sizeof msg, "parameter '%s': %.900s", name, err->message);
    memcpy(err->message, msg, sizeof msg);
}

static int unknown_override(const bs_model *m, const bs_override *ov, bs_error *err)
{
    const bs_vars *all = m->all_params ? m->all_params : m->vars;
    size_t nv = bs_vars_count(all);
    const char **names = malloc((nv + 1) * sizeof *names);
    for (size_t k = 0; names && k < nv; k++)
        names[k] = bs_vars_name(all, k);
    const char *near = names ? bs_closest_name(ov->name, names, nv) : NULL;
    int rc = bs_error_set(err, BS_E_MODEL, m->path, 0, 0,
                          "parameter override %s=%s: the model has no parameter '%s'%s%s%s",
                          ov->name, ov->value, ov->name, near ? " (did you mean '" : "",
                          near ? near : "", near ? "'?)" : "");
    free(names);
    return rc;
}

/* A parameter written with its range: {value: 3000, min: 500, max: 8000,
   unit: "N s/m", doc: "front damper"}.  The value node (or the text, for
   the plain form) goes to *value; the rest is checked and evaluated into
   *info (min and max are expressions of the parameters above). */
static const char *const param_keys[] = {"value", "min", "max", "unit", "doc", NULL};

int bs_parameter_form(bs_model *m, const bs_node *v, const char *name,
                          const bs_node **value, bs_param_info *info, bs_error *err)
{
    const bs_diagram *d = m->diagram;
    info->min = info->max = NAN;
    if (bs_node_kind(v) != BS_NODE_MAP) {
        *value = v;
        return 0;
    }
    for (uint32_t i = 0; i < bs_node_count(v); i++) {
        const bs_node *kn = bs_node_pairs(v)[i].key;
        int known = 0;
        for (int k = 0; param_keys[k] && !known; k++)
            known = strcmp(param_keys[k], kn->u.text) == 0;
        if (!known) {
            const char *near = bs_closest_name(kn->u.text, param_keys, 5);
            return bs_node_error(d, kn, err, "parameter '%s': unknown key '%s'%s%s%s (a "
                                 "parameter is a value, or {value, min, max, unit, doc})", name,
                                 kn->u.text, near ? " (did you mean '" : "", near ? near : "",
                                 near ? "'?)" : "");
        }
        for (uint32_t j = 0; j < i; j++)
            if (strcmp(bs_node_pairs(v)[j].key->u.text, kn->u.text) == 0)
                return bs_node_error(d, kn, err, "parameter '%s': key '%s' given twice", name,
                                     kn->u.text);
    }
    if (!(*value = bs_node_lookup(v, "value")))
        return bs_node_error(d, v, err, "parameter '%s': {min, max, ...} needs a 'value'", name);
    const char *texts[2] = {"unit", "doc"};
    for (int k = 0; k < 2; k++) {
        const bs_node *t = bs_node_lookup(v, texts[k]);
        if (t && !bs_node_text(t))
            return bs_node_error(d, t, err, "parameter '%s': %s must be a text", name, texts[k]);
        if (k == 0)
            info->unit = bs_node_text(t);
        else
            info->doc = bs_node_text(t);
    }
    const char *bounds[2] = {"min", "max"};
    for (int k = 0; k < 2; k++) {
        const bs_node *b = bs_node_lookup(v, bounds[k]);
        if (b && bs_node_eval(m, b, k ? &info->max : &info->min, err)) {
            char msg[sizeof err->message];
            snprintf(msg, sizeof msg, "parameter '%s', %s: %.900s", name, bounds[k],
                     err->message);
            memcpy(err->message, msg, sizeof msg);
            return BS_E_MODEL;
        }
    }
    if (info->min > info->max)
        return bs_node_error(d, bs_node_lookup(v, "max"), err, "parameter '%s': max %g is below "
                             "min %g", name, info->max, info->min);
    return 0;
}

static int evaluate_parameters(bs_model *m, bs_error *err)
{
    const bs_diagram *d = m->diagram;
    char *used = calloc((size_t)m->n_overrides + 1, 1);
    m->param_info = bs_arena_array(&m->arena, (size_t)d->n_params + 1, sizeof *m->param_info);
    if (!used || !m->param_info) {
        free(used);
        return nomem(m, err);
    }
    int rc = 0;
    for (int p = 0; p < d->n_params && rc == 0; p++) {
        const bs_node *kn = d->params[p].key;
        const char *name = kn->u.text;
        double value, dummy;
        for (int r = 0; reserved_names[r] && rc == 0; r++)
            if (strcmp(name, reserved_names[r]) == 0)
                rc = bs_node_error(d, kn, err, "parameters: '%s' is reserved (%s)", name,
                                   strcmp(name, "s") == 0 ? "the Laplace variable" : "a constant");
        if (rc)
            break;
        if (bs_vars_get(m->vars, name, &dummy) == 0) {
            rc = bs_node_error(d, kn, err, "parameters: '%s' is defined twice", name);
            break;
        }
        bs_param_info *info = &m->param_info[p];
        const bs_node *written = NULL;
        info->mark = bs_node_mark(kn);
        if ((rc = bs_parameter_form(m, d->params[p].value, name, &written, info, err)) != 0)
            break;
        int o = -1;
        for (int i = 0; i < m->n_overrides; i++)
            if (strcmp(m->overrides[i].name, name) == 0)
                used[i] = 1, o = i;             /* the last override of a name wins */
        if (o >= 0) {
            bs_expr_error e;
            info->overridden = 1;
            if (bs_expr_eval(m->overrides[o].value, m->vars, &value, &e)) {
                rc = bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "parameter override %s=%s: "
                                  "%s (at character %d)", m->overrides[o].name,
                                  m->overrides[o].value, e.message, e.offset + 1);
                break;
            }
        } else if ((rc = bs_node_eval(m, written, &value, err)) != 0) {
            explain_parameter_error(d, p, name, err);
            break;
        } else if (value < info->min || value > info->max) {
            /* the file's own value must be in its declared range; an
               override may leave it (a sweep past a slider's end) */
            rc = bs_node_error(d, written, err, "parameter '%s': %g is outside its range "
                               "[%g, %g]", name, value, info->min, info->max);
            break;
        }
        if (bs_vars_set(m->vars, name, value))
            rc = nomem(m, err);
    }
    if (rc == 0)
        rc = bs_model_scopes(m, used, err);
    for (int i = 0; rc == 0 && i < m->n_overrides; i++)
        if (!used[i])
            rc = unknown_override(m, &m->overrides[i], err);
    free(used);
    return rc;
}

/* ---- Simulation settings ---------------------------------------------------------------- */

/* The simulation section's keys, as data: checked here, listed by
   `blocksim schema` (and the defaults are read_simulation's below). */
const bs_setting_spec bs_simulation_settings[] = {
    {"start", 0, "0", NULL, "start time (s)"},
    {"stop", 0, "10", NULL, "stop time (s)"},
    {"method", 1, "bdf", "bdf|adams", "bdf: BDF with Newton (stiff); adams: "
     "Adams with fixed-point iteration"},
    {"linear_solver", 1, "auto", "auto|dense|band|klu|gmres", "Newton's linear solver under "
     "bdf: auto (dense below 100 states, else band or KLU by the Jacobian's structure), "
     "dense, band, klu (sparse LU), gmres (matrix-free)"},
    {"rtol", 0, "1e-6", NULL, "relative tolerance, in (0, 1)"},
    {"atol", 0, "1e-9", NULL, "absolute tolerance, > 0"},
    {"max_step", 0, "0", NULL, "largest step (s); 0: unlimited"},
    {"output_interval", 0, NULL, NULL, "the output grid (s); default (stop - start)/1000"},
    {"max_steps", 0, "100000", NULL, "solver steps allowed between two output times"},
    {"steady_fraction", 0, "0.25", NULL, "the last fraction of the run that steady amplitudes "
     "and RMS are taken over, in (0, 1]"},
    {"memory_limit", 0, "4294967296", NULL, "bytes the model and one run may hold (values, "
     "recordings, buffers, the dense Jacobian) before a model error"},
    {"max_consecutive_events", 0, "1000", NULL, "events in a row at one instant before the "
     "run stops as chattering (a Zeno model)"},
    {NULL, 0, NULL, NULL, NULL}
};

/* simulation.linear_solver, in BS_LINEAR_* order */
static const char *const linear_solvers[] = {"auto", "dense", "band", "klu", "gmres"};

static const bs_node *sim_value(const bs_diagram *d, const char *key)
{
    for (int i = d->n_sim - 1; i >= 0; i--)
        if (strcmp(d->sim[i].key->u.text, key) == 0)
            return d->sim[i].value;
    return NULL;
}

static int check_sim_keys(const bs_diagram *d, bs_error *err)
{
    const char *sim_keys[sizeof bs_simulation_settings / sizeof bs_simulation_settings[0]];
    size_t n_allowed = 0;
    while (bs_simulation_settings[n_allowed].name) {
        sim_keys[n_allowed] = bs_simulation_settings[n_allowed].name;
        n_allowed++;
    }
    for (int i = 0; i < d->n_sim; i++) {
        const bs_node *kn = d->sim[i].key;
        int known = 0;
        for (size_t a = 0; a < n_allowed && !known; a++)
            known = strcmp(sim_keys[a], kn->u.text) == 0;
        if (!known) {
            const char *near = bs_closest_name(kn->u.text, sim_keys, n_allowed);
            return bs_node_error(d, kn, err, "simulation: unknown key '%s'%s%s%s", kn->u.text,
                                 near ? " (did you mean '" : "", near ? near : "",
                                 near ? "'?)" : "");
        }
        for (int j = 0; j < i; j++)
            if (strcmp(d->sim[j].key->u.text, kn->u.text) == 0)
                return bs_node_error(d, kn, err, "simulation: key '%s' given twice",
                                     kn->u.text);
    }
    return 0;
}

static int read_simulation(bs_model *m, bs_error *err)
{
    const bs_diagram *d = m->diagram;
    bs_sim_config *c = &m->sim;
    *c = (bs_sim_config){.t0 = 0, .t1 = 10, .rtol = 1e-6, .atol = 1e-9, .dt = NAN,
                         .max_steps = 100000, .steady_fraction = 0.25,
                         .memory_limit = BS_DEFAULT_MEMORY_LIMIT,
                         .max_consecutive_events = 1000};
    if (check_sim_keys(d, err))
        return BS_E_MODEL;
    struct { const char *key; double *dst; } nums[] = {
        {"start", &c->t0}, {"stop", &c->t1}, {"rtol", &c->rtol}, {"atol", &c->atol},
        {"max_step", &c->max_step}, {"output_interval", &c->dt},
        {"steady_fraction", &c->steady_fraction}, {"memory_limit", &c->memory_limit},
    };
    for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++) {
        const bs_node *v = sim_value(d, nums[i].key);
        if (v && bs_node_eval(m, v, nums[i].dst, err))
            return BS_E_MODEL;
    }
    struct { const char *key; long *dst; } counts[] = {
        {"max_steps", &c->max_steps}, {"max_consecutive_events", &c->max_consecutive_events},
    };
    const bs_node *v;
    for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++) {
        double x;
        if (!(v = sim_value(d, counts[i].key)))
            continue;
        if (bs_node_eval(m, v, &x, err))
            return BS_E_MODEL;
        if (!(x >= 1 && x <= 1e12 && x == floor(x)))
            return bs_node_error(d, v, err, "simulation: %s must be a positive whole number",
                                 counts[i].key);
        *counts[i].dst = (long)x;
    }
    if ((v = sim_value(d, "method")) != NULL) {
        const char *s = bs_node_text(v);
        if (s && strcmp(s, "bdf") == 0)
            c->adams = 0;
        else if (s && strcmp(s, "adams") == 0)
            c->adams = 1;
        else
            return bs_node_error(d, v, err, "simulation: method must be 'bdf' or 'adams'");
    }
    if ((v = sim_value(d, "linear_solver")) != NULL) {
        const char *s = bs_node_text(v);
        size_t n = sizeof linear_solvers / sizeof linear_solvers[0], i = 0;
        while (s && i < n && strcmp(s, linear_solvers[i]) != 0)
            i++;
        if (!s || i == n)
            return bs_node_error(d, v, err, "simulation: linear_solver must be auto, dense, "
                                 "band, klu or gmres");
        if (c->adams && i != BS_LINEAR_AUTO)
            return bs_node_error(d, v, err, "simulation: linear_solver is for method: bdf "
                                 "(adams solves without one)");
        c->linear_solver = (int)i;
    }
    /* range checks, at the offending key */
    double span = c->t1 - c->t0, points = isnan(c->dt) ? 1000 : span / c->dt;
    struct { const char *key; int ok; const char *why; } checks[] = {
        {"stop", c->t1 > c->t0, "stop must be after start"},
        {"stop", isfinite(span), "stop - start must be a finite time"},
        {"rtol", c->rtol > 0 && c->rtol < 1, "rtol must be in (0, 1)"},
        {"atol", c->atol > 0, "atol must be positive"},
        {"max_step", c->max_step >= 0, "max_step must be >= 0 (0: unlimited)"},
        {"output_interval", isnan(c->dt) || c->dt > 0, "output_interval must be positive"},
        {"output_interval", isnan(c->dt) || points <= BS_MAX_SAMPLES,
         "output_interval is so small that the run would have more than 1e12 output points"},
        {"steady_fraction", c->steady_fraction > 0 && c->steady_fraction <= 1,
         "steady_fraction must be in (0, 1]"},
        {"memory_limit", c->memory_limit >= 1e6 && isfinite(c->memory_limit),
         "memory_limit must be at least 1e6 bytes (a finite number)"},
    };
    for (size_t i = 0; i < sizeof checks / sizeof checks[0]; i++)
        if (!checks[i].ok) {
            const bs_node *at = sim_value(d, checks[i].key);
            return bs_node_error(d, at ? at : d->sim_node, err, "simulation: %s", checks[i].why);
        }
    if (isnan(c->dt))
        c->dt = (c->t1 - c->t0) / 1000.0;
    return 0;
}

/* ---- Blocks and wires ---------------------------------------------------------------- */

static int unknown_type(const bs_model *m, const bs_dpair *db, const bs_node *tn,
                        bs_error *err)
{
    const char *type = bs_node_text(tn);
    const char *name = db->key->u.text;
    if (!type)
        return bs_node_error(m->diagram, tn, err, "block '%s': type must be a name", name);
    if (!strcmp(type, "subsystem") || !strcmp(type, "inport") || !strcmp(type, "outport"))
        return bs_node_error(m->diagram, tn, err, "block '%s': a %s is flattened when a model "
                             "file is read (bs_diagram_load); a diagram built by C calls "
                             "cannot hold one", name, type);
    const char *names[128] = {NULL};
    size_t nn = 0;
    while (bs_block_types[nn] && nn < 128) {
        names[nn] = bs_block_types[nn]->name;
        nn++;
    }
    const char *meant = bs_block_type_alias(type);
    const char *near = meant ? meant : bs_closest_name(type, names, nn);
    if (near)
        return bs_node_error(m->diagram, tn, err, "block '%s': unknown block type '%s' "
                             "(did you mean '%s'?)", name, type, near);
    char list[700] = "";
    for (size_t i = 0, used = 0; i < nn && used < sizeof list; i++)
        used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "",
                                 names[i]);
    return bs_node_error(m->diagram, tn, err, "block '%s': unknown block type '%s' (the "
                         "types: %s)", name, type, list);
}

static int build_blocks(bs_model *m, bs_error *err)
{
    const bs_diagram *d = m->diagram;
    m->blocks = bs_arena_array(&m->arena, (size_t)d->n_blocks + 1, sizeof *m->blocks);
    if (!m->blocks || index_blocks(m, d->n_blocks))
        return nomem(m, err);
    for (int i = 0; i < d->n_blocks; i++) {
        const bs_dpair *db = &d->blocks[i];
        const bs_node *tn = bs_node_lookup(db->value, "type");
        const char *type = bs_node_text(tn);
        const bs_block_type *bt = type ? bs_find_block_type(type) : NULL;
        if (!bt)
            return unknown_type(m, db, tn, err);
        bs_block *b = &m->blocks[m->n_blocks++];
        b->name = db->key->u.text;
        b->type = bt;
        b->model = m;
        b->mark = bs_node_mark(db->key);
        b->file = bs_node_file_index(db->key);
        b->sample_period = -1;
        if (index_add(m, i))
            return bs_node_error(d, db->key, err, "blocks: '%s' is defined twice", b->name);
        if (m->scope_vars)        /* a block of a subsystem: in its scope */
            m->eval_vars = m->scope_vars[bs_diagram_scope_of(d, i)];
        int rc = bs_params_resolve(m, b, db->value, err);
        m->eval_vars = NULL;
        if (rc || bs_model_budget(m, b, 0, "its parameter values", err))
            return BS_E_MODEL;
    }
    return 0;
}

/* Offsets of every output port's values in a run's signal buffer, and of
   every block's states in the state vector. */
static int layout(bs_model *m, bs_error *err)
{
    long ns = 0, nx = 0, limit = (long)BS_MAX_WIDTH * 16;
    for (int i = 0; i < m->n_blocks; i++) {
        bs_block *b = &m->blocks[i];
        long room = limit - ns - nx;
        for (int p = 0; p < b->n_out; p++)
            room -= bs_out_width(b)[p];
        if (room < b->nx) {
            bs_error_set(err, BS_E_MODEL, bs_block_file(b), b->mark.line, b->mark.column,
                         "the diagram holds more than %ld signal values and states", limit);
            return bs_block_explain(b, err), BS_E_MODEL;
        }
        for (int p = 0; p < b->n_out; p++) {
            bs_out_offset(b)[p] = (int)ns;
            ns += bs_out_width(b)[p];
        }
        b->x_offset = (int)nx;
        nx += b->nx;
    }
    m->n_signals = (int)ns;
    m->nx = (int)nx;
    return 0;
}

/* ---- The build --------------------------------------------------------------------------- */

static bs_model *model_new(const bs_diagram *d, const bs_override *a, int na,
                           const bs_override *b, int nb, bs_error *err)
{
    bs_model *m = calloc(1, sizeof *m);
    if (!m) {
        bs_error_set(err, BS_E_NOMEM, d->files[0], 0, 0, "out of memory");
        return NULL;
    }
    m->diagram = bs_diagram_ref(d);
    m->path = d->files[0];
    m->vars = bs_vars_new();
    m->overrides = bs_arena_array(&m->arena, (size_t)(na + nb) + 1, sizeof *m->overrides);
    if (!m->vars || !m->overrides) {
        nomem(m, err);
        bs_model_free(m);
        return NULL;
    }
    for (int i = 0; i < na + nb; i++) {
        const bs_override *o = i < na ? &a[i] : &b[i - na];
        bs_override *c = &m->overrides[m->n_overrides++];
        c->name = bs_arena_strdup(&m->arena, o->name);
        c->value = bs_arena_strdup(&m->arena, o->value);
        if (!c->name || !c->value) {
            nomem(m, err);
            bs_model_free(m);
            return NULL;
        }
    }
    return m;
}

/* The whole build; `like`, when not NULL, is a model of the same diagram
   whose schedule is reused if the structure comes out the same. */
static int build(bs_model *m, const bs_model *like, bs_error *err)
{
    int rc = evaluate_parameters(m, err);
    if (rc == 0)
        rc = read_simulation(m, err);
    if (rc == 0)
        rc = build_blocks(m, err);
    if (rc == 0)
        rc = bs_model_ports(m, err);
    if (rc == 0 && like && bs_model_same_structure(m, like)) {
        m->order = bs_arena_array(&m->arena, (size_t)m->n_blocks + 1, sizeof *m->order);
        if (!m->order)
            return nomem(m, err);
        memcpy(m->order, like->order, (size_t)m->n_blocks * sizeof *m->order);
    } else if (rc == 0) {
        rc = bs_schedule(m, err);
    }
    if (rc == 0)
        rc = layout(m, err);
    return rc;
}

bs_model *bs_model_build(const bs_diagram *d, const bs_override *overrides, int n_overrides,
                         bs_error *err)
{
    bs_error_clear(err);
    bs_model *m = model_new(d, overrides, n_overrides, NULL, 0, err);
    if (m && build(m, NULL, err)) {
        if (!err->code)
            err->code = BS_E_MODEL;
        bs_model_free(m);
        return NULL;
    }
    return m;
}

bs_model *bs_model_load(const char *path, const bs_override *overrides, int n_overrides,
                        bs_error *err)
{
    return bs_model_load_with(path, NULL, 0, overrides, n_overrides, err);
}

bs_model *bs_model_load_with(const char *path, const char *const *swaps, int n_swaps,
                             const bs_override *overrides, int n_overrides, bs_error *err)
{
    bs_diagram *d = bs_diagram_load_with(path, swaps, n_swaps, err);
    if (!d)
        return NULL;
    bs_model *m = bs_model_build(d, overrides, n_overrides, err);
    bs_diagram_free(d); /* the model holds it */
    return m;
}

bs_model *bs_model_inspect(const bs_diagram *d, const bs_override *overrides, int n_overrides,
                           bs_error *err)
{
    bs_error_clear(err);
    bs_model *m = model_new(d, overrides, n_overrides, NULL, 0, err);
    if (m)
        m->inspected = 1;
    if (m && build(m, NULL, err)) {
        if (!err->code)
            err->code = BS_E_MODEL;
        bs_model_free(m);
        return NULL;
    }
    return m;
}

int bs_model_loop_count(const bs_model *m) { return m->n_loop; }
int bs_model_loop_block(const bs_model *m, int i) { return m->loop[i]; }

bs_model *bs_model_with_overrides(const bs_model *base, const bs_override *overrides,
                                  int n_overrides, bs_error *err)
{
    bs_error_clear(err);
    bs_model *m = model_new(base->diagram, base->overrides, base->n_overrides, overrides,
                            n_overrides, err);
    if (m && build(m, base, err)) {
        if (!err->code)
            err->code = BS_E_MODEL;
        bs_model_free(m);
        return NULL;
    }
    return m;
}

int bs_model_same_structure(const bs_model *a, const bs_model *b)
{
    if (a->diagram != b->diagram || a->n_blocks != b->n_blocks)
        return 0;
    for (int i = 0; i < a->n_blocks; i++) {
        const bs_block *x = &a->blocks[i], *y = &b->blocks[i];
        if (x->type != y->type || x->n_in != y->n_in || x->n_out != y->n_out || x->nx != y->nx ||
            x->sample_period != y->sample_period || !x->hybrid != !y->hybrid)
            return 0;
        if (x->hybrid && memcmp(x->hybrid, y->hybrid, offsetof(bs_block_hybrid, zc_direction)))
            return 0;
        for (int p = 0; p < x->n_in; p++)
            if (bs_in_width(x)[p] != bs_in_width(y)[p] || bs_feedthrough(x)[p] != bs_feedthrough(y)[p] ||
                bs_drivers(x)[p].block != bs_drivers(y)[p].block || bs_drivers(x)[p].port != bs_drivers(y)[p].port)
                return 0;
        for (int p = 0; p < x->n_out; p++)
            if (bs_out_width(x)[p] != bs_out_width(y)[p])
                return 0;
    }
    return 1;
}

void bs_model_free(bs_model *m)
{
    if (!m)
        return;
    free(m->warnings);
    bs_model_scopes_free(m);
    bs_vars_free(m->vars);
    bs_arena_free(&m->arena);
    bs_diagram_unref(m->diagram);
    free(m);
}

/* ---- The memory budget ------------------------------------------------------ */

int bs_model_budget(const bs_model *m, const bs_block *b, double more, const char *what,
                    bs_error *err)
{
    double need = (double)m->arena.total + more, limit = m->sim.memory_limit;
    if (need <= limit)
        return 0;
    char needs[32], allowed[32];
    bs_format_bytes(need, needs, sizeof needs);
    bs_format_bytes(limit, allowed, sizeof allowed);
    if (!b)
        return bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "the model: %s would need %s, more "
                            "than simulation.memory_limit (%s): raise it, or make the model "
                            "smaller", what, needs, allowed);
    return bs_error_set(err, BS_E_MODEL, bs_block_file(b), b->mark.line, b->mark.column,
                        "block '%s' (%s): %s would take the model to %s, more than "
                        "simulation.memory_limit (%s): raise it, or make the model smaller",
                        b->name, b->type->name, what, needs, allowed);
}

/* ---- Warnings, names, contexts ---------------------------------------------------------------- */

int bs_model_add_warning(bs_model *m, const bs_block *b, const bs_mark *at, const char *fmt, ...)
{
    bs_error *w = realloc(m->warnings, ((size_t)m->n_warnings + 1) * sizeof *w);
    if (!w)
        return BS_E_NOMEM;
    m->warnings = w;
    va_list ap;
    va_start(ap, fmt);
    bs_error_setv(&w[m->n_warnings], 0, b ? bs_block_file(b) : m->path, at ? at->line : 0,
                  at ? at->column : 0, fmt, ap);
    va_end(ap);
    if (b)
        bs_block_explain(b, &w[m->n_warnings]);
    m->n_warnings++;
    return 0;
}

const char *bs_block_file(const bs_block *b)
{
    return b->model->diagram->files[b->file];
}

void bs_block_explain(const bs_block *b, bs_error *err)
{
    bs_diagram_explain(b->model->diagram, b->file, err);
}

int bs_block_fail(const bs_block *b, const bs_mark *at, bs_error *err, const char *fmt, ...)
{
    if (!at)
        at = &b->mark;
    va_list ap;
    va_start(ap, fmt);
    bs_error_setv(err, BS_E_MODEL, bs_block_file(b), at->line, at->column, fmt, ap);
    va_end(ap);
    bs_block_explain(b, err);
    return BS_E_MODEL;
}

const char *bs_block_port_name(const bs_block *b, int output, int port, char *buf, size_t size)
{
    const char *name = output ? bs_out_names(b)[port] : bs_in_names(b)[port];
    if (name)
        return name;
    snprintf(buf, size, "%s%d", output ? "out" : "in", port + 1);
    return buf;
}

bs_ctx bs_block_static_ctx(const bs_block *b)
{
    bs_ctx c = {0};
    c.uw = bs_in_width(b);
    c.yw = bs_out_width(b);
    c.n_in = b->n_in;
    c.n_out = b->n_out;
    c.nx = b->nx;
    c.p = b->params;
    c.block = b;
    if (b->hybrid) {
        c.nzc = b->hybrid->n_zc;
        c.nmode = b->hybrid->n_modes;
        c.nxd = b->hybrid->n_discrete;
    }
    return c;
}

/* ---- Accessors (blocksim.h) ---------------------------------------------------------------------- */

const bs_diagram *bs_model_diagram(const bs_model *m) { return m->diagram; }

void bs_model_time_span(const bs_model *m, double *start, double *stop)
{
    *start = m->sim.t0;
    *stop = m->sim.t1;
}
const char *bs_model_path(const bs_model *m) { return m->path; }
int bs_model_warning_count(const bs_model *m) { return m->n_warnings; }
const bs_error *bs_model_warning(const bs_model *m, int i) { return &m->warnings[i]; }
int bs_model_state_count(const bs_model *m) { return m->nx; }
int bs_model_block_count(const bs_model *m) { return m->n_blocks; }
const char *bs_model_block_name(const bs_model *m, int i) { return m->blocks[i].name; }
int bs_model_block_index(const bs_model *m, const char *name) { return bs_block_find(m, name); }
/* Every parameter by full name: the model's own, then each subsystem's
   ("car/c1"), as -p and sweeps name them. */
static const bs_vars *all_params(const bs_model *m)
{
    return m->all_params ? m->all_params : m->vars;
}

int bs_model_parameter_count(const bs_model *m) { return (int)bs_vars_count(all_params(m)); }

const char *bs_model_parameter_name(const bs_model *m, int i)
{
    return bs_vars_name(all_params(m), (size_t)i);
}

int bs_model_parameter(const bs_model *m, const char *name, double *value)
{
    return bs_vars_get(all_params(m), name, value);
}

int bs_model_parameter_info(const bs_model *m, int i, double *value, double *min, double *max,
                            const char **unit, const char **doc)
{
    if (i < 0 || i >= bs_model_parameter_count(m))
        return -1;
    /* the model's own parameters come first and declare what they declare;
       a subsystem's ("car/c1") are listed after them, their ranges their own
       file's business */
    static const bs_param_info none = {NAN, NAN, NULL, NULL, {0, 0}, 0};
    const bs_param_info *info = i < m->diagram->n_params ? &m->param_info[i] : &none;
    if (value)
        bs_vars_get(all_params(m), bs_vars_name(all_params(m), (size_t)i), value);
    if (min)
        *min = info->min;
    if (max)
        *max = info->max;
    if (unit)
        *unit = info->unit;
    if (doc)
        *doc = info->doc;
    return 0;
}

const char *bs_model_block_type(const bs_model *m, const char *block)
{
    int i = bs_block_find(m, block);
    return i < 0 ? NULL : m->blocks[i].type->name;
}

static const bs_value *block_value(const bs_model *m, const char *block, const char *key,
                                   const bs_param_spec **spec)
{
    int i = bs_block_find(m, block);
    if (i < 0)
        return NULL;
    const bs_block *b = &m->blocks[i];
    for (int k = 0; k < b->n_params; k++)
        if (strcmp(b->type->params[k].name, key) == 0) {
            *spec = &b->type->params[k];
            return &b->params[k];
        }
    return NULL;
}

const double *bs_model_block_numbers(const bs_model *m, const char *block, const char *key,
                                     int *rows, int *cols)
{
    const bs_param_spec *sp;
    const bs_value *v = block_value(m, block, key, &sp);
    if (!v || sp->kind == BS_P_STRING || sp->kind == BS_P_STRINGS || v->n == 0)
        return NULL;
    if (rows)
        *rows = v->rows;
    if (cols)
        *cols = v->cols;
    return v->v;
}

const char *bs_model_block_text(const bs_model *m, const char *block, const char *key)
{
    const bs_param_spec *sp;
    const bs_value *v = block_value(m, block, key, &sp);
    return v && sp->kind == BS_P_STRING ? v->str : NULL;
}

int bs_model_block_port_count(const bs_model *m, int block, int output)
{
    return output ? m->blocks[block].n_out : m->blocks[block].n_in;
}

const char *bs_model_block_port_name(const bs_model *m, int block, int output, int port,
                                     char *buf, size_t size)
{
    return bs_block_port_name(&m->blocks[block], output, port, buf, size);
}

int bs_model_block_port_width(const bs_model *m, int block, int output, int port)
{
    const bs_block *b = &m->blocks[block];
    return output ? bs_out_width(b)[port] : bs_in_width(b)[port];
}

int bs_model_block_driver(const bs_model *m, int block, int port, int *driver_port)
{
    const bs_driver *d = &bs_drivers(&m->blocks[block])[port];
    if (driver_port)
        *driver_port = d->port;
    return d->block;
}

int bs_model_signal_label(const bs_model *m, const char *block, int k, char *buf, size_t size)
{
    int i = bs_block_find(m, block);
    if (i < 0 || !m->blocks[i].type->signal_label || size == 0)
        return -1;
    bs_ctx c = bs_block_static_ctx(&m->blocks[i]);
    return m->blocks[i].type->signal_label(&c, k, buf, size) == 0 ? 0 : -1;
}

int bs_model_eval(const bs_model *m, const char *text, double *value, bs_error *err)
{
    bs_expr_error e;
    if (bs_expr_eval(text, m->vars, value, &e) == 0)
        return 0;
    return bs_error_set(err, BS_E_MODEL, m->path, 0, 0, "'%s': %s (at character %d)", text,
                        e.message, e.offset + 1);
}

void bs_model_print_schedule(const bs_model *m, FILE *f)
{
    fprintf(f, "%d blocks, %d continuous states, %d signal values\n", m->n_blocks, m->nx,
            m->n_signals);
    for (int k = 0; k < m->n_blocks; k++) {
        const bs_block *b = &m->blocks[m->order[k]];
        fprintf(f, "%3d  %-20s %-18s", k + 1, b->name, b->type->name);
        for (int p = 0; p < b->n_in; p++) {
            char pb[16], qb[16];
            const bs_block *d = &m->blocks[bs_drivers(b)[p].block];
            fprintf(f, "%s%s<-%s.%s[%d]%s", p ? ", " : " in: ",
                    bs_block_port_name(b, 0, p, pb, sizeof pb), d->name,
                    bs_block_port_name(d, 1, bs_drivers(b)[p].port, qb, sizeof qb), bs_in_width(b)[p],
                    bs_feedthrough(b)[p] ? "" : " (no feedthrough)");
        }
        if (b->nx)
            fprintf(f, "  states: %d", b->nx);
        if (b->hybrid && b->hybrid->discrete)
            fprintf(f, "  sampled every %g s from %g", b->sample_period, b->hybrid->sample_offset);
        if (b->hybrid && b->hybrid->n_discrete)
            fprintf(f, "  discrete states: %d", b->hybrid->n_discrete);
        if (b->hybrid && b->hybrid->n_zc)
            fprintf(f, "  zero crossings: %d", b->hybrid->n_zc);
        fputc('\n', f);
    }
}
