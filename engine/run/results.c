/*
 * results.c -- what a run leaves in memory: its status, the values its
 * blocks reported, the tables its sinks recorded, the files it wrote, the
 * warnings it gave.
 *
 * Values arrive as (block, signal, key, value) from bs_report, in any
 * order.  Each gets a block group (found through a per-block slot, so no
 * name is compared) and a signal group within it (the previous signal is
 * tried first: blocks report a signal's keys together).  bs_results_seal,
 * at the end of the run, sorts the values by (block group, signal group,
 * arrival) -- a block-wide group (signal NULL) first -- so that the
 * accessors hand out contiguous runs without any scan.  Texts live in
 * the results' arena; table data is one malloc per table.
 */
#include <stdlib.h>
#include <string.h>

#include "base/memory.h"
#include "run/run.h"

typedef struct {
    int block_group, signal_group; /* sort keys                              */
    long seq;                  /* arrival order                              */
    const char *key;
    double value;
} entry;

typedef struct {
    int block_group;           /* its block's group                          */
    const char *signal;        /* NULL: block-wide values                    */
    int first, n;              /* its entries, after sealing                 */
} signal_group;

typedef struct {
    const char *block, *type;
    int *signals;              /* its signal groups, in arrival order        */
    int n_signals, cap_signals;
    int first_signal;          /* after sealing: the index of its first      */
    int first_file, n_files;   /* after sealing: its files in by_group_files  */
} block_group;

typedef struct {
    const char *block, *path;
    int block_index;           /* in the model (-1: not known)               */
} written;

struct bs_table {
    bs_results *owner;         /* the results that hold it (its texts' arena) */
    const char *block, *type;  /* who recorded it                            */
    const char *file;          /* its file name                              */
    int columns;
    long rows, capacity;
    const char **labels, **units;
    double *data;              /* capacity x columns, row-major (malloc'd)   */
    unsigned formats;          /* BS_TABLE_* bits its block chose; 0: the run's */
};

struct bs_results {
    bs_arena arena;            /* texts and small records                    */
    int *slot_of_block;        /* model block index -> block group + 1       */
    int n_model_blocks;
    block_group *blocks;
    int n_blocks, cap_blocks;
    signal_group *signals;
    int n_signals, cap_signals;
    int *sorted_signals;       /* after sealing: signal groups by block      */
    entry *entries;
    long n_entries, cap_entries;
    written *files;
    int n_files, cap_files;
    int *by_group_files;       /* after sealing: file indices, block by block */
    bs_error *warnings;
    int n_warnings, cap_warnings;
    bs_table **tables;
    int n_tables, cap_tables;
    int partial;               /* the run did not complete                   */
    double t_end;              /* last time computed                         */
    bs_solver_stats stats;     /* CVODE's counters                           */
    bs_event *events;          /* the event log                              */
    long n_events, cap_events;
    const char **event_block;  /* model block index -> its name, copied once */
    const char *stopped_by;    /* the block that ended the run, or NULL      */
    double stop_t;             /* ... and when                               */
};

static int grow(void **array, int *cap, int n, size_t size)
{
    if (n < *cap)
        return 0;
    int c = *cap ? 2 * *cap : 8;
    void *a = realloc(*array, (size_t)c * size);
    if (!a)
        return -1;
    *array = a;
    *cap = c;
    return 0;
}

bs_results *bs_results_new(int n_blocks)
{
    bs_results *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->n_model_blocks = n_blocks;
    r->slot_of_block = calloc((size_t)n_blocks + 1, sizeof *r->slot_of_block);
    if (!r->slot_of_block) {
        free(r);
        return NULL;
    }
    return r;
}

void bs_results_free(bs_results *r)
{
    if (!r)
        return;
    for (int i = 0; i < r->n_blocks; i++)
        free(r->blocks[i].signals);
    for (int i = 0; i < r->n_tables; i++)
        free(r->tables[i]->data);
    free(r->tables);
    free(r->blocks);
    free(r->signals);
    free(r->sorted_signals);
    free(r->entries);
    free(r->files);
    free(r->by_group_files);
    free(r->warnings);
    free(r->events);
    free(r->event_block);
    free(r->slot_of_block);
    bs_arena_free(&r->arena);
    free(r);
}

/* ---- Recording ------------------------------------------------------------------ */

static int block_group_of(bs_results *r, const bs_block *b, int index)
{
    if (index >= 0 && index < r->n_model_blocks && r->slot_of_block[index])
        return r->slot_of_block[index] - 1;
    if (grow((void **)&r->blocks, &r->cap_blocks, r->n_blocks, sizeof *r->blocks))
        return -1;
    block_group *g = &r->blocks[r->n_blocks];
    memset(g, 0, sizeof *g);
    if (!(g->block = bs_arena_strdup(&r->arena, b->name)) ||
        !(g->type = bs_arena_strdup(&r->arena, b->type->name)))
        return -1;
    if (index >= 0 && index < r->n_model_blocks)
        r->slot_of_block[index] = r->n_blocks + 1;
    return r->n_blocks++;
}

static int same_signal(const char *a, const char *b)
{
    return a == b || (a && b && strcmp(a, b) == 0);
}

static int signal_group_of(bs_results *r, int bg, const char *signal)
{
    block_group *g = &r->blocks[bg];
    if (g->n_signals && same_signal(r->signals[g->signals[g->n_signals - 1]].signal, signal))
        return g->signals[g->n_signals - 1];
    for (int i = 0; i < g->n_signals; i++)
        if (same_signal(r->signals[g->signals[i]].signal, signal))
            return g->signals[i];
    if (grow((void **)&r->signals, &r->cap_signals, r->n_signals, sizeof *r->signals) ||
        grow((void **)&g->signals, &g->cap_signals, g->n_signals, sizeof *g->signals))
        return -1;
    signal_group *s = &r->signals[r->n_signals];
    s->block_group = bg;
    s->signal = signal ? bs_arena_strdup(&r->arena, signal) : NULL;
    s->first = s->n = 0;
    if (signal && !s->signal)
        return -1;
    g->signals[g->n_signals++] = r->n_signals;
    return r->n_signals++;
}

int bs_results_add(bs_results *r, const bs_block *b, int block_index, const char *signal,
                   const char *key, double value)
{
    int bg = block_group_of(r, b, block_index);
    int sg = bg < 0 ? -1 : signal_group_of(r, bg, signal);
    if (sg < 0)
        return BS_E_NOMEM;
    if (r->n_entries == r->cap_entries) {
        long cap = r->cap_entries ? 2 * r->cap_entries : 64;
        entry *e = realloc(r->entries, (size_t)cap * sizeof *e);
        if (!e)
            return BS_E_NOMEM;
        r->entries = e;
        r->cap_entries = cap;
    }
    entry *e = &r->entries[r->n_entries];
    e->key = bs_arena_strdup(&r->arena, key);
    if (!e->key)
        return BS_E_NOMEM;
    e->block_group = bg;
    e->signal_group = sg;
    e->seq = r->n_entries++;
    e->value = value;
    return 0;
}

int bs_results_add_file(bs_results *r, const char *block, int block_index, const char *path)
{
    if (grow((void **)&r->files, &r->cap_files, r->n_files, sizeof *r->files))
        return BS_E_NOMEM;
    written *w = &r->files[r->n_files];
    if (!(w->block = bs_arena_strdup(&r->arena, block)) ||
        !(w->path = bs_arena_strdup(&r->arena, path)))
        return BS_E_NOMEM;
    w->block_index = block_index;
    r->n_files++;
    return 0;
}

int bs_results_add_warning(bs_results *r, const bs_error *w)
{
    if (grow((void **)&r->warnings, &r->cap_warnings, r->n_warnings, sizeof *r->warnings))
        return BS_E_NOMEM;
    r->warnings[r->n_warnings++] = *w;
    return 0;
}

/* A table's numbers: filled row by row from the start, so prefaulted
   (base/memory.h) -- the first 64 MiB, enough for a long run's scope and
   not a burden for a run stopped early -- and in huge pages when large. */
#define TABLE_TOUCH ((size_t)64 << 20)

bs_table *bs_results_add_table(bs_results *r, const bs_block *b, const char *file, int columns,
                               long capacity)
{
    if (columns < 1 || capacity < 0 ||
        (size_t)capacity > ((size_t)-1 / sizeof(double)) / (size_t)columns)
        return NULL;
    if (grow((void **)&r->tables, &r->cap_tables, r->n_tables, sizeof *r->tables))
        return NULL;
    bs_table *t = bs_arena_alloc(&r->arena, sizeof *t);
    if (!t)
        return NULL;
    t->block = bs_arena_strdup(&r->arena, b->name);
    t->type = bs_arena_strdup(&r->arena, b->type->name);
    t->file = file ? bs_arena_strdup(&r->arena, file) : NULL;
    t->labels = bs_arena_array(&r->arena, (size_t)columns, sizeof *t->labels);
    t->units = bs_arena_array(&r->arena, (size_t)columns, sizeof *t->units);
    size_t bytes = ((size_t)capacity * (size_t)columns + 1) * sizeof *t->data;
    t->data = bs_alloc_filled(bytes, TABLE_TOUCH);
    if (!t->block || !t->type || (file && !t->file) || !t->labels || !t->units || !t->data) {
        free(t->data);
        return NULL;
    }
    for (int c = 0; c < columns; c++)
        t->labels[c] = t->units[c] = "";
    t->owner = r;
    t->columns = columns;
    t->capacity = capacity;
    r->tables[r->n_tables++] = t;
    return t;
}

/* The log grows by doubling, so events cost no allocation on average; a
   run that logs more than BS_MAX_LOGGED_EVENTS keeps counting them in
   the stats without listing the rest. */
#define BS_MAX_LOGGED_EVENTS (1L << 22)

int bs_results_add_event(bs_results *r, const bs_block *b, int block_index, double t,
                         int function, int direction)
{
    if (r->n_events >= BS_MAX_LOGGED_EVENTS)
        return 0;
    if (!r->event_block) {
        r->event_block = calloc((size_t)r->n_model_blocks + 1, sizeof *r->event_block);
        if (!r->event_block)
            return BS_E_NOMEM;
    }
    if (!r->event_block[block_index] &&
        !(r->event_block[block_index] = bs_arena_strdup(&r->arena, b->name)))
        return BS_E_NOMEM;
    if (r->n_events == r->cap_events) {
        long cap = r->cap_events ? 2 * r->cap_events : 64;
        bs_event *e = realloc(r->events, (size_t)cap * sizeof *e);
        if (!e)
            return BS_E_NOMEM;
        r->events = e;
        r->cap_events = cap;
    }
    r->events[r->n_events++] = (bs_event){t, r->event_block[block_index], function, direction};
    return 0;
}

int bs_results_set_stop(bs_results *r, const bs_block *b, double t)
{
    r->stopped_by = bs_arena_strdup(&r->arena, b->name);
    r->stop_t = t;
    return r->stopped_by ? 0 : BS_E_NOMEM;
}

void bs_results_set_status(bs_results *r, int partial, double t_end, const bs_solver_stats *st)
{
    r->partial = partial;
    r->t_end = t_end;
    r->stats = *st;
}

/* ---- Sealing -------------------------------------------------------------------- */

static int by_group(const void *a, const void *b)
{
    const entry *x = a, *y = b;
    if (x->signal_group != y->signal_group)
        return x->signal_group < y->signal_group ? -1 : 1;
    return x->seq < y->seq ? -1 : x->seq > y->seq;
}

/* Each block group's files, in the order they were written: a counting
   sort by group, so that a summary lists them without a scan per block. */
static void group_files(bs_results *r)
{
    free(r->by_group_files);
    r->by_group_files = malloc(((size_t)r->n_files + 1) * sizeof *r->by_group_files);
    for (int b = 0; b < r->n_blocks; b++)
        r->blocks[b].first_file = r->blocks[b].n_files = 0;
    if (!r->by_group_files)
        return;                /* out of memory: no block lists a file */
    int *group = r->by_group_files; /* first the group of each file, then the sort */
    for (int i = 0; i < r->n_files; i++) {
        int m = r->files[i].block_index;
        group[i] = m >= 0 && m < r->n_model_blocks ? r->slot_of_block[m] - 1 : -1;
        if (group[i] >= 0)
            r->blocks[group[i]].n_files++;
    }
    for (int b = 0, at = 0; b < r->n_blocks; b++) {
        r->blocks[b].first_file = at;
        at += r->blocks[b].n_files;
        r->blocks[b].n_files = 0;
    }
    int *sorted = malloc(((size_t)r->n_files + 1) * sizeof *sorted);
    if (!sorted) {
        free(r->by_group_files);
        r->by_group_files = NULL;
        return;
    }
    for (int i = 0; i < r->n_files; i++)
        if (group[i] >= 0) {
            block_group *g = &r->blocks[group[i]];
            sorted[g->first_file + g->n_files++] = i;
        }
    free(r->by_group_files);
    r->by_group_files = sorted;
}

void bs_results_seal(bs_results *r)
{
    /* signal groups in block order, a block-wide group before the rest */
    free(r->sorted_signals);
    r->sorted_signals = malloc(((size_t)r->n_signals + 1) * sizeof *r->sorted_signals);
    int *rank = malloc(((size_t)r->n_signals + 1) * sizeof *rank);
    if (!r->sorted_signals || !rank) {
        free(rank);
        free(r->sorted_signals);
        r->sorted_signals = NULL;
        r->n_entries = 0;     /* out of memory: report nothing rather than nonsense */
        for (int b = 0; b < r->n_blocks; b++)
            r->blocks[b].n_signals = 0;
        return;
    }
    int k = 0;
    for (int b = 0; b < r->n_blocks; b++) {
        block_group *g = &r->blocks[b];
        g->first_signal = k;
        for (int pass = 0; pass < 2; pass++)
            for (int i = 0; i < g->n_signals; i++)
                if ((r->signals[g->signals[i]].signal == NULL) == (pass == 0))
                    r->sorted_signals[k++] = g->signals[i];
    }
    for (int i = 0; i < r->n_signals; i++)
        rank[r->sorted_signals[i]] = i;
    for (long i = 0; i < r->n_entries; i++)
        r->entries[i].signal_group = rank[r->entries[i].signal_group];
    if (r->n_entries)
        qsort(r->entries, (size_t)r->n_entries, sizeof *r->entries, by_group);
    for (int i = 0; i < r->n_signals; i++)
        r->signals[r->sorted_signals[i]].n = 0;
    for (long i = r->n_entries - 1; i >= 0; i--) {
        signal_group *s = &r->signals[r->sorted_signals[r->entries[i].signal_group]];
        s->first = (int)i;
        s->n++;
    }
    free(rank);
    group_files(r);
}

/* ---- Reading (blocksim.h) ---------------------------------------------------------- */

int bs_results_partial(const bs_results *r) { return r->partial; }
double bs_results_t_end(const bs_results *r) { return r->t_end; }
const bs_solver_stats *bs_results_stats(const bs_results *r) { return &r->stats; }
long bs_results_event_count(const bs_results *r) { return r->n_events; }
const bs_event *bs_results_event(const bs_results *r, long i) { return &r->events[i]; }

const char *bs_results_stopped_by(const bs_results *r, double *t)
{
    if (t && r->stopped_by)
        *t = r->stop_t;
    return r->stopped_by;
}
int bs_results_block_count(const bs_results *r) { return r->n_blocks; }
int bs_results_file_count(const bs_results *r) { return r->n_files; }
int bs_results_warning_count(const bs_results *r) { return r->n_warnings; }
const bs_error *bs_results_warning(const bs_results *r, int i) { return &r->warnings[i]; }
int bs_results_table_count(const bs_results *r) { return r->n_tables; }
const bs_table *bs_results_table(const bs_results *r, int i) { return r->tables[i]; }

const char *bs_results_block(const bs_results *r, int b, const char **type)
{
    if (type)
        *type = r->blocks[b].type;
    return r->blocks[b].block;
}

int bs_results_signal_count(const bs_results *r, int b)
{
    return r->sorted_signals ? r->blocks[b].n_signals : 0;
}

static const signal_group *group_at(const bs_results *r, int b, int s)
{
    return &r->signals[r->sorted_signals[r->blocks[b].first_signal + s]];
}

const char *bs_results_signal(const bs_results *r, int b, int s)
{
    return group_at(r, b, s)->signal;
}

int bs_results_key_count(const bs_results *r, int b, int s)
{
    return group_at(r, b, s)->n;
}

const char *bs_results_key(const bs_results *r, int b, int s, int k, double *value)
{
    const entry *e = &r->entries[group_at(r, b, s)->first + k];
    if (value)
        *value = e->value;
    return e->key;
}

int bs_results_get(const bs_results *r, const char *block, const char *signal, const char *key,
                   double *value)
{
    for (int b = 0; b < r->n_blocks; b++) {
        if (strcmp(r->blocks[b].block, block) != 0)
            continue;
        for (int s = 0; s < bs_results_signal_count(r, b); s++) {
            if (!same_signal(bs_results_signal(r, b, s), signal))
                continue;
            for (int k = 0; k < bs_results_key_count(r, b, s); k++)
                if (strcmp(bs_results_key(r, b, s, k, value), key) == 0)
                    return 0;
        }
    }
    return -1;
}

const char *bs_results_file(const bs_results *r, int i, const char **block)
{
    if (block)
        *block = r->files[i].block;
    return r->files[i].path;
}

int bs_results_block_file_count(const bs_results *r, int b)
{
    return r->by_group_files && b >= 0 && b < r->n_blocks ? r->blocks[b].n_files : 0;
}

const char *bs_results_block_file(const bs_results *r, int b, int k)
{
    return r->files[r->by_group_files[r->blocks[b].first_file + k]].path;
}

const bs_table *bs_results_find_table(const bs_results *r, const char *block)
{
    for (int i = 0; i < r->n_tables; i++)
        if (strcmp(r->tables[i]->block, block) == 0)
            return r->tables[i];
    return NULL;
}

/* ---- Tables ---------------------------------------------------------------------------- */

const char *bs_table_block(const bs_table *t) { return t->block; }
const char *bs_table_type(const bs_table *t) { return t->type; }
const char *bs_table_file(const bs_table *t) { return t->file; }
unsigned bs_table_chosen_formats(const bs_table *t) { return t->formats; }
void bs_table_choose_formats(bs_table *t, unsigned formats) { t->formats = formats; }
int bs_table_columns(const bs_table *t) { return t->columns; }
long bs_table_rows(const bs_table *t) { return t->rows; }
long bs_table_row_count(const bs_table *t) { return t->rows; }
const char *bs_table_label(const bs_table *t, int col) { return t->labels[col]; }
const char *bs_table_unit(const bs_table *t, int col) { return t->units[col]; }
const double *bs_table_data(const bs_table *t) { return t->data; }

const double *bs_table_row(const bs_table *t, long row)
{
    return t->data + (size_t)row * (size_t)t->columns;
}

int bs_table_column(const bs_table *t, const char *label)
{
    for (int c = 0; c < t->columns; c++)
        if (strcmp(t->labels[c], label) == 0)
            return c;
    return -1;
}

double *bs_table_append(bs_table *t)
{
    if (t->rows >= t->capacity)
        return NULL;
    return t->data + (size_t)t->rows++ * (size_t)t->columns;
}

int bs_table_set_column(bs_table *t, int col, const char *label, const char *unit)
{
    if (col < 0 || col >= t->columns)
        return -1;
    const char *l = bs_arena_strdup(&t->owner->arena, label ? label : "");
    const char *u = bs_arena_strdup(&t->owner->arena, unit ? unit : "");
    if (!l || !u)
        return -1;
    t->labels[col] = l;
    t->units[col] = u;
    return 0;
}
