/*
 * load_yaml.c -- YAML text -> diagram, by a streaming libyaml parse.
 *
 * How it works.  libyaml's event API hands over the file one event at a
 * time (a scalar, the start or end of a sequence or mapping, an alias);
 * read_node turns the events of one value into a node in the diagram's
 * arena, recursing into collections.  The children of the collections
 * being read wait on one shared stack and are copied into the arena when
 * their collection ends, so nothing is reallocated per node and no
 * libyaml document tree is ever built (that tree was 80 % of the memory
 * of a large model).  An anchor (&a) records its node; an alias (*a)
 * shares it, so aliases cost nothing -- but what they would expand to is
 * counted, and held against BS_MAX_ALIAS_EXPANSION, because later stages
 * walk the expanded values.
 *
 * The connections are most of a large model's text, and what the diagram
 * keeps of them is small (two texts a wire), so the top-level
 * `connections:` list is read entry by entry into a scratch arena, turned
 * into wires, and the scratch emptied; only anchored nodes (which a later
 * alias may name) are made in the diagram's own arena.
 *
 * What YAML allows but a model never needs is refused here with its
 * position: nesting deeper than BS_MAX_DEPTH (libyaml itself slows down
 * quadratically on deep flow nesting, so this also keeps hostile files
 * fast), tags (`!!int gain`), texts with a NUL byte, keys that are not
 * texts, more than one document, and files that are not regular files.
 *
 * Then index_model splits the root mapping into the diagram's sections,
 * checking their shape (every key known, blocks a mapping of named
 * mappings with a type, connections a list of {from, to}).  What the
 * values mean -- block types, parameters, expressions, ports -- is the
 * model stage's business.
 */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <yaml.h>

#include "base/expr.h"
#include "diagram/diagram.h"

#define BS_MAX_DEPTH 64                     /* nested lists and mappings   */
#define BS_MAX_ALIAS_EXPANSION 1000000      /* nodes that aliases bring in */
#define BS_MAX_MODEL_BYTES (1024.0 * 1024 * 1024)

typedef struct {
    char *name;                /* the anchor, malloc'd                      */
    const bs_node *node;       /* what it names                             */
    size_t size;               /* nodes in it, aliases expanded             */
} anchor;

typedef struct {
    bs_diagram *d;
    bs_arena *cur;             /* where nodes go: the diagram's, or scratch */
    bs_arena scratch;          /* one connection entry at a time            */
    yaml_parser_t parser;
    uint16_t file;             /* its source: index in d->files             */
    int stream;                /* stream the top-level connections into d   */
    const char *text;          /* the text, when parsing from memory        */
    size_t text_length;        /* its bytes                                 */
    bs_error *err;
    anchor *anchors;
    int n_anchors, cap_anchors;
    const bs_node **stack;     /* children of the collections being read    */
    size_t top, cap;
    size_t expanded;           /* nodes brought in by aliases               */
} reader;

/* ---- Errors ---------------------------------------------------------------- */

static int reader_error(reader *r, const yaml_mark_t *mk, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int reader_error(reader *r, const yaml_mark_t *mk, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    bs_error_setv(r->err, BS_E_MODEL, r->d->files[r->file], (int)mk->line + 1,
                  (int)mk->column + 1, fmt, ap);
    va_end(ap);
    bs_diagram_explain(r->d, r->file, r->err);
    return BS_E_MODEL;
}

static int nomem(reader *r)
{
    return bs_error_set(r->err, BS_E_NOMEM, r->d->files[r->file], 0, 0, "out of memory");
}

/* The line `line` (0-based) of the text being read, into buf. */
static void source_line(reader *r, size_t line, char *buf, size_t size)
{
    buf[0] = 0;
    FILE *f = r->text ? NULL : fopen(r->d->files[r->file], "rb");
    if (!r->text && !f)
        return;
    size_t at = 0, n = 0;       /* at: the offset into r->text */
    for (size_t skipped = 0; skipped < line;) {
        int c = r->text ? (at < r->text_length ? (unsigned char)r->text[at++] : EOF) : fgetc(f);
        if (c == EOF)
            break;
        skipped += c == '\n';
    }
    while (n + 1 < size) {
        int c = r->text ? (at < r->text_length ? (unsigned char)r->text[at++] : EOF) : fgetc(f);
        if (c == EOF || c == 0 || c == '\n')
            break;
        buf[n++] = (char)c;
    }
    buf[n] = 0;
    if (f)
        fclose(f);
}

/* libyaml's own words, with a hint where its words are cryptic. */
static int syntax_error(reader *r)
{
    const yaml_parser_t *p = &r->parser;
    if (p->error == YAML_MEMORY_ERROR)
        return nomem(r);
    const yaml_mark_t *mk = &p->problem_mark;
    char line[512], hint[200] = "";
    source_line(r, mk->line, line, sizeof line);
    size_t indent = strspn(line, " \t");
    if (memchr(line, '\t', indent) || (mk->column < strlen(line) && line[mk->column] == '\t'))
        snprintf(hint, sizeof hint, " (YAML forbids tabs for indentation: indent with spaces)");
    else if (p->problem && (strstr(p->problem, "did not find expected key") ||
                            strstr(p->problem, "mapping values are not allowed")))
        snprintf(hint, sizeof hint, " (is this line indented like the keys it belongs with?)");
    return reader_error(r, mk, "YAML syntax error: %s%s%s%s", p->problem ? p->problem : "?",
                        p->context ? " " : "", p->context ? p->context : "", hint);
}

static int next_event(reader *r, yaml_event_t *ev)
{
    if (!yaml_parser_parse(&r->parser, ev))
        return syntax_error(r);
    return 0;
}

/* ---- Nodes ----------------------------------------------------------------- */

static bs_node *new_node(reader *r, const yaml_mark_t *mk, int kind, int quoted)
{
    bs_node *n = bs_arena_alloc(r->cur, sizeof *n);
    if (!n)
        return NULL;
    n->line = (uint32_t)mk->line + 1;
    n->packed = bs_node_pack((uint32_t)mk->column + 1, r->file, kind, quoted);
    return n;
}

static int push(reader *r, const bs_node *n)
{
    if (r->top == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 256;
        const bs_node **s = realloc(r->stack, cap * sizeof *s);
        if (!s)
            return nomem(r);
        r->stack = s;
        r->cap = cap;
    }
    r->stack[r->top++] = n;
    return 0;
}

/* Tags are a YAML feature a model has no use for; `!!str` and friends
   would silently change nothing, `!!int gain` would look meaningful. */
static int check_tag(reader *r, const yaml_char_t *tag, const yaml_mark_t *mk)
{
    if (!tag)
        return 0;
    const char *t = (const char *)tag, *core = "tag:yaml.org,2002:";
    int shorthand = strncmp(t, core, strlen(core)) == 0;  /* as written: !!int */
    return reader_error(r, mk, "YAML tags such as '%s%.60s' are not used in models: write the "
                        "value alone", shorthand ? "!!" : "", shorthand ? t + strlen(core) : t);
}

static int add_anchor(reader *r, const yaml_char_t *name, const bs_node *n, size_t size,
                      const yaml_mark_t *mk)
{
    if (!name)
        return 0;
    for (int i = 0; i < r->n_anchors; i++)  /* a redefinition wins, as in YAML */
        if (strcmp(r->anchors[i].name, (const char *)name) == 0) {
            r->anchors[i].node = n;
            r->anchors[i].size = size;
            return 0;
        }
    if (r->n_anchors == r->cap_anchors) {
        int cap = r->cap_anchors ? 2 * r->cap_anchors : 16;
        anchor *a = realloc(r->anchors, (size_t)cap * sizeof *a);
        if (!a)
            return nomem(r);
        r->anchors = a;
        r->cap_anchors = cap;
    }
    char *copy = strdup((const char *)name);
    if (!copy)
        return nomem(r);
    r->anchors[r->n_anchors++] = (anchor){copy, n, size};
    (void)mk;
    return 0;
}

static int read_node(reader *r, yaml_event_t *ev, int depth, const bs_node **out,
                     size_t *size);

typedef struct {
    bs_dwire **wires;          /* where wires go: an array that grows       */
    int *count, *cap;
} wire_sink;
static int add_connection(bs_diagram *d, const bs_node *entry, int copy, const wire_sink *to,
                          bs_error *err);
static int read_connections(reader *r, const yaml_event_t *start, const bs_node **out);

/* The children of a list or map, up to its end event, onto the stack.
   In the root mapping, a `connections:` list is streamed (see the top). */
static int read_children(reader *r, yaml_event_type_t end, int depth, size_t *size)
{
    size_t base = r->top;
    int root_map = depth == 0 && end == YAML_MAPPING_END_EVENT && r->stream;
    for (;;) {
        yaml_event_t ev;
        if (next_event(r, &ev))
            return BS_E_MODEL;
        if (ev.type == end) {
            yaml_event_delete(&ev);
            return 0;
        }
        const bs_node *child;
        size_t child_size = 1;
        int rc;
        int is_value = (r->top - base) % 2 == 1;
        const char *key = root_map && is_value ? bs_node_text(r->stack[r->top - 1]) : NULL;
        if (key && strcmp(key, "connections") == 0 && ev.type == YAML_SEQUENCE_START_EVENT &&
            !ev.data.sequence_start.anchor && ev.data.sequence_start.implicit)
            rc = read_connections(r, &ev, &child);
        else
            rc = read_node(r, &ev, depth + 1, &child, &child_size);
        yaml_event_delete(&ev);
        if (rc || (rc = push(r, child)) != 0)
            return rc;
        *size += child_size;
    }
}

/* The node whose first event is ev (which the caller deletes). */
static int read_node(reader *r, yaml_event_t *ev, int depth, const bs_node **out, size_t *size)
{
    const yaml_mark_t *mk = &ev->start_mark;
    *size = 1;
    if (ev->type == YAML_ALIAS_EVENT) {
        const char *name = (const char *)ev->data.alias.anchor;
        for (int i = r->n_anchors - 1; i >= 0; i--)
            if (strcmp(r->anchors[i].name, name) == 0) {
                *out = r->anchors[i].node;
                *size = r->anchors[i].size;
                r->expanded += *size;
                if (r->expanded > BS_MAX_ALIAS_EXPANSION)
                    return reader_error(r, mk, "aliases expand the model to more than %d "
                                        "values (here '*%.60s'): write such a model out, or "
                                        "build it from C", BS_MAX_ALIAS_EXPANSION, name);
                return 0;
            }
        return reader_error(r, mk, "undefined alias '*%.60s' (no '&%.60s' before it)", name,
                            name);
    }
    if (depth > BS_MAX_DEPTH)
        return reader_error(r, mk, "lists and mappings nested more than %d deep",
                            BS_MAX_DEPTH);
    bs_node *n;
    const yaml_char_t *anchor_name;
    if (ev->type == YAML_SCALAR_EVENT) {
        size_t len = ev->data.scalar.length;
        const char *text = (const char *)ev->data.scalar.value;
        int quoted = ev->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
                     ev->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
        if (!ev->data.scalar.plain_implicit && !ev->data.scalar.quoted_implicit &&
            check_tag(r, ev->data.scalar.tag, mk))
            return BS_E_MODEL;
        if (memchr(text, 0, len))
            return reader_error(r, mk, "a text with a NUL byte (\\0) in it");
        if (len > UINT32_MAX - 1)
            return reader_error(r, mk, "a text of more than 4 GiB");
        bs_arena *was = r->cur;
        if (ev->data.scalar.anchor)  /* an alias may name it after the scratch is gone */
            r->cur = &r->d->arena;
        if (!(n = new_node(r, mk, BS_NODE_TEXT, quoted)) ||
            !(n->u.text = bs_arena_strndup(r->cur, text, len))) {
            r->cur = was;
            return nomem(r);
        }
        r->cur = was;
        anchor_name = ev->data.scalar.anchor;
    } else if (ev->type == YAML_SEQUENCE_START_EVENT || ev->type == YAML_MAPPING_START_EVENT) {
        int map = ev->type == YAML_MAPPING_START_EVENT;
        const yaml_char_t *tag = map ? ev->data.mapping_start.tag : ev->data.sequence_start.tag;
        int implicit = map ? ev->data.mapping_start.implicit : ev->data.sequence_start.implicit;
        if (!implicit && check_tag(r, tag, mk))
            return BS_E_MODEL;
        anchor_name = map ? ev->data.mapping_start.anchor : ev->data.sequence_start.anchor;
        char *anchor_copy = anchor_name ? strdup((const char *)anchor_name) : NULL;
        if (anchor_name && !anchor_copy)
            return nomem(r);
        bs_arena *was = r->cur;
        if (anchor_name)             /* an alias may name it after the scratch is gone */
            r->cur = &r->d->arena;
        size_t base = r->top;
        int rc = read_children(r, map ? YAML_MAPPING_END_EVENT : YAML_SEQUENCE_END_EVENT,
                               depth, size);
        size_t count = r->top - base;
        if (rc == 0 && count > UINT32_MAX)
            rc = reader_error(r, mk, "a list or mapping of more than 4e9 entries");
        for (size_t k = base; rc == 0 && map && k < r->top; k += 2)
            if (bs_node_kind(r->stack[k]) != BS_NODE_TEXT) {
                rc = bs_node_error(r->d, r->stack[k], r->err, "a key must be a name, not a %s",
                                   bs_node_kind(r->stack[k]) == BS_NODE_LIST ? "list"
                                                                              : "mapping");
            }
        if (rc == 0 && !(n = new_node(r, mk, map ? BS_NODE_MAP : BS_NODE_LIST, 0)))
            rc = nomem(r);
        if (rc == 0) {
            size_t *items = bs_arena_alloc(r->cur, bs_node_array_bytes(count, sizeof *r->stack));
            if (!items)
                rc = nomem(r);
            else {
                items[0] = map ? count / 2 : count;
                if (count)
                    memcpy(items + 1, r->stack + base, count * sizeof *r->stack);
                n->u.items = (const bs_node *const *)(items + 1);
            }
        }
        r->top = base;
        r->cur = was;
        if (rc == 0 && anchor_copy)
            rc = add_anchor(r, (const yaml_char_t *)anchor_copy, n, *size, mk);
        free(anchor_copy);
        if (rc)
            return rc;
        *out = n;
        return 0;
    } else {
        return reader_error(r, mk, "unexpected YAML event");
    }
    if (add_anchor(r, anchor_name, n, *size, mk))
        return BS_E_MODEL;
    *out = n;
    return 0;
}

/* The top-level connections list, entry by entry through the scratch
   arena; what stands for it in the root mapping is an empty list node
   marked as streamed (d->streamed). */
static int read_connections(reader *r, const yaml_event_t *start, const bs_node **out)
{
    bs_node *placeholder = new_node(r, &start->start_mark, BS_NODE_LIST, 0);
    size_t *none = bs_arena_alloc(r->cur, sizeof *none);
    if (!placeholder || !none)
        return nomem(r);
    placeholder->u.items = (const bs_node *const *)(none + 1); /* count 0 */
    r->d->streamed = placeholder;
    for (;;) {
        yaml_event_t ev;
        if (next_event(r, &ev))
            return BS_E_MODEL;
        if (ev.type == YAML_SEQUENCE_END_EVENT) {
            yaml_event_delete(&ev);
            break;
        }
        const bs_node *entry;
        size_t size;
        r->cur = &r->scratch;
        int rc = read_node(r, &ev, 2, &entry, &size);
        yaml_event_delete(&ev);
        wire_sink sink = {&r->d->wires, &r->d->n_wires, &r->d->cap_wires};
        if (rc == 0)
            rc = add_connection(r->d, entry, 1, &sink, r->err);
        r->cur = &r->d->arena;
        bs_arena_reset(&r->scratch);
        if (rc)
            return rc;
    }
    *out = placeholder;
    return 0;
}

/* ---- Documents --------------------------------------------------------------- */

static void reader_free(reader *r)
{
    yaml_parser_delete(&r->parser);
    bs_arena_free(&r->scratch);
    for (int i = 0; i < r->n_anchors; i++)
        free(r->anchors[i].name);
    free(r->anchors);
    free(r->stack);
}

/* The stream's one document: its root node, or NULL for an empty one. */
static int read_document(reader *r, const bs_node **root)
{
    yaml_event_t ev;
    *root = NULL;
    if (next_event(r, &ev))
        return BS_E_MODEL;
    yaml_event_type_t type = ev.type;
    yaml_event_delete(&ev);
    if (type != YAML_STREAM_START_EVENT)
        return reader_error(r, &r->parser.mark, "not a YAML stream");
    int documents = 0;
    for (;;) {
        if (next_event(r, &ev))
            return BS_E_MODEL;
        if (ev.type == YAML_STREAM_END_EVENT) {
            yaml_event_delete(&ev);
            return 0;
        }
        yaml_event_delete(&ev);       /* a DOCUMENT_START */
        yaml_event_t first;
        if (next_event(r, &first))
            return BS_E_MODEL;
        const bs_node *node;
        size_t size;
        int rc = read_node(r, &first, 0, &node, &size);
        yaml_mark_t mk = first.start_mark;
        yaml_event_delete(&first);
        if (rc)
            return rc;
        /* a trailing "---" alone is an empty second document: fine */
        int empty = bs_node_kind(node) == BS_NODE_TEXT && node->u.text[0] == 0 && !bs_node_quoted(node);
        if (documents++ == 0)
            *root = empty && r->text == NULL ? NULL : node;
        else if (!empty)
            return reader_error(r, &mk, "a model file holds one YAML document; this is a "
                                "second one");
        if (next_event(r, &ev))       /* DOCUMENT_END */
            return BS_E_MODEL;
        yaml_event_delete(&ev);
    }
}

/* ---- The model's sections ------------------------------------------------------ */

int bs_yaml_check_keys(const bs_diagram *d, const bs_node *map, const char *const *allowed,
                       const char *what, bs_error *err)
{
    size_t n_allowed = 0;
    while (allowed[n_allowed])
        n_allowed++;
    for (uint32_t i = 0; i < bs_node_count(map); i++) {
        const bs_node *kn = map->u.pairs[i].key;
        const char *k = kn->u.text;
        int known = 0;
        for (size_t a = 0; a < n_allowed && !known; a++)
            known = strcmp(allowed[a], k) == 0;
        if (!known) {
            const char *near = bs_closest_name(k, allowed, n_allowed);
            if (near)
                return bs_node_error(d, kn, err, "%s: unknown key '%s' (did you mean '%s'?)",
                                     what, k, near);
            char list[512] = "";
            for (size_t a = 0; a < n_allowed; a++) {
                size_t len = strlen(list);
                snprintf(list + len, sizeof list - len, "%s%s", a ? ", " : "", allowed[a]);
            }
            return bs_node_error(d, kn, err, "%s: unknown key '%s' (expected one of: %s)",
                                 what, k, list);
        }
    }
    return 0;
}

/* A section's value: NULL when absent or YAML's null (`parameters:` alone). */
static const bs_node *section(const bs_node *root, const char *key)
{
    const bs_node *n = bs_node_lookup(root, key);
    return bs_node_is_null(n) ? NULL : n;
}

int bs_yaml_valid_name(const char *s)
{
    if (!(isalpha((unsigned char)*s) || *s == '_'))
        return 0;
    for (; *s; s++)
        if (!(isalnum((unsigned char)*s) || *s == '_'))
            return 0;
    return 1;
}

int bs_yaml_check_parameters(const bs_diagram *d, const bs_node *n, const char *what,
                             bs_error *err)
{
    if (bs_node_kind(n) != BS_NODE_MAP)
        return bs_node_error(d, n, err, "%s: expected a mapping of name: value", what);
    for (uint32_t i = 0; i < bs_node_count(n); i++) {
        const bs_node *kn = n->u.pairs[i].key;
        if (!bs_yaml_valid_name(kn->u.text))
            return bs_node_error(d, kn, err, "%s: '%s' is not a valid name (letters, "
                                 "digits and _, not starting with a digit)", what, kn->u.text);
    }
    return 0;
}

static int index_parameters(bs_diagram *d, const bs_node *n, bs_error *err)
{
    if (!n)
        return 0;
    if (bs_yaml_check_parameters(d, n, "parameters", err))
        return BS_E_MODEL;
    d->params = n->u.pairs;
    d->n_params = (int)bs_node_count(n);
    return 0;
}

/* Is this type one of the diagram's own (subsystem, inport, outport),
   which the diagram stage flattens away?  One character is enough to
   rule most types out: this runs once per block of a large model. */
static int structural_type(const bs_node *type)
{
    const char *t = bs_node_text(type);
    return t && (t[0] == 's' || t[0] == 'i' || t[0] == 'o') &&
           (!strcmp(t, "subsystem") || !strcmp(t, "inport") || !strcmp(t, "outport"));
}

/* A blocks mapping's shape; returns 1 (not an error) when a block is
   structural, so that the caller knows to flatten. */
int bs_yaml_check_blocks(const bs_diagram *d, const bs_node *n, const char *what,
                         bs_error *err)
{
    if (bs_node_kind(n) != BS_NODE_MAP)
        return bs_node_error(d, n, err, "%s: expected a mapping of name: {type: ..., ...}",
                             what);
    int structural = 0;
    for (uint32_t i = 0; i < bs_node_count(n); i++) {
        const bs_node *kn = n->u.pairs[i].key, *vn = n->u.pairs[i].value;
        const char *name = kn->u.text;
        if (!bs_yaml_valid_name(name))
            return bs_node_error(d, kn, err, "%s: '%s' is not a valid block name "
                                 "(letters, digits and _, not starting with a digit)", what,
                                 name);
        if (bs_node_kind(vn) != BS_NODE_MAP)
            return bs_node_error(d, bs_node_is_null(vn) ? kn : vn, err,
                                 "block '%s': expected a mapping with a 'type' key", name);
        const bs_node *type = bs_node_lookup(vn, "type");
        if (!type)
            return bs_node_error(d, kn, err, "block '%s': missing 'type'", name);
        structural |= structural_type(type);
    }
    return structural;
}

static int index_blocks(bs_diagram *d, const bs_node *n, bs_error *err)
{
    if (!n)
        return bs_error_set(err, BS_E_MODEL, d->files[0], 0, 0,
                            "the model has no 'blocks' section");
    int rc = bs_yaml_check_blocks(d, n, "blocks", err);
    if (rc < 0)
        return rc;
    d->structural = rc;
    d->blocks_node = n;
    d->blocks = bs_node_pairs(n);
    d->n_blocks = (int)bs_node_count(n);
    d->cap_blocks = 0; /* the map's own pairs: a C call that adds a block copies them */
    return 0;
}

static const char *const wire_keys[] = {"from", "to", NULL};

/* A text node, in the diagram's arena when it may be in a scratch one. */
static const bs_node *keep(bs_diagram *d, const bs_node *n, int copy)
{
    if (!copy)
        return n;
    bs_node *k = bs_arena_alloc(&d->arena, sizeof *k);
    if (!k || !(k->u.text = bs_arena_strdup(&d->arena, n->u.text)))
        return NULL;
    k->line = n->line;
    k->packed = n->packed;
    return k;
}

/* Append a wire to a growing array; 0 or -1 (out of memory). */
static int append_wire(const wire_sink *to, const bs_node *from, const bs_node *dst)
{
    if (*to->count == *to->cap) {
        int cap = *to->cap ? *to->cap + *to->cap / 2 : 64;
        bs_dwire *w = realloc(*to->wires, (size_t)cap * sizeof *w);
        if (!w)
            return -1;
        *to->wires = w;
        *to->cap = cap;
    }
    (*to->wires)[(*to->count)++] = (bs_dwire){from, dst};
    return 0;
}

/* One entry of `connections:`, {from: a, to: b} or {from: a, to: [b, c]},
   as wires; copy: the entry's nodes are in a scratch arena. */
static int add_connection(bs_diagram *d, const bs_node *w, int copy, const wire_sink *sink,
                          bs_error *err)
{
    if (bs_node_kind(w) != BS_NODE_MAP)
        return bs_node_error(d, w, err, "connections: expected {from: block, to: block}");
    if (bs_yaml_check_keys(d, w, wire_keys, "connection", err))
        return BS_E_MODEL;
    const bs_node *from = bs_node_lookup(w, "from"), *to = bs_node_lookup(w, "to");
    if (!from || !to)
        return bs_node_error(d, w, err, "connection: needs both 'from' and 'to'");
    if (bs_node_kind(from) != BS_NODE_TEXT || from->u.text[0] == 0)
        return bs_node_error(d, from, err, "connections: expected 'block' or 'block.port'");
    if (bs_node_kind(to) == BS_NODE_LIST && bs_node_count(to) == 0)
        return bs_node_error(d, to, err, "connection: 'to' is an empty list");
    if (!(from = keep(d, from, copy)))
        return bs_error_set(err, BS_E_NOMEM, d->files[0], 0, 0, "out of memory");
    uint32_t n_to = bs_node_kind(to) == BS_NODE_LIST ? bs_node_count(to) : 1;
    for (uint32_t k = 0; k < n_to; k++) {
        const bs_node *tn = bs_node_kind(to) == BS_NODE_LIST ? to->u.items[k] : to;
        if (bs_node_kind(tn) != BS_NODE_TEXT || tn->u.text[0] == 0)
            return bs_node_error(d, tn, err, "connections: expected 'block' or 'block.port'");
        if (!(tn = keep(d, tn, copy)) || append_wire(sink, from, tn))
            return bs_error_set(err, BS_E_NOMEM, d->files[0], 0, 0, "out of memory");
    }
    return 0;
}

int bs_yaml_read_wires(bs_diagram *d, const bs_node *n, bs_dwire **wires, int *count,
                       int *cap, bs_error *err)
{
    if (bs_node_kind(n) != BS_NODE_LIST)
        return bs_node_error(d, n, err, "connections: expected a list of {from: ..., to: ...}");
    wire_sink sink = {wires, count, cap};
    for (uint32_t i = 0; i < bs_node_count(n); i++)
        if (add_connection(d, n->u.items[i], 0, &sink, err))
            return err->code ? err->code : BS_E_MODEL;
    return 0;
}

static int index_connections(bs_diagram *d, const bs_node *n, bs_error *err)
{
    if (!n || n == d->streamed)
        return 0;
    return bs_yaml_read_wires(d, n, &d->wires, &d->n_wires, &d->cap_wires, err);
}

static const char *const top_keys[] = {"title", "description", "parameters", "simulation",
                                       "blocks", "connections", NULL};

static int index_model(bs_diagram *d, const bs_node *root, bs_error *err)
{
    if (!root)
        return bs_error_set(err, BS_E_MODEL, d->files[0], 0, 0, "the model file is empty");
    if (bs_node_kind(root) != BS_NODE_MAP)
        return bs_node_error(d, root, err, "expected a mapping with 'blocks' and 'connections'");
    const bs_node *swap = bs_node_lookup(root, "swap");
    if (swap)
        return bs_node_error(d, swap, err, "this is a swap file, not a model: it edits a "
                             "model, applied to the model when that is loaded");
    if (bs_yaml_check_keys(d, root, top_keys, "model", err))
        return BS_E_MODEL;
    for (uint32_t i = 0; i < bs_node_count(root); i++)
        for (uint32_t j = 0; j < i; j++)
            if (strcmp(root->u.pairs[i].key->u.text, root->u.pairs[j].key->u.text) == 0)
                return bs_node_error(d, root->u.pairs[i].key, err, "model: key '%s' given "
                                     "twice", root->u.pairs[i].key->u.text);
    const char *text_keys[] = {"title", "description"};
    for (int i = 0; i < 2; i++) {
        const bs_node *t = section(root, text_keys[i]);
        if (t && bs_node_kind(t) != BS_NODE_TEXT)
            return bs_node_error(d, t, err, "%s: expected a text, not a %s", text_keys[i],
                                 bs_node_kind(t) == BS_NODE_LIST ? "list" : "mapping");
        if (i == 0)
            d->title = t;
        else
            d->description = t;
    }
    const bs_node *sim = section(root, "simulation");
    if (sim && bs_node_kind(sim) != BS_NODE_MAP)
        return bs_node_error(d, sim, err, "simulation: expected a mapping");
    d->sim_node = sim;
    if (sim) {
        d->sim = sim->u.pairs;
        d->n_sim = (int)bs_node_count(sim);
    }
    if (index_parameters(d, section(root, "parameters"), err) ||
        index_blocks(d, bs_node_lookup(root, "blocks"), err) ||
        index_connections(d, section(root, "connections"), err))
        return BS_E_MODEL;
    d->cap_params = d->cap_sim = 0;
    return 0;
}


/* ---- Entry points ------------------------------------------------------------- */

int bs_yaml_load_model(bs_diagram *d, const char *path, bs_error *err)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return bs_error_set(err, BS_E_IO, path, 0, 0, "cannot open: %s", strerror(errno));
    if (S_ISDIR(st.st_mode))
        return bs_error_set(err, BS_E_IO, path, 0, 0, "is a directory, not a model file");
    if (!S_ISREG(st.st_mode))
        return bs_error_set(err, BS_E_IO, path, 0, 0, "is not a regular file (a %s): a model "
                            "is read from a file", S_ISFIFO(st.st_mode) ? "pipe"
                                                  : S_ISCHR(st.st_mode) ? "device"
                                                  : S_ISSOCK(st.st_mode) ? "socket" : "special file");
    if ((double)st.st_size > BS_MAX_MODEL_BYTES)
        return bs_error_set(err, BS_E_MODEL, path, 0, 0, "is %.1f GiB: model files are limited "
                            "to 1 GiB", (double)st.st_size / (1024.0 * 1024 * 1024));
    FILE *f = fopen(path, "rb");
    if (!f)
        return bs_error_set(err, BS_E_IO, path, 0, 0, "cannot open: %s", strerror(errno));
    reader r = {.d = d, .cur = &d->arena, .file = 0, .stream = 1, .err = err};
    if (!yaml_parser_initialize(&r.parser)) {
        fclose(f);
        return bs_error_set(err, BS_E_NOMEM, path, 0, 0, "out of memory");
    }
    yaml_parser_set_input_file(&r.parser, f);
    const bs_node *root;
    int rc = read_document(&r, &root);
    reader_free(&r);
    fclose(f);
    return rc ? rc : index_model(d, root, err);
}

int bs_yaml_load_model_text(bs_diagram *d, const char *text, size_t length, bs_error *err)
{
    if ((double)length > BS_MAX_MODEL_BYTES)
        return bs_error_set(err, BS_E_MODEL, d->files[0], 0, 0, "a model text of %.1f GiB: "
                            "models are limited to 1 GiB", (double)length / (1024.0 * 1024 * 1024));
    reader r = {.d = d, .cur = &d->arena, .file = 0, .text = text, .text_length = length,
                .stream = 1, .err = err};
    if (!yaml_parser_initialize(&r.parser))
        return bs_error_set(err, BS_E_NOMEM, d->files[0], 0, 0, "out of memory");
    yaml_parser_set_input_string(&r.parser, (const unsigned char *)text, length);
    const bs_node *root;
    int rc = read_document(&r, &root);
    reader_free(&r);
    if (rc == 0 && root && bs_node_kind(root) == BS_NODE_TEXT && !root->u.text[0] &&
        !bs_node_quoted(root))
        root = NULL;                   /* an empty document: as from a file */
    return rc ? rc : index_model(d, root, err);
}

/* A file's errors before any of its text is read: at the node that names
   it (at, in the including source), else at the file itself. */
static int file_error(bs_diagram *d, int source, const char *fmt, const char *detail,
                      bs_error *err)
{
    const bs_node *at = d->sources ? d->sources[source].at : NULL;
    if (at)
        return bs_node_error(d, at, err, fmt, d->files[source], detail);
    bs_error_set(err, BS_E_MODEL, d->files[source], 0, 0, fmt, d->files[source], detail);
    return BS_E_MODEL;
}

int bs_yaml_read_file(bs_diagram *d, int source, const bs_node **root, bs_error *err)
{
    const char *path = d->files[source];
    struct stat st;
    *root = NULL;
    if (stat(path, &st) != 0)
        return file_error(d, source, "cannot read '%s': %s", strerror(errno), err);
    if (!S_ISREG(st.st_mode))
        return file_error(d, source, "cannot read '%s': %s", S_ISDIR(st.st_mode)
                          ? "it is a directory" : "it is not a regular file", err);
    if ((double)st.st_size > BS_MAX_MODEL_BYTES)
        return file_error(d, source, "cannot read '%s': %s", "model files are limited to "
                          "1 GiB", err);
    FILE *f = fopen(path, "rb");
    if (!f)
        return file_error(d, source, "cannot read '%s': %s", strerror(errno), err);
    reader r = {.d = d, .cur = &d->arena, .file = (uint16_t)source, .err = err};
    if (!yaml_parser_initialize(&r.parser)) {
        fclose(f);
        return bs_error_set(err, BS_E_NOMEM, path, 0, 0, "out of memory");
    }
    yaml_parser_set_input_file(&r.parser, f);
    int rc = read_document(&r, root);
    reader_free(&r);
    fclose(f);
    return rc;
}

const bs_node *bs_yaml_parse_value(bs_diagram *d, const char *text, bs_error *err)
{
    reader r = {.d = d, .cur = &d->arena, .file = 0, .text = text, .text_length = strlen(text),
                .err = err};
    if (!yaml_parser_initialize(&r.parser)) {
        bs_error_set(err, BS_E_NOMEM, d->files[0], 0, 0, "out of memory");
        return NULL;
    }
    yaml_parser_set_input_string(&r.parser, (const unsigned char *)text, strlen(text));
    const bs_node *root = NULL;
    int rc = read_document(&r, &root);
    reader_free(&r);
    if (rc == 0 && !root)
        rc = bs_error_set(err, BS_E_MODEL, d->files[0], 0, 0, "an empty value");
    return rc ? NULL : root;
}
