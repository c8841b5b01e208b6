/*
 * plot.c -- PNG and SVG pictures of tables and of blocksim's CSV files
 * (see plot.h).
 *
 * How it works.  bs_plot_csv reads the CSV whole into a table of doubles
 * (RFC 4180 quotes understood; an empty field is NAN, a gap) and hands it
 * to bs_plot_table_draw, which builds a figure from the table
 * (plot_figure.c) and draws it with PLplot (plot_draw.c).
 *
 * Refusing what cannot be drawn.  Whatever would be drawn wrong or not at
 * all is an error before anything is written: a name, unit or title that
 * is not UTF-8 text (PLplot aborts the drawing on it, leaving a broken
 * file), a field that is not a number, a row with more or fewer fields
 * than the header.  The CSV's messages say file:line:column.
 *
 * Files.  Each picture is drawn into a temporary beside it
 * ("NAME.png.tmp-<pid>", created O_EXCL, which also turns PLplot's exit()
 * on an unwritable file into an ordinary error) and renamed over NAME.png
 * only when both pictures are whole; on any failure the temporaries are
 * removed, so a failed plot leaves nothing and an earlier picture stands.
 * PLplot's own complaints are captured (plsError), never printed.
 *
 * What the SVG says.  Cairo draws SVG text as glyph outlines, so what the
 * picture shows is also written into it as text, right after <svg ...>:
 * the title as its <title>, one sentence per panel as its <desc> (for
 * screen readers), and a <metadata> element (namespace urn:blocksim:plot)
 * for programs and tests:
 *   <bs:figure kind="scope" panels="2" width="960" height="600"
 *              width-pt="460.8" height-pt="288.0">
 *     <bs:panel index="1" group="0" heading="" x-title="t [s]"
 *               x-scale="linear" x-from="0" x-to="60" y-title="fig8_x [mm]"
 *               y-scale="linear" y-from=".." y-to=".." legend="none"
 *               shade-from=".." shade-to="..">
 *       <bs:series label="fig8_x" points="120001" band-from=".." band-to=".."/>
 *       <bs:mark x="0.807" label="mode1"/>
 *     </bs:panel> ...
 *   </bs:figure>
 * Titles are as drawn (with the unit and any power of ten), ranges are
 * those shown, in the axis's unit (not log10); legend is "none", "top
 * right", "top left", "bottom right", "bottom left" or "above"; optional
 * attributes are left out when they do not apply.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "plot_figure.h"

/* ---- The CSV as a table --------------------------------------------------- */

typedef struct {
    char **names;              /* header fields, unquoted                    */
    int cols;                  /* number of header fields                    */
    double *v;                 /* rows x cols; NAN: an empty field           */
    long rows, cap_rows;       /* rows read, rows allocated                  */
} table;

static void table_free(table *t)
{
    for (int i = 0; i < t->cols; i++)
        free(t->names[i]);
    free(t->names);
    free(t->v);
    memset(t, 0, sizeof *t);
}

/* A field as a number: 0, or -1 if it is not one (an empty field is NAN). */
static int field_number(const char *s, double *v)
{
    while (*s == ' ')
        s++;
    if (!*s) {
        *v = NAN;
        return 0;
    }
    char *end;
    *v = strtod(s, &end);
    while (*end == ' ')
        end++;
    return end == s || *end ? -1 : 0;
}

/* A field for a message: at most 40 bytes, other than printable ASCII
   as \xNN, so that a message never carries what a terminal chokes on. */
static void field_shown(const char *s, char *buf, size_t size)
{
    size_t n = 0;
    for (; *s && n + 8 < size && n < 40; s++) {
        unsigned char c = (unsigned char)*s;
        n += (size_t)snprintf(buf + n, size - n, c >= 0x20 && c < 0x7f ? "%c" : "\\x%02x", c);
    }
    snprintf(buf + n, size - n, "%s", *s ? "..." : "");
}

static int table_add_row(table *t, char **fields, const char *path, long line, char *err,
                         size_t err_size)
{
    if (t->rows == t->cap_rows) {
        long cap = t->cap_rows ? 2 * t->cap_rows : 1024;
        double *v = realloc(t->v, (size_t)cap * (size_t)t->cols * sizeof *v);
        if (!v) {
            snprintf(err, err_size, "%s: out of memory", path);
            return BS_PLOT_E_FILE;
        }
        t->v = v;
        t->cap_rows = cap;
    }
    double *row = t->v + (size_t)t->rows * (size_t)t->cols;
    for (int k = 0; k < t->cols; k++) {
        if (field_number(fields[k], &row[k]) == 0)
            continue;
        if (plot_text_column((const char *const *)t->names, t->cols, k)) {
            row[k] = NAN;
            continue;
        }
        char shown[64], name[64];
        field_shown(fields[k], shown, sizeof shown);
        field_shown(t->names[k], name, sizeof name);
        snprintf(err, err_size, "%s:%ld:%d: '%s' is not a number (column '%s')", path, line,
                 k + 1, shown, name);
        return BS_PLOT_E_INPUT;
    }
    t->rows++;
    return 0;
}

/* The header: at least two fields, each UTF-8 text (PLplot aborts a
   drawing on anything else). */
static int table_set_header(table *t, char **fields, int n, const char *path, long line,
                            char *err, size_t err_size)
{
    for (int k = 0; k < n; k++) {
        size_t bad = plot_utf8_invalid(fields[k]);
        if (bad != (size_t)-1) {
            char shown[64];
            field_shown(fields[k], shown, sizeof shown);
            snprintf(err, err_size, "%s:%ld:%d: the column name '%s' is not UTF-8 text (byte %zu)",
                     path, line, k + 1, shown, bad + 1);
            return BS_PLOT_E_INPUT;
        }
    }
    if (n < 2) {
        snprintf(err, err_size, "%s:%ld:1: expected a header of at least two columns", path,
                 line);
        return BS_PLOT_E_INPUT;
    }
    t->names = calloc((size_t)n, sizeof *t->names);
    for (int k = 0; t->names && k < n; k++)
        if ((t->names[t->cols] = strdup(fields[k])) != NULL)
            t->cols++;
    if (!t->names || t->cols != n) {
        snprintf(err, err_size, "%s: out of memory", path);
        return BS_PLOT_E_FILE;
    }
    return 0;
}

/* Read path: a header, then rows of exactly as many fields, each a number
   or empty (a gap); '#' lines and empty lines are skipped, a UTF-8 byte
   order mark is allowed.  One line is one row (no newlines in quotes).
   Errors say path:line:column. */
static int table_read(const char *path, table *t, char *err, size_t err_size)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, err_size, "cannot open %s: %s", path, strerror(errno));
        return BS_PLOT_E_FILE;
    }
    char *line = NULL, **fields = NULL;
    size_t cap = 0;
    long number = 0;
    int rc = 0;
    while (rc == 0 && getline(&line, &cap, f) > 0) {
        number++;
        line[strcspn(line, "\r\n")] = 0;
        char *text = number == 1 && strncmp(line, "\xef\xbb\xbf", 3) == 0 ? line + 3 : line;
        if (text[0] == '#' || text[0] == 0)
            continue;
        int max = 2;                       /* commas + 1 bounds the fields */
        for (const char *p = text; *p; p++)
            max += *p == ',';
        char **grown = realloc(fields, (size_t)max * sizeof *fields);
        if (!grown) {
            snprintf(err, err_size, "%s: out of memory", path);
            rc = BS_PLOT_E_FILE;
            break;
        }
        fields = grown;
        int n = bs_csv_split(text, fields, max);
        if (!t->names)
            rc = table_set_header(t, fields, n, path, number, err, err_size);
        else if (n != t->cols) {
            snprintf(err, err_size, "%s:%ld:%d: %d field%s where the header has %d", path, number,
                     (n < t->cols ? n : t->cols) + 1, n, n == 1 ? "" : "s", t->cols);
            rc = BS_PLOT_E_INPUT;
        } else
            rc = table_add_row(t, fields, path, number, err, err_size);
    }
    int read_error = ferror(f);
    free(line);
    free(fields);
    fclose(f);
    if (rc == 0 && read_error) {
        snprintf(err, err_size, "cannot read %s", path);
        rc = BS_PLOT_E_FILE;
    } else if (rc == 0 && !t->names) {
        snprintf(err, err_size, "%s: empty: expected a header of at least two columns", path);
        rc = BS_PLOT_E_INPUT;
    }
    if (rc)
        table_free(t);
    return rc;
}

/* ---- Files --------------------------------------------------------------------- */

/* A new, empty file beside `final` to draw into: "<final>.tmp-<pid>[-k]",
   made with O_EXCL (and the umask's mode) so that nothing else's file is
   overwritten.  Also proves the directory writable before PLplot, which
   exits the program when it cannot open its file, tries. */
static int temporary(const char *final, char *buf, size_t size, char *err, size_t err_size)
{
    for (int k = 0; k < 100; k++) {
        int n = k ? snprintf(buf, size, "%s.tmp-%ld-%d", final, (long)getpid(), k)
                  : snprintf(buf, size, "%s.tmp-%ld", final, (long)getpid());
        if (n < 0 || (size_t)n >= size) {
            snprintf(err, err_size, "cannot write %s: the name is too long", final);
            return BS_PLOT_E_FILE;
        }
        int fd = open(buf, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd >= 0) {
            close(fd);
            return 0;
        }
        if (errno != EEXIST)
            break;
    }
    snprintf(err, err_size, "cannot write %s: %s", final, strerror(errno));
    buf[0] = 0;
    return BS_PLOT_E_FILE;
}

static void xml_escaped(FILE *f, const char *s)
{
    bs_cli_xml_text(f, s);
}

static void xml_attribute(FILE *f, const char *name, const char *value)
{
    fprintf(f, " %s=\"", name);
    xml_escaped(f, value);
    fputc('"', f);
}

static void xml_number(FILE *f, const char *name, double v)
{
    if (isfinite(v))
        fprintf(f, " %s=\"%.6g\"", name, v);
}

static const char *legend_name(int legend)
{
    static const char *const name[] = {"none", "top right", "top left", "bottom right",
                                       "bottom left", "above"};
    return name[legend];
}

/* An axis's range as shown, in its own unit (not log10). */
static void axis_range(FILE *f, const char *which, const plot_axis *a, double lo, double hi)
{
    char name[32];
    snprintf(name, sizeof name, "%s-scale", which);
    xml_attribute(f, name, a->log ? "log" : "linear");
    snprintf(name, sizeof name, "%s-from", which);
    xml_number(f, name, a->log ? pow(10, lo) : lo);
    snprintf(name, sizeof name, "%s-to", which);
    xml_number(f, name, a->log ? pow(10, hi) : hi);
}

/* What the picture shows, as text: <title>, a <desc> in words and a
   <metadata> element with a <bs:panel> per panel (see plot.h). */
static void svg_description(FILE *f, const plot_figure *fig, const plot_layout *lay)
{
    fputs("\n<title>", f);
    xml_escaped(f, fig->title);
    fputs("</title>\n<desc>", f);
    for (int i = 0; i < fig->n_panels; i++) {
        const plot_panel_layout *pl = &lay->panels[i];
        const plot_axis *x = &fig->panels[i].x;
        fprintf(f, "%sPanel %d: ", i ? "\n" : "", i + 1);
        xml_escaped(f, pl->ylabel);
        fputs(" against ", f);
        xml_escaped(f, pl->xlabel);
        fprintf(f, ", %.6g to %.6g.", x->log ? pow(10, pl->x0) : pl->x0,
                x->log ? pow(10, pl->x1) : pl->x1);
    }
    fprintf(f, "</desc>\n<metadata>\n<bs:figure xmlns:bs=\"urn:blocksim:plot\"");
    xml_attribute(f, "kind", fig->kind);
    fprintf(f, " panels=\"%d\" width=\"%d\" height=\"%d\" width-pt=\"%.1f\" height-pt=\"%.1f\">\n",
            fig->n_panels, lay->width, lay->height, lay->width_pt, lay->height_pt);
    for (int i = 0; i < fig->n_panels; i++) {
        const plot_panel *p = &fig->panels[i];
        const plot_panel_layout *pl = &lay->panels[i];
        fprintf(f, "<bs:panel index=\"%d\" group=\"%d\"", i + 1, p->group);
        xml_attribute(f, "heading", p->heading);
        xml_attribute(f, "x-title", pl->xlabel);
        axis_range(f, "x", &p->x, pl->x0, pl->x1);
        xml_attribute(f, "y-title", pl->ylabel);
        axis_range(f, "y", &p->y, pl->y0, pl->y1);
        xml_attribute(f, "legend", legend_name(pl->legend));
        xml_number(f, "shade-from", p->shade_from);
        xml_number(f, "shade-to", p->shade_to);
        fputs(">\n", f);
        for (int k = 0; k < p->n_series; k++) {
            const plot_series *s = &p->s[k];
            fputs("<bs:series", f);
            xml_attribute(f, "label", s->label);
            fprintf(f, " points=\"%ld\"", s->n);
            xml_number(f, "band-from", s->band_mean - s->band_amplitude);
            xml_number(f, "band-to", s->band_mean + s->band_amplitude);
            fputs("/>\n", f);
        }
        for (int m = 0; p->marks && m < fig->n_marks; m++) {
            fputs("<bs:mark", f);
            xml_number(f, "x", fig->marks[m].x);
            xml_attribute(f, "label", fig->marks[m].label);
            fputs("/>\n", f);
        }
        fputs("</bs:panel>\n", f);
    }
    fputs("</bs:figure>\n</metadata>", f);
}

/* Put the description right after the SVG's <svg ...> tag (the file is
   rewritten in place: it is still a temporary). */
static int svg_describe(const char *path, const char *final, const plot_figure *fig,
                        const plot_layout *lay, char *err, size_t err_size)
{
    size_t size = 0;
    char *text = bs_cli_slurp(path, &size);
    char *open_tag = text ? strstr(text, "<svg") : NULL;
    char *end = open_tag ? strchr(open_tag, '>') : NULL;
    if (!end) {
        free(text);
        snprintf(err, err_size, "%s: PLplot did not write an SVG document", final);
        return BS_PLOT_E_FILE;
    }
    FILE *out = fopen(path, "wb");
    int ok = out != NULL;
    if (ok) {
        fwrite(text, 1, (size_t)(end + 1 - text), out);
        svg_description(out, fig, lay);
        fwrite(end + 1, 1, size - (size_t)(end + 1 - text), out);
        ok = fclose(out) == 0;
    }
    free(text);
    if (!ok) {
        snprintf(err, err_size, "cannot write %s: %s", final, strerror(errno));
        return BS_PLOT_E_FILE;
    }
    return 0;
}

/* Both pictures, under temporary names; renamed to <base>.png/.svg only
   when both are whole, removed otherwise, so a failure leaves nothing. */
static int write_pictures(const plot_figure *fig, const plot_layout *lay, const char *base,
                          char *err, size_t err_size)
{
    char png[4096], svg[4096], png_tmp[4200] = "", svg_tmp[4200] = "";
    if (snprintf(png, sizeof png, "%s.png", base) >= (int)sizeof png ||
        snprintf(svg, sizeof svg, "%s.svg", base) >= (int)sizeof svg) {
        snprintf(err, err_size, "cannot write %s.png: the name is too long", base);
        return BS_PLOT_E_FILE;
    }
    int rc = temporary(png, png_tmp, sizeof png_tmp, err, err_size);
    if (rc == 0)
        rc = temporary(svg, svg_tmp, sizeof svg_tmp, err, err_size);
    char message[300];
    if (rc == 0 && plot_render(fig, lay, "pngcairo", png_tmp, message, sizeof message))
        snprintf(err, err_size, "cannot draw %s: %s", png, message), rc = BS_PLOT_E_INPUT;
    if (rc == 0 && plot_render(fig, lay, "svgcairo", svg_tmp, message, sizeof message))
        snprintf(err, err_size, "cannot draw %s: %s", svg, message), rc = BS_PLOT_E_INPUT;
    if (rc == 0)
        rc = svg_describe(svg_tmp, svg, fig, lay, err, err_size);
    if (rc == 0 && (rename(png_tmp, png) != 0 || rename(svg_tmp, svg) != 0)) {
        snprintf(err, err_size, "cannot write %s: %s", base, strerror(errno));
        remove(png);
        rc = BS_PLOT_E_FILE;
    }
    if (rc) {
        if (png_tmp[0])
            remove(png_tmp);
        if (svg_tmp[0])
            remove(svg_tmp);
    }
    return rc;
}

/* The module's table of entry points, for plot_loader.c (the blocksim
   program loads this file's code only when something is drawn). */
BS_PLOT_EXPORT const bs_plot_module bs_plot_module_v1 = {
    BS_PLOT_MODULE_VERSION, bs_plot_table_draw, bs_plot_csv, bs_plot_results,
};

/* What PLplot cannot draw or the figure cannot use, refused before
   anything is written. */
static int table_check(const bs_plot_table *t, const bs_plot_options *o, char *err,
                       size_t err_size)
{
    if (!t || t->cols < 2 || !t->names || t->rows < 0 || (t->rows > 0 && !t->v)) {
        snprintf(err, err_size, "a table needs names and at least two columns");
        return -1;
    }
    for (int k = 0; k < t->cols; k++) {
        const char *unit = t->units ? t->units[k] : NULL;
        const char *bad = !t->names[k] ? "has no name"
                          : plot_utf8_invalid(t->names[k]) != (size_t)-1 ? "name is not UTF-8 text"
                          : unit && plot_utf8_invalid(unit) != (size_t)-1 ? "unit is not UTF-8 text"
                          : NULL;
        if (bad) {
            snprintf(err, err_size, "column %d %s", k + 1, bad);
            return -1;
        }
    }
    const char *bad = o->title && plot_utf8_invalid(o->title) != (size_t)-1 ? "the title"
                      : o->name && plot_utf8_invalid(o->name) != (size_t)-1 ? "the name" : NULL;
    if (bad) {
        snprintf(err, err_size, "%s is not UTF-8 text", bad);
        return -1;
    }
    if (o->n_marks < 0 || (o->n_marks > 0 && !o->marks) || o->n_bands < 0 ||
        (o->n_bands > 0 && !o->bands)) {
        snprintf(err, err_size, "marks or bands counted but not given");
        return -1;
    }
    for (int m = 0; m < o->n_marks; m++) {
        const char *label = o->marks[m].label;
        const char *wrong = !isfinite(o->marks[m].omega) ? "its frequency is not a number"
                            : label && plot_utf8_invalid(label) != (size_t)-1
                                ? "its label is not UTF-8 text" : NULL;
        if (wrong) {
            snprintf(err, err_size, "mark %d: %s", m + 1, wrong);
            return -1;
        }
    }
    for (int b = 0; b < o->n_bands; b++)
        if (!o->bands[b].signal || plot_utf8_invalid(o->bands[b].signal) != (size_t)-1) {
            snprintf(err, err_size, "band %d: its signal's name is missing or not UTF-8 text",
                     b + 1);
            return -1;
        }
    return 0;
}

/* Draw t; messages about its content name `source` (the CSV) when given. */
static int draw_table(const bs_plot_table *t, const char *source, const char *base,
                      const bs_plot_options *opt, char *err, size_t err_size)
{
    bs_plot_options o = opt ? *opt : bs_plot_defaults();
    err[0] = 0;
    for (int side = 0; side < 2; side++) {
        int n = side ? o.height : o.width;
        if (n && (n < 100 || n > 20000)) {
            snprintf(err, err_size, "picture %s %d: expected 100 to 20000 pixels",
                     side ? "height" : "width", n);
            return BS_PLOT_E_INPUT;
        }
    }
    char message[512] = "";
    if (table_check(t, &o, message, sizeof message)) {
        snprintf(err, err_size, "%s: %s", source ? source : base, message);
        return BS_PLOT_E_INPUT;
    }
    plot_figure fig;
    int rc = plot_build_figure(&fig, t, base, &o, message, sizeof message);
    if (rc)
        snprintf(err, err_size, "%s: %s", source ? source : base, message);
    else {
        plot_layout *lay = malloc(sizeof *lay);
        if (!lay) {
            snprintf(err, err_size, "out of memory");
            rc = BS_PLOT_E_FILE;
        } else {
            plot_layout_figure(&fig, o.width ? o.width : 960,
                               o.height ? o.height : plot_default_height(&fig), lay);
            rc = write_pictures(&fig, lay, base, err, err_size);
        }
        free(lay);
    }
    plot_figure_free(&fig);
    return rc;
}

int bs_plot_table_draw(const bs_plot_table *t, const char *base, const bs_plot_options *opt,
                       char *err, size_t err_size)
{
    return draw_table(t, NULL, base, opt, err, err_size);
}

int bs_plot_csv(const char *csv, const char *base, const bs_plot_options *opt, char *err,
                size_t err_size)
{
    table t;
    int rc = table_read(csv, &t, err, err_size);
    if (rc)
        return rc;
    bs_plot_table view = {(const char *const *)t.names, NULL, t.cols, t.rows, t.v};
    rc = draw_table(&view, csv, base, opt, err, err_size);
    table_free(&t);
    return rc;
}

/* The file table t was written as (its block's CSV), or NULL. */
static const char *written_as(const bs_results *r, const bs_table *t)
{
    for (int i = 0; i < bs_results_file_count(r); i++) {
        const char *block;
        const char *path = bs_results_file(r, i, &block);
        size_t n = strlen(path);
        if (strcmp(block, bs_table_block(t)) == 0 && n > 4 && strcmp(path + n - 4, ".csv") == 0)
            return path;
    }
    return NULL;
}

/* The steady bands of a scope's signals, from the values it reported. */
static int steady_bands(const bs_results *r, const bs_table *t, bs_plot_band *bands, int max)
{
    int n = 0;
    for (int c = 1; c < bs_table_columns(t) && n < max; c++) {
        double center, amplitude;
        const char *label = bs_table_label(t, c);
        if (bs_results_get(r, bs_table_block(t), label, "center", &center) == 0 &&
            bs_results_get(r, bs_table_block(t), label, "amplitude", &amplitude) == 0)
            bands[n++] = (bs_plot_band){label, center, amplitude};
    }
    return n;
}

int bs_plot_results(const bs_results *r, const bs_model *m, const bs_plot_options *opt,
                    int bands)
{
    int failures = 0;
    bs_parts *parts = NULL;
    bs_error perr;
    if (m && opt && opt->n_marks && bs_model_parts(m, &parts, &perr) != 0)
        parts = NULL;
    bs_plot_mark kept[64];
    for (int i = 0; i < bs_results_table_count(r); i++) {
        const bs_table *t = bs_results_table(r, i);
        const char *path = written_as(r, t);
        int cols = bs_table_columns(t);
        if (!path || cols < 2)
            continue;
        const char **names = malloc((size_t)cols * sizeof *names);
        const char **units = malloc((size_t)cols * sizeof *units);
        bs_plot_band *band = malloc((size_t)cols * sizeof *band);
        if (!names || !units || !band) {
            free(names), free(units), free(band);
            fprintf(stderr, "blocksim: plot: out of memory\n");
            failures++;
            continue;
        }
        for (int c = 0; c < cols; c++) {
            names[c] = bs_table_label(t, c);
            units[c] = bs_table_unit(t, c);
        }
        bs_plot_table drawn = {names, units, cols, bs_table_rows(t), bs_table_data(t)};
        bs_plot_options o = opt ? *opt : bs_plot_defaults();
        o.name = bs_table_block(t);
        if (strcmp(names[0], "t") != 0)
            o.from = o.to = NAN;  /* run's --from/--to are times: not a spectrum's x */
        const double *from = m ? bs_model_block_numbers(m, o.name, "plot_from", NULL, NULL)
                               : NULL;
        const double *to = m ? bs_model_block_numbers(m, o.name, "plot_to", NULL, NULL) : NULL;
        if (from)
            o.from = *from;
        if (to)
            o.to = *to;
        if (bands && strcmp(bs_table_type(t), "scope") == 0) {
            o.bands = band;
            o.n_bands = steady_bands(r, t, band, cols);
        }
        if (o.n_marks) {          /* a part's marks on its own tables only */
            int b = parts ? bs_model_block_index(m, o.name) : -1;
            int part = b >= 0 ? bs_parts_of_block(parts, b) : -1;
            int n = 0;
            for (int k = 0; k < o.n_marks && n < 64; k++)
                if (o.marks[k].part < 0 || part < 0 || o.marks[k].part == part)
                    kept[n++] = o.marks[k];
            o.marks = kept;
            o.n_marks = n;
        }
        char base[4096], err[1024];
        snprintf(base, sizeof base, "%.*s", (int)(strlen(path) - 4), path);
        if (bs_plot_table_draw(&drawn, base, &o, err, sizeof err)) {
            fprintf(stderr, "blocksim: plot: %s\n", err);
            failures++;
        }
        free(names);
        free(units);
        free(band);
    }
    bs_parts_free(parts);
    return failures;
}

