/*
 * scope.c -- record inputs on the output grid; write a CSV and a summary.
 *
 * `inputs` ports in1..inN, each of any width; their elements, in port
 * order, are the scope's signals.  init preallocates one row of
 * (t, signal 1, ..., signal W) per sample hit the run can have
 * (bs_run_max_samples), so sample() only copies numbers; a row that would
 * not fit is dropped.  finish() writes FILE (default "<block>.csv"): a
 * header "t,<label 1>,...,<label W>" and one row per sample in %.17g, which
 * reads back to the same doubles.  Labels are the drivers' names
 * (bs_input_label) unless the `labels` parameter gives one per signal;
 * `format` writes the record as .npy or .mat as well as or instead of
 * the CSV (the engine's writers; default: the run's choice, CSV);
 * one function, signal_label (also the block type's slot, which tools
 * ask before a run), names the CSV columns and the results.
 *
 * Display units.  `scale` multiplies every recorded value (not t) before
 * anything else sees it, so the CSV and the summary agree: a bounce in
 * metres shown in millimetres is scale 1000, unit "mm".  `unit`, when
 * given, is appended to every label as "<label> [<unit>]" -- the CSV
 * column, the summary row and the result's signal name alike, e.g.
 * "fig8_x [mm]" -- so a number is never read without its unit.  Like the
 * labels, it must not hold a comma, quote or newline.
 *
 * Results, per signal: "final" (the last value), "min" and "max" over the
 * whole record, and over the steady window -- the samples with
 * t >= t_last - f (t_last - t_first), f = bs_run_steady_fraction --
 * "amplitude" = (max - min) / 2, "rms" = sqrt(mean(v^2)), the plain RMS
 * of the values (about zero, not about the window's mean: a signal with a
 * bias has rms^2 = bias^2 + amplitude^2 / 2), and "center" = (max + min) / 2,
 * the middle of the steady band (a plot draws center -+ amplitude).
 * plot_from and plot_to are read by the plotter only (run --plot): the
 * time window this scope's picture shows.  With no samples the file has
 * only its header and nothing is reported.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "blocksim/block.h"

enum { P_INPUTS, P_LABELS, P_FILE, P_SCALE, P_UNIT, P_PLOT_FROM, P_PLOT_TO, P_FORMAT };

static const bs_param_spec params[] = {
    {"inputs", BS_P_NUMBER, "1", 0, "number of input ports (in1..inN), each any width"},
    {"labels", BS_P_STRINGS, NULL, 0, "one name per input element (default: the drivers' names)"},
    {"file", BS_P_STRING, NULL, 0, "output CSV file (default: <block name>.csv)"},
    {"scale", BS_P_NUMBER, "1", 0, "multiply recorded values (CSV and summary): 1000 for m -> mm"},
    {"unit", BS_P_STRING, NULL, 0, "unit of the scaled values: labels become \"name [unit]\""},
    {"plot_from", BS_P_NUMBER, NULL, 0, "its plot (run --plot) shows t from here (s)"},
    {"plot_to", BS_P_NUMBER, NULL, 0, "its plot shows t up to here (s)"},
    {"format", BS_P_STRINGS, NULL, 0, "csv, npy, mat or a list of them (default: the run's, "
                                      "csv)", "csv|npy|mat"},
    {0}
};

#define LABEL_SIZE 256

typedef struct {
    bs_table *table;           /* the record, in the run's results          */
    int row_size;              /* 1 + total input width                     */
    double scale;              /* recorded value = scale * input            */
} scope;

static int setup(bs_setup *s)
{
    const bs_value *inputs = bs_setup_param(s, P_INPUTS);
    const bs_value *labels = bs_setup_param(s, P_LABELS);
    const bs_value *file = bs_setup_param(s, P_FILE);
    const bs_value *scale = bs_setup_param(s, P_SCALE);
    const bs_value *unit = bs_setup_param(s, P_UNIT);
    const bs_value *format = bs_setup_param(s, P_FORMAT);
    double n = inputs->num;
    if (!(n >= 1 && n <= 1e6) || n != floor(n))
        return bs_setup_error(s, inputs, "inputs must be a positive whole number, not %g", n);
    for (int i = 0; i < labels->n; i++)
        if (labels->strs[i][0] == '\0' || strpbrk(labels->strs[i], ",\"\r\n"))
            return bs_setup_error(s, labels, "labels: \"%s\" cannot be a CSV column name "
                                  "(empty, or has a comma, quote or newline)", labels->strs[i]);
    if (file->str && file->str[0] == '\0')
        return bs_setup_error(s, file, "file must not be empty");
    if (!(isfinite(scale->num) && scale->num != 0))
        return bs_setup_error(s, scale, "scale must be a finite, nonzero number, not %g",
                              scale->num);
    if (unit->str && (unit->str[0] == '\0' || strpbrk(unit->str, ",\"\r\n")))
        return bs_setup_error(s, unit, "unit: \"%s\" cannot go into a CSV column name "
                              "(empty, or has a comma, quote or newline)", unit->str);
    const bs_value *from = bs_setup_param(s, P_PLOT_FROM), *to = bs_setup_param(s, P_PLOT_TO);
    if ((from->n && !isfinite(from->num)) || (to->n && !isfinite(to->num)))
        return bs_setup_error(s, from->n && !isfinite(from->num) ? from : to,
                              "plot_from and plot_to must be finite times");
    if (from->n && to->n && !(from->num < to->num))
        return bs_setup_error(s, to, "plot_to %g must be after plot_from %g", to->num,
                              from->num);
    for (int i = 0; i < format->n; i++)
        if (strcmp(format->strs[i], "csv") && strcmp(format->strs[i], "npy") &&
            strcmp(format->strs[i], "mat"))
            return bs_setup_error(s, format, "format: '%s' is not csv, npy or mat",
                                  format->strs[i]);
    if (bs_setup_ports(s, (int)n, 0) < 0)
        return -1;
    bs_setup_sample_period(s, 0);
    return 0;
}

static int widths(bs_setup *s)
{
    const bs_value *labels = bs_setup_param(s, P_LABELS);
    if (!bs_setup_is_final(s) || !labels->given)
        return 0;
    int total = 0;
    for (int i = 0; i < bs_setup_input_count(s); i++)
        total += bs_input_width(s, i);
    if (labels->n != total)
        return bs_setup_error(s, labels, "labels has %d name%s but the inputs carry %d "
                              "signal%s", labels->n, labels->n == 1 ? "" : "s",
                              total, total == 1 ? "" : "s");
    return 0;
}

static int signal_label(const bs_ctx *c, int k, char *buf, size_t size);

/* Each signal's label names a CSV column and a result: two alike would
   make both ambiguous (the same driver on two ports, or labels: [x, x]). */
typedef struct {
    char text[LABEL_SIZE];
    int index;                 /* 0-based signal number                     */
} named_signal;

static int by_text(const void *a, const void *b)
{
    const named_signal *x = a, *y = b;
    int c = strcmp(x->text, y->text);
    return c ? c : x->index - y->index;
}

static int check_labels_unique(bs_ctx *c)
{
    int n = 0;
    for (int i = 0; i < c->n_in; i++)
        n += c->uw[i];
    named_signal *all = malloc(((size_t)n + 1) * sizeof *all);
    if (!all)
        return bs_block_error(c, "out of memory");
    for (int k = 0; k < n; k++) {
        signal_label(c, k, all[k].text, sizeof all[k].text);
        all[k].index = k;
    }
    qsort(all, (size_t)n, sizeof *all, by_text); /* alike labels end up side by side */
    int rc = 0;
    for (int k = 1; k < n && !rc; k++)
        if (strcmp(all[k - 1].text, all[k].text) == 0)
            rc = bs_block_error(c, "signals %d and %d are both called '%s': give the scope "
                                "labels", all[k - 1].index + 1, all[k].index + 1, all[k].text);
    free(all);
    return rc;
}

static int init(bs_ctx *c)
{
    if (check_labels_unique(c))
        return -1;
    scope *d = calloc(1, sizeof *d);
    if (!d)
        return bs_block_error(c, "out of memory");
    c->data = d;
    d->row_size = 1;
    d->scale = c->p[P_SCALE].num;
    for (int i = 0; i < c->n_in; i++)
        d->row_size += c->uw[i];
    long capacity = bs_run_max_samples(c);  /* bs_table_new holds it to the budget */
    char file[LABEL_SIZE];
    const char *given = c->p[P_FILE].str;
    int len = given ? snprintf(file, sizeof file, "%s", given)
                    : snprintf(file, sizeof file, "%s.csv", bs_block_name(c));
    if (len < 0 || len >= (int)sizeof file)
        return bs_block_error(c, "output file name is too long");
    if (!(d->table = bs_table_new(c, file, d->row_size, capacity)) ||
        bs_table_set_formats(c, d->table, c->p[P_FORMAT].strs, c->p[P_FORMAT].n))
        return -1;
    char label[LABEL_SIZE];
    const char *unit = c->p[P_UNIT].str;
    bs_table_set_column(d->table, 0, "t", "s");
    for (int k = 1; k < d->row_size; k++) {
        signal_label(c, k - 1, label, sizeof label);
        if (bs_table_set_column(d->table, k, label, unit ? unit : ""))
            return bs_block_error(c, "out of memory");
    }
    return 0;
}

static void sample(bs_ctx *c)
{
    scope *d = c->data;
    double *row = bs_table_append(d->table);
    if (!row)
        return;
    *row++ = c->t;
    for (int i = 0; i < c->n_in; i++)
        for (int j = 0; j < c->uw[i]; j++)
            *row++ = d->scale * c->u[i][j];
}

/* The label rule, for the CSV header, the results and tools alike (the
   signal_label slot): signal k (0-based over all elements of all ports)
   is named by `labels`, else by its driver (bs_input_label), then " [unit]"
   when there is a unit.  Reads only c->p and c->uw: valid after load. */
static int signal_label(const bs_ctx *c, int k, char *buf, size_t size)
{
    const bs_value *labels = &c->p[P_LABELS];
    const char *unit = c->p[P_UNIT].str;
    int port = 0, element = k;       /* k as (port, element of that port) */
    while (port < c->n_in && element >= c->uw[port])
        element -= c->uw[port++];
    if (k < 0 || port == c->n_in)
        return -1;
    if (labels->given)               /* as many as the elements (widths()) */
        snprintf(buf, size, "%s", labels->strs[k]);
    else
        bs_input_label(c, port, element, buf, size);
    size_t len = strlen(buf);
    if (unit && len < size)
        snprintf(buf + len, size - len, " [%s]", unit);
    return 0;
}

/* The summary of column `col` of the recorded rows. */
static void report_signal(bs_ctx *c, const scope *d, int col, const char *label)
{
    const double *rows = bs_table_row(d->table, 0);
    long n = bs_table_row_count(d->table);
    int w = d->row_size;
    double t_first = rows[0], t_last = rows[(n - 1) * w];
    double span = t_last - t_first;
    /* A sample on the window's edge in exact arithmetic is kept even if
       rounding puts its time a hair before the edge. */
    double t_from = t_last - bs_run_steady_fraction(c) * span - 1e-9 * span;
    double lo = INFINITY, hi = -INFINITY, wlo = INFINITY, whi = -INFINITY, sq = 0.0;
    long in_window = 0;
    for (long r = 0; r < n; r++) {
        double t = rows[r * w], v = rows[r * w + col];
        lo = fmin(lo, v);
        hi = fmax(hi, v);
        if (t >= t_from) {
            wlo = fmin(wlo, v);
            whi = fmax(whi, v);
            sq += v * v;
            in_window++;
        }
    }
    bs_report(c, label, "final", rows[(n - 1) * w + col]);
    bs_report(c, label, "min", lo);
    bs_report(c, label, "max", hi);
    bs_report(c, label, "amplitude", 0.5 * (whi - wlo));
    bs_report(c, label, "rms", sqrt(sq / (double)in_window));
    bs_report(c, label, "center", 0.5 * (whi + wlo));
}

static int finish(bs_ctx *c)
{
    scope *d = c->data;
    char label[LABEL_SIZE];
    if (bs_table_row_count(d->table) == 0)
        return 0;
    for (int k = 1; k < d->row_size; k++) {
        signal_label(c, k - 1, label, sizeof label);
        report_signal(c, d, k, label);
    }
    return 0;
}

const bs_block_type bs_scope_block = {
    .name = "scope",
    .summary = "record inputs on the output grid to a CSV; report final, min, max, amplitude, rms",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .sample = sample,
    .finish = finish,
    .linear = 1,
    .signal_label = signal_label,
};
