/*
 * plot.c -- PNG and SVG pictures of blocksim's CSV files (see plot.h).
 *
 * How it works.  The CSV is read whole into a table of doubles (RFC 4180
 * quotes understood; an empty or text field is NAN).  Its header says
 * what it is, and a figure is built from it: up to MAX_PANELS panels
 * stacked on one page, each with axis labels and a list of series (x, y
 * arrays, a legend label).  The figure is then drawn twice, once per
 * device (pngcairo, svgcairo), each time in a new PLplot stream
 * (plmkstrm ... plend1) so that one picture's settings never leak into
 * the next.  PLplot writes nothing to stdout or stderr on success;
 * because it calls exit() when it cannot open its output, the file is
 * first opened here to turn that into an ordinary error.  Cairo draws SVG
 * text as glyph outlines, so the title is also put into the SVG as its
 * <title> element, where viewers, screen readers and tests find it.
 *
 * Layout: a white page, black axes and text, a light grey grid, the
 * Tableau-10 colours for series.  The legend sits outside the plot box
 * on the right, sized from the longest label, so it never covers data.
 * Log axes (densities) clip to 12 decades below the largest value.  A
 * frequency response is a Bode plot: magnitude (dB) over phase (degrees),
 * the two panels sharing one log omega axis; the phase is ticked at
 * multiples of 45 degrees (or 90, 180, ... so that at most six intervals
 * show), and a log axis that would show fewer than two powers of ten is
 * labelled at 1, 2, 5 (or every digit) times them instead.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "cli.h"
#include "plot.h"

#define MAX_PANELS 8
#define LOG_DECADES 12.0
#define MARK_SCALE 0.6         /* point marks, relative to the text size */

/* ---- The CSV as a table --------------------------------------------------- */

typedef struct {
    char **names;              /* header fields, unquoted                    */
    int cols;                  /* number of header fields                    */
    double *v;                 /* rows x cols; NAN: empty or not a number    */
    int rows, cap_rows;        /* rows read, rows allocated                  */
} table;

static void table_free(table *t)
{
    for (int i = 0; i < t->cols; i++)
        free(t->names[i]);
    free(t->names);
    free(t->v);
    memset(t, 0, sizeof *t);
}

static double field_number(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    while (*end == ' ')
        end++;
    return end == s || *end ? NAN : v;
}

static int table_add_row(table *t, char **fields, int n)
{
    if (t->rows == t->cap_rows) {
        int cap = t->cap_rows ? 2 * t->cap_rows : 1024;
        double *v = realloc(t->v, (size_t)cap * (size_t)t->cols * sizeof *v);
        if (!v)
            return -1;
        t->v = v;
        t->cap_rows = cap;
    }
    double *row = t->v + (size_t)t->rows * (size_t)t->cols;
    for (int k = 0; k < t->cols; k++)
        row[k] = k < n ? field_number(fields[k]) : NAN;
    t->rows++;
    return 0;
}

static int table_read(const char *path, table *t, char *err, size_t err_size)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, err_size, "cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    char *line = NULL, **fields = NULL;
    size_t cap = 0;
    ssize_t len;
    int rc = 0;
    while (rc == 0 && (len = getline(&line, &cap, f)) > 0) {
        line[strcspn(line, "\r\n")] = 0;
        if (line[0] == '#' || (line[0] == 0 && t->names))
            continue;
        int max = 2;                       /* commas + 1 bounds the fields */
        for (const char *p = line; *p; p++)
            max += *p == ',';
        char **grown = realloc(fields, (size_t)max * sizeof *fields);
        if (!grown) {
            rc = -1;
            break;
        }
        fields = grown;
        int n = bs_csv_split(line, fields, max);
        if (t->names) {
            rc = table_add_row(t, fields, n);
            continue;
        }
        t->names = calloc((size_t)n, sizeof *t->names);
        for (int k = 0; t->names && k < n; k++)
            if ((t->names[t->cols] = strdup(fields[k])) != NULL)
                t->cols++;
        if (!t->names || t->cols != n)
            rc = -1;
    }
    free(line);
    free(fields);
    fclose(f);
    if (rc)
        snprintf(err, err_size, "%s: out of memory", path);
    else if (t->cols < 2)
        snprintf(err, err_size, "%s: expected a header of at least two columns", path);
    if (rc || t->cols < 2) {
        table_free(t);
        return -1;
    }
    return 0;
}

static double cell(const table *t, int row, int col)
{
    return t->v[(size_t)row * (size_t)t->cols + (size_t)col];
}

/* ---- The figure: panels of series ---------------------------------------- */

typedef struct {
    double *x, *y;             /* n points, owned                            */
    int n;
    char label[160];           /* legend text (PLplot escapes applied)      */
} series;

typedef struct {
    char xlabel[160], ylabel[160]; /* axis titles, with units              */
    char heading[200];         /* above the box, left (sweeps: the metric)  */
    int log_y;                 /* 1: log10 density axis                      */
    int log_x;                 /* 1: log10 x axis (a PSD over many decades)  */
    int markers;               /* 1: mark every point (few points: sweeps)   */
    int phase_ticks;           /* 1: y in degrees, ticked at 45 * 2^k        */
    int x_numbers;             /* 1: label the x ticks (the bottom panel)    */
    series *s;                 /* n_series, owned                            */
    int n_series;
} panel;

typedef struct {
    char title[400];           /* above the top panel (escapes applied)      */
    char raw_title[400];       /* the same as written, for the SVG <title>   */
    panel panels[MAX_PANELS];
    int n_panels;
    int legend_panels;         /* the first panels that show a legend        */
    int headings;              /* 1: panels have headings (more room)       */
} figure;

static void figure_free(figure *fig)
{
    for (int p = 0; p < fig->n_panels; p++) {
        for (int i = 0; i < fig->panels[p].n_series; i++) {
            free(fig->panels[p].s[i].x);
            free(fig->panels[p].s[i].y);
        }
        free(fig->panels[p].s);
    }
    memset(fig, 0, sizeof *fig);
}

/* PLplot reads '#' as an escape: double it so names print as written. */
static void plot_text(char *buf, size_t size, const char *s)
{
    size_t n = 0;
    for (; *s && n + 2 < size; s++) {
        if (*s == '#')
            buf[n++] = '#';
        buf[n++] = *s;
    }
    buf[n] = 0;
}

static panel *add_panel(figure *fig, const char *xlabel, const char *ylabel)
{
    if (fig->n_panels == MAX_PANELS)
        return NULL;
    panel *p = &fig->panels[fig->n_panels++];
    memset(p, 0, sizeof *p);
    snprintf(p->xlabel, sizeof p->xlabel, "%s", xlabel);
    snprintf(p->ylabel, sizeof p->ylabel, "%s", ylabel);
    p->x_numbers = 1;
    return p;
}

/* Add the series y = column ycol against column xcol over the rows r with
   (group_size == 0 or index % group_size == group); label in PLplot text. */
static int add_series(panel *p, const table *t, int xcol, int ycol, int group_size, int group,
                      const char *label)
{
    series *grown = realloc(p->s, (size_t)(p->n_series + 1) * sizeof *grown);
    if (!grown)
        return -1;
    p->s = grown;
    series *s = &p->s[p->n_series];
    memset(s, 0, sizeof *s);
    s->x = malloc(((size_t)t->rows + 1) * sizeof *s->x);
    s->y = malloc(((size_t)t->rows + 1) * sizeof *s->y);
    if (!s->x || !s->y) {
        free(s->x);
        free(s->y);
        return -1;
    }
    p->n_series++;
    for (int r = 0; r < t->rows; r++) {
        if (group_size && (long)cell(t, r, 0) % group_size != group)
            continue;
        s->x[s->n] = cell(t, r, xcol);
        s->y[s->n++] = cell(t, r, ycol);
    }
    snprintf(s->label, sizeof s->label, "%s", label);
    return 0;
}

/* Scope, psd or any CSV: one panel, a series per column from first_y on. */
static int build_columns(figure *fig, const table *t, int xcol, int first_y,
                         const char *xlabel, const char *ylabel_many, int log_y)
{
    char ylabel[160], label[160], name[120];
    plot_text(name, sizeof name, t->names[first_y]);
    if (t->cols - first_y > 1)
        snprintf(ylabel, sizeof ylabel, "%s", ylabel_many);
    else if (log_y)
        snprintf(ylabel, sizeof ylabel, "PSD of %s (unit#u2#d/Hz)", name);
    else
        snprintf(ylabel, sizeof ylabel, "%s", name);
    panel *p = add_panel(fig, xlabel, ylabel);
    p->log_y = log_y;
    for (int c = first_y; c < t->cols; c++) {
        plot_text(label, sizeof label, t->names[c]);
        if (add_series(p, t, xcol, c, 0, 0, label))
            return -1;
    }
    return 0;
}

/* The legend text of a sweep's group: the other parameters that are
   constant over it ("c2 = 3000"); empty when there are none. */
static void group_label(const table *t, int first_param, int first_metric, int group_size,
                        int group, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = 0;
    for (int c = first_param + 1; c < first_metric; c++) {
        double v = NAN;
        int constant = 1;
        for (int r = 0; r < t->rows && constant; r++) {
            if ((long)cell(t, r, 0) % group_size != group)
                continue;
            if (isnan(v))
                v = cell(t, r, c);
            else if (cell(t, r, c) != v)
                constant = 0;
        }
        if (!constant || isnan(v) || n + 2 >= size)
            continue;
        char name[100];
        plot_text(name, sizeof name, t->names[c]);
        n += (size_t)snprintf(buf + n, size - n, "%s%s = %g", n ? ", " : "", name, v);
        if (n >= size)
            n = size - 1;
    }
}

/* The y axis of a metric "KIND:BLOCK[.SIGNAL] [UNIT]": "KIND [UNIT]". */
static void metric_axis(const char *key, char *buf, size_t size)
{
    char text[160];
    plot_text(text, sizeof text, key);
    size_t kind = strcspn(text, ":");
    const char *unit = strstr(text, " [");
    snprintf(buf, size, "%.*s%s", (int)kind, text, unit && unit > text + kind ? unit : "");
}

/* A sweep: "index,variants,<parameters>,<metrics KIND:BLOCK[.SIGNAL]>,status".
   One panel per metric against the first parameter; with more swept
   parameters, one line per combination of the others -- in the variant
   order of a Cartesian product, rows sharing index % (rows / distinct x)
   differ only in the first parameter. */
static int build_sweep(figure *fig, const table *t, char *err, size_t err_size)
{
    int first_metric = 2;
    while (first_metric < t->cols - 1 && !strchr(t->names[first_metric], ':'))
        first_metric++;
    if (first_metric == 2 || first_metric == t->cols - 1) {
        snprintf(err, err_size, "a sweep table needs parameter and metric columns");
        return -1;
    }
    int distinct = 0;
    for (int r = 0; r < t->rows; r++) {
        int seen = 0;
        for (int q = 0; q < r && !seen; q++)
            seen = cell(t, q, 2) == cell(t, r, 2);
        distinct += !seen;
    }
    int groups = distinct && t->rows % distinct == 0 ? t->rows / distinct : 1;
    char xlabel[160], ylabel[160], label[160];
    plot_text(xlabel, sizeof xlabel, t->names[2]);
    for (int c = first_metric; c < t->cols - 1; c++) {
        metric_axis(t->names[c], ylabel, sizeof ylabel);
        panel *p = add_panel(fig, xlabel, ylabel);
        if (!p)
            break;                  /* more metrics than panels: the first ones */
        plot_text(p->heading, sizeof p->heading, t->names[c]);
        p->markers = 1;
        p->x_numbers = 0;
        for (int g = 0; g < groups; g++) {
            group_label(t, 2, first_metric, groups, g, label, sizeof label);
            if (add_series(p, t, 2, c, groups > 1 ? groups : 0, g, label))
                return -1;
        }
    }
    fig->panels[fig->n_panels - 1].x_numbers = 1;
    fig->legend_panels = groups > 1;   /* one line a panel: its heading names it */
    fig->headings = 1;
    return 0;
}

/* Does the header read "omega_rad_s,f_hz" and then NAME_abs,NAME_db,
   NAME_phase_deg for each output (blocksim freqresp --csv)? */
static int is_freqresp(const table *t)
{
    if (t->cols < 5 || (t->cols - 2) % 3 != 0 || strcmp(t->names[0], "omega_rad_s") != 0 ||
        strcmp(t->names[1], "f_hz") != 0)
        return 0;
    static const char *const suffix[3] = {"_abs", "_db", "_phase_deg"};
    for (int c = 2; c < t->cols; c += 3) {
        size_t stem = 0;
        for (int k = 0; k < 3; k++) {
            const char *name = t->names[c + k];
            size_t n = strlen(name), m = strlen(suffix[k]);
            if (n <= m || strcmp(name + n - m, suffix[k]) != 0)
                return 0;
            if (k == 0)
                stem = n - m;
            else if (n - m != stem || strncmp(name, t->names[c], stem) != 0)
                return 0;      /* the three columns are of one output */
        }
    }
    return 1;
}

/* A Bode plot: magnitude in dB above phase in degrees, against omega on a
   log axis shared by both; one line per output, named in the legend. */
static int build_freqresp(figure *fig, const table *t)
{
    panel *mag = add_panel(fig, "#gw (rad/s)", "magnitude (dB)");
    panel *phase = add_panel(fig, "#gw (rad/s)", "phase (#[0x00b0])");
    mag->log_x = phase->log_x = 1;
    mag->x_numbers = 0;        /* the axis is shared: numbers below only */
    phase->phase_ticks = 1;
    mag->markers = phase->markers = t->rows <= 20;  /* a few points (or --at) */
    for (int c = 2; c < t->cols; c += 3) {
        char name[160], label[160];
        snprintf(name, sizeof name, "%.*s", (int)(strlen(t->names[c]) - strlen("_abs")),
                 t->names[c]);
        plot_text(label, sizeof label, name);
        if (add_series(mag, t, 0, c + 1, 0, 0, label) ||
            add_series(phase, t, 0, c + 2, 0, 0, label))
            return -1;
    }
    fig->legend_panels = 1;    /* the same lines below: one legend, on top */
    return 0;
}

/* Decades spanned by the positive x of a panel (0 if none). */
static double x_decades(const panel *p)
{
    double lo = INFINITY, hi = 0;
    for (int i = 0; i < p->n_series; i++)
        for (int k = 0; k < p->s[i].n; k++)
            if (p->s[i].x[k] > 0 && isfinite(p->s[i].x[k])) {
                lo = fmin(lo, p->s[i].x[k]);
                hi = fmax(hi, p->s[i].x[k]);
            }
    return hi > 0 ? log10(hi / lo) : 0;
}

/* The file's stem: its base name less ".csv"; *partial if it then ends
   in ".partial" (which is removed too). */
static void file_stem(const char *path, char *buf, size_t size, int *partial)
{
    const char *slash = strrchr(path, '/');
    snprintf(buf, size, "%s", slash ? slash + 1 : path);
    size_t n = strlen(buf);
    if (n > 4 && strcmp(buf + n - 4, ".csv") == 0)
        buf[n -= 4] = 0;
    *partial = n > 8 && strcmp(buf + n - 8, ".partial") == 0;
    if (*partial)
        buf[n - 8] = 0;
}

static int build_figure(figure *fig, const table *t, const char *csv, const bs_plot_options *opt,
                        char *err, size_t err_size)
{
    char stem[256];
    int partial, rc;
    file_stem(csv, stem, sizeof stem, &partial);
    const char *name = opt->name ? opt->name : stem;
    memset(fig, 0, sizeof *fig);
    fig->legend_panels = 1;
    const char *kind;
    if (strcmp(t->names[0], "f_hz") == 0 && strcmp(t->names[1], "omega_rad_s") == 0) {
        kind = "psd";
        rc = build_columns(fig, t, 1, 2, "#gw (rad/s)", "PSD (unit#u2#d/Hz)", 1);
        if (rc == 0)
            fig->panels[0].log_x = x_decades(&fig->panels[0]) >= 2.0;
    } else if (is_freqresp(t)) {
        kind = "frequency response";
        rc = build_freqresp(fig, t);
    } else if (strcmp(t->names[0], "t") == 0) {
        kind = "scope";
        rc = build_columns(fig, t, 0, 1, "t (s)", "value", 0);
    } else if (t->cols >= 4 && strcmp(t->names[0], "index") == 0 &&
               strcmp(t->names[1], "variants") == 0 &&
               strcmp(t->names[t->cols - 1], "status") == 0) {
        kind = "sweep";
        rc = build_sweep(fig, t, err, err_size);
    } else {
        kind = NULL;
        char xlabel[160];
        plot_text(xlabel, sizeof xlabel, t->names[0]);
        rc = build_columns(fig, t, 0, 1, xlabel, "value", 0);
    }
    if (rc) {
        if (!err[0])
            snprintf(err, err_size, "out of memory");
        return -1;
    }
    char *raw = fig->raw_title;
    size_t size = sizeof fig->raw_title;
    if (opt->title)
        snprintf(raw, size, "%s", opt->title);
    else if (kind && strcmp(kind, "sweep") == 0)
        snprintf(raw, size, "sweep '%s' over %s%s", name, t->names[2],
                 partial ? " (partial)" : "");
    else
        snprintf(raw, size, "%s%s'%s'%s", kind ? kind : "", kind ? " " : "", name,
                 partial ? " (partial run)" : "");
    plot_text(fig->title, sizeof fig->title, raw);
    return 0;
}

/* ---- Drawing ---------------------------------------------------------------- */

enum { COLOR_BACKGROUND, COLOR_INK, COLOR_GRID, COLOR_FIRST_SERIES };
#define N_SERIES_COLORS 10

static void set_palette(void)
{
    static const PLINT r[] = {255, 0, 215, 31, 255, 44, 214, 148, 140, 227, 127, 188, 23};
    static const PLINT g[] = {255, 0, 215, 119, 127, 160, 39, 103, 86, 119, 127, 189, 190};
    static const PLINT b[] = {255, 0, 215, 180, 14, 44, 40, 189, 75, 194, 127, 34, 207};
    plscmap0n(COLOR_FIRST_SERIES + N_SERIES_COLORS);
    plscmap0(r, g, b, COLOR_FIRST_SERIES + N_SERIES_COLORS);
}

static PLINT series_color(int i) { return COLOR_FIRST_SERIES + i % N_SERIES_COLORS; }
static PLINT series_style(int i) { return 1 + (i / N_SERIES_COLORS) % 8; }

typedef struct {
    double x0, x1, y0, y1;     /* world window (log10 y for a log axis)      */
    double log_floor;          /* log axis: values below are drawn here      */
    int empty;                 /* no finite point to draw                    */
} window;

static void pad(double *lo, double *hi, double fraction)
{
    if (*hi > *lo) {
        double d = fraction * (*hi - *lo);
        *lo -= d;
        *hi += d;
    } else {
        double d = *lo != 0 ? 0.1 * fabs(*lo) : 1.0;
        *lo -= d;
        *hi += d;
    }
}

static window panel_window(const panel *p)
{
    window w = {INFINITY, -INFINITY, INFINITY, -INFINITY, 0, 1};
    double top = -INFINITY;
    for (int i = 0; i < p->n_series; i++)
        for (int k = 0; k < p->s[i].n; k++)
            if (isfinite(p->s[i].y[k]) && (!p->log_y || p->s[i].y[k] > 0))
                top = fmax(top, p->s[i].y[k]);
    w.log_floor = isfinite(top) ? log10(top) - LOG_DECADES : 0;
    for (int i = 0; i < p->n_series; i++) {
        const series *s = &p->s[i];
        for (int k = 0; k < s->n; k++) {
            double x = s->x[k], y = s->y[k];
            if (!isfinite(x) || !isfinite(y) || (p->log_y && !(y > 0)) || (p->log_x && !(x > 0)))
                continue;
            if (p->log_y)
                y = fmax(log10(y), w.log_floor);
            if (p->log_x)
                x = log10(x);
            w.x0 = fmin(w.x0, x);
            w.x1 = fmax(w.x1, x);
            w.y0 = fmin(w.y0, y);
            w.y1 = fmax(w.y1, y);
            w.empty = 0;
        }
    }
    if (w.empty)
        return (window){0, 1, 0, 1, 0, 1};
    if (p->log_y) {                 /* whole decades */
        w.y0 = floor(w.y0);
        w.y1 = ceil(w.y1) > w.y0 ? ceil(w.y1) : w.y0 + 1;
    } else {
        pad(&w.y0, &w.y1, 0.05);
    }
    pad(&w.x0, &w.x1, p->markers ? 0.05 : 0.0);
    return w;
}

/* Draw a series as lines broken at missing values (and marks). */
static void draw_series(const panel *p, const window *w, const series *s, int i)
{
    PLFLT *x = malloc(((size_t)s->n + 1) * sizeof *x);
    PLFLT *y = malloc(((size_t)s->n + 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return;
    }
    plcol0(series_color(i));
    pllsty(series_style(i));
    plwidth(2.0);
    int n = 0;
    for (int k = 0; k <= s->n; k++) {
        int ok = k < s->n && isfinite(s->x[k]) && isfinite(s->y[k]) &&
                 (!p->log_y || s->y[k] >= 0) && (!p->log_x || s->x[k] > 0);
        if (ok) {
            x[n] = p->log_x ? log10(s->x[k]) : s->x[k];
            y[n++] = p->log_y ? (s->y[k] > 0 ? fmax(log10(s->y[k]), w->log_floor)
                                             : w->log_floor)
                              : s->y[k];
            continue;
        }
        if (n > 1)
            plline(n, x, y);
        if (n > 0 && p->markers) {
            pllsty(1);
            plschr(0, MARK_SCALE);
            plstring(n, x, y, "#[0x25cf]");
            plschr(0, 1.0);
            pllsty(series_style(i));
        }
        n = 0;
    }
    pllsty(1);
    plwidth(1.0);
    free(x);
    free(y);
}

/* Width of the legend beside the plot, as a fraction of the page. */
static double legend_width(const panel *p)
{
    PLFLT def, ht, xmin, xmax, ymin, ymax;
    plgchr(&def, &ht);
    plgspa(&xmin, &xmax, &ymin, &ymax);
    size_t longest = 0;
    for (int i = 0; i < p->n_series; i++) {
        size_t n = 0;
        for (const char *c = p->s[i].label; *c; c++)
            n += (*c & 0xC0) != 0x80;  /* characters, not UTF-8 bytes */
        longest = n > longest ? n : longest;
    }
    /* the line sample (0.07 of the box, about 0.06 of the page), then the
       text at 0.9 of the character height, about 0.62 of it per character,
       and a margin of some 3.5 characters around them */
    double mm = 0.9 * ht * (0.62 * (double)longest + 3.5);
    return fmin(0.5, 0.06 + mm / (xmax - xmin));
}

/* The legend in the page's right margin, its top level with the box's. */
static void draw_legend(const panel *p, double box_top)
{
    int n = p->n_series;
    PLINT *opts = calloc((size_t)n, sizeof *opts), *colors = calloc((size_t)n, sizeof *colors);
    PLINT *ink = calloc((size_t)n, sizeof *ink), *styles = calloc((size_t)n, sizeof *styles);
    PLFLT *widths = calloc((size_t)n, sizeof *widths), *scales = calloc((size_t)n, sizeof *scales);
    PLINT *numbers = calloc((size_t)n, sizeof *numbers);
    const char **text = calloc((size_t)n, sizeof *text), **marks = calloc((size_t)n, sizeof *marks);
    if (opts && colors && ink && styles && widths && scales && numbers && text && marks) {
        for (int i = 0; i < n; i++) {
            opts[i] = PL_LEGEND_LINE | (p->markers ? PL_LEGEND_SYMBOL : 0);
            colors[i] = series_color(i);
            ink[i] = COLOR_INK;
            styles[i] = series_style(i);
            widths[i] = 2.0;
            scales[i] = MARK_SCALE;
            numbers[i] = 1;
            text[i] = p->s[i].label;
            marks[i] = "#[0x25cf]";
        }
        PLFLT w, h;
        plcol0(COLOR_INK);
        pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                 PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE |
                 PL_POSITION_SUBPAGE, 0.01, 1.0 - box_top, 0.07, COLOR_BACKGROUND, COLOR_INK, 1, 0,
                 1, n,
                 opts, 0.8, 0.9, 1.8, 0.0, ink, text, NULL, NULL, NULL, NULL, colors, styles,
                 widths, colors, scales, numbers, marks);
    }
    free(opts); free(colors); free(ink); free(styles); free(widths);
    free(scales); free(numbers); free(text); free(marks);
}

static void decade_label(PLINT axis, PLFLT value, char *label, PLINT length, PLPointer data)
{
    (void)axis;
    (void)data;
    snprintf(label, (size_t)length, "10#u%.0f#d", value);
}

/* Phase ticks: multiples of 45 degrees, doubled until at most six
   intervals show; 0 (PLplot's choice) when fewer than two would.  *minor:
   the intervals between ticks, so that minor ticks fall on 15 or 45 deg. */
static double phase_step(double range, PLINT *minor)
{
    double step = 45;
    while (range / step > 6)
        step *= 2;
    if (range / step < 2) {
        *minor = 0;
        return 0;
    }
    *minor = step == 45 ? 3 : step == 90 ? 2 : 4;
    return step;
}

#define MAX_LOG_VALUES 40

/* A log axis over [x0, x1] (log10) holding fewer than two powers of ten
   shows at most one number: the values to label instead, 1, 2 and 5 times
   the powers of ten, or when that gives fewer than three, the multiples
   of the largest step 1, 2 or 5 times a power of ten that gives three or
   more.  Returns how many (0: the axis has enough decades). */
static int log_values(double x0, double x1, double *value)
{
    const double eps = 1e-9;
    if (floor(x1 + eps) - ceil(x0 - eps) >= 1)
        return 0;
    static const int nice[] = {1, 2, 5};
    int n = 0;
    for (double e = floor(x0 - eps); e <= ceil(x1 + eps); e++)
        for (int d = 0; d < 3 && n < MAX_LOG_VALUES; d++) {
            double v = nice[d] * pow(10, e);
            if (log10(v) >= x0 - eps && log10(v) <= x1 + eps)
                value[n++] = v;
        }
    if (n >= 3)
        return n;
    double lo = pow(10, x0), hi = pow(10, x1);
    for (double e = floor(x1); e > x1 - 12; e--)    /* steps from large to small */
        for (int d = 2; d >= 0; d--) {
            double step = nice[d] * pow(10, e);
            double first = ceil(lo / step * (1 - eps)), last = floor(hi / step * (1 + eps));
            if (last - first + 1 < 3)
                continue;
            n = 0;
            for (double k = first; k <= last && n < MAX_LOG_VALUES; k++)
                value[n++] = k * step;
            return n;
        }
    return n;
}

static void draw_panel(const figure *fig, int index, double vx0, double vx1, double vy0,
                       double vy1)
{
    const panel *p = &fig->panels[index];
    window w = panel_window(p);
    plvpor(vx0, vx1, vy0, vy1);
    plwind(w.x0, w.x1, w.y0, w.y1);
    /* PLplot labels every decade of a log axis; over many decades that
       crowds, so such an axis is drawn linear in log10 y, labelled 10^n
       every few decades by decade_label */
    double ytick = p->log_y && w.y1 - w.y0 > 7 ? ceil((w.y1 - w.y0) / 6) : 0;
    PLINT yminor = (PLINT)ytick;
    if (p->phase_ticks)
        ytick = phase_step(w.y1 - w.y0, &yminor);
    double xvalue[MAX_LOG_VALUES];
    int n_xvalues = p->log_x && !w.empty ? log_values(w.x0, w.x1, xvalue) : 0;
    const char *ybox = !p->log_y ? "bcnstv" : ytick > 0 ? "bcnstvo" : "bcnstlv";
    /* decades from 0.01 to 10000 read best as plain numbers: 1, 10, 100 */
    int fixed = w.x0 > -2.001 && w.x1 < 4.001;
    const char *xbox = !p->log_x ? (p->x_numbers ? "bcnst" : "bcst")
                       : !p->x_numbers || n_xvalues ? "bcstl" : fixed ? "bcfnstl" : "bcnstl";
    plcol0(COLOR_GRID);
    plwidth(0.5);
    plbox(p->log_x ? "gl" : "g", 0, 0, p->log_y && !ytick ? "gl" : "g", ytick, 0);
    for (int i = 0; i < n_xvalues; i++)
        pljoin(log10(xvalue[i]), w.y0, log10(xvalue[i]), w.y1);
    for (int i = 0; i < p->n_series; i++)
        draw_series(p, &w, &p->s[i], i);
    plcol0(COLOR_INK);
    plwidth(1.0);
    plslabelfunc(decade_label, NULL);
    plbox(xbox, 0, 0, ybox, ytick, yminor);
    plslabelfunc(NULL, NULL);
    for (int i = 0; p->x_numbers && i < n_xvalues; i++) {
        char number[32];
        snprintf(number, sizeof number, "%g", xvalue[i]);
        plmtex("b", 1.5, (log10(xvalue[i]) - w.x0) / (w.x1 - w.x0), 0.5, number);
    }
    plmtex("l", 5.2, 0.5, 0.5, p->ylabel);
    if (p->heading[0])
        plmtex("t", 0.8, 0.0, 0.0, p->heading);
    if (p->x_numbers)
        plmtex("b", 2.8, 0.5, 0.5, p->xlabel);
    if (w.empty)
        plptex(0.5, 0.5, 1, 0, 0.5, "no data");
    if (index < fig->legend_panels && p->n_series > 0)
        draw_legend(p, vy1);
    if (index == 0) {
        plschr(0, 1.25);
        plmtex("t", fig->headings ? 2.0 : 1.2, 0.5, 0.5, fig->title);
        plschr(0, 1.0);
    }
}

/* Panels stacked from the top of the page, the legend in its right margin. */
static void draw_figure(const figure *fig)
{
    double right = 0.97;             /* the legends end at 0.99 */
    for (int i = 0; i < fig->legend_panels && i < fig->n_panels; i++)
        right = fmin(right, 0.97 - legend_width(&fig->panels[i]));
    double left = 0.11, bottom = 0.11, top = fig->headings ? 0.87 : 0.91;
    double gap = fig->headings ? 0.07 : 0.025;
    double h = (top - bottom - gap * (fig->n_panels - 1)) / fig->n_panels;
    for (int i = 0; i < fig->n_panels; i++) {
        double y1 = top - i * (h + gap);
        draw_panel(fig, i, left, right, y1 - h, y1);
    }
}

static int render(const figure *fig, const char *device, const char *path, int width,
                  int height)
{
    PLINT stream;
    plmkstrm(&stream);
    plsdev(device);
    plsfnam(path);
    plspage(0, 0, width, height, 0, 0);
    set_palette();
    plspause(0);
    plinit();
    plfont(1);
    pladv(0);
    draw_figure(fig);
    plend1();
    return 0;
}

/* ---- Files --------------------------------------------------------------------- */

/* PLplot exits the program when it cannot open its file: try first. */
static int check_writable(const char *path, char *err, size_t err_size)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, err_size, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    fclose(f);
    return 0;
}

static void xml_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        default: fputc(*s, f);
        }
    }
}

/* Give the SVG a <title> element right after its <svg ...> tag. */
static int svg_add_title(const char *path, const char *title, char *err, size_t err_size)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    long size = -1;
    if (f && fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) >= 0 &&
        fseek(f, 0, SEEK_SET) == 0 && (text = malloc((size_t)size + 1)) != NULL &&
        fread(text, 1, (size_t)size, f) == (size_t)size)
        text[size] = 0;
    else
        size = -1;
    if (f)
        fclose(f);
    char *open = size >= 0 ? strstr(text, "<svg") : NULL;
    char *end = open ? strchr(open, '>') : NULL;
    if (!end) {
        free(text);
        snprintf(err, err_size, "%s: PLplot did not write an SVG document", path);
        return -1;
    }
    char tmp[4096];
    FILE *out = NULL;
    if (snprintf(tmp, sizeof tmp, "%s.tmp", path) < (int)sizeof tmp)
        out = fopen(tmp, "wb");
    int ok = out != NULL;
    if (ok) {
        fwrite(text, 1, (size_t)(end + 1 - text), out);
        fputs("\n<title>", out);
        xml_escaped(out, title);
        fputs("</title>", out);
        fwrite(end + 1, 1, strlen(end + 1), out);
        ok = fclose(out) == 0 && rename(tmp, path) == 0;
    }
    free(text);
    if (!ok) {
        remove(tmp);
        snprintf(err, err_size, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* Fontconfig (under cairo and pango) keeps its font cache until exit, by
   design; in a sanitizer build LeakSanitizer asks the program, through
   this hook, which leaks are not its own.  Unused in other builds. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_options(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}
const char *__lsan_default_options(void)
{
    return "print_suppressions=0";
}

bs_plot_options bs_plot_defaults(void)
{
    bs_plot_options o = {.width = 960, .height = 600};
    return o;
}

int bs_plot_csv(const char *csv, const char *base, const bs_plot_options *opt, char *err,
                size_t err_size)
{
    bs_plot_options o = opt ? *opt : bs_plot_defaults();
    err[0] = 0;
    if (o.width < 100 || o.height < 100 || o.width > 20000 || o.height > 20000) {
        snprintf(err, err_size, "picture size %dx%d: expected 100 to 20000 pixels a side",
                 o.width, o.height);
        return -1;
    }
    table t;
    if (table_read(csv, &t, err, err_size))
        return -1;
    figure fig;
    char png[4096], svg[4096], message[512] = "";
    int rc = build_figure(&fig, &t, csv, &o, message, sizeof message);
    if (rc)
        snprintf(err, err_size, "%s: %s", csv, message);
    snprintf(png, sizeof png, "%s.png", base);
    snprintf(svg, sizeof svg, "%s.svg", base);
    if (rc == 0 && (check_writable(png, err, err_size) || check_writable(svg, err, err_size)))
        rc = -1;
    if (rc == 0) {
        render(&fig, "pngcairo", png, o.width, o.height);
        render(&fig, "svgcairo", svg, o.width, o.height);
        rc = svg_add_title(svg, fig.raw_title, err, err_size);
    }
    figure_free(&fig);
    table_free(&t);
    return rc;
}

int bs_plot_results(const bs_results *r)
{
    int failures = 0;
    for (int i = 0; i < bs_results_file_count(r); i++) {
        const char *block;
        const char *path = bs_results_file(r, i, &block);
        size_t n = strlen(path);
        if (n < 5 || strcmp(path + n - 4, ".csv") != 0)
            continue;
        char base[4096], err[1024];
        snprintf(base, sizeof base, "%.*s", (int)(n - 4), path);
        bs_plot_options o = bs_plot_defaults();
        o.name = block;
        if (bs_plot_csv(path, base, &o, err, sizeof err)) {
            fprintf(stderr, "blocksim: plot: %s\n", err);
            failures++;
        }
    }
    return failures;
}
