/*
 * test_plot.c -- the pictures: bs_plot_csv on scope, psd and sweep CSVs,
 * `blocksim run --plot` (also of a failed run) and `blocksim plot`.
 *
 * A PNG is well formed here when it has the PNG signature, an IHDR chunk
 * first with the requested width and height, and ends with IEND; an SVG
 * when its tags nest (a small checker: every <tag> closed in order, the
 * root <svg>) and its <title> is the plot's title.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "test.h"
#include "util.h"
#include "plot.h"

/* ---- Checking the files ----------------------------------------------------- */

static unsigned char *read_all(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    unsigned char *buf = NULL;
    size_t cap = 0;
    *size = 0;
    for (;;) {
        if (*size + 65536 + 1 > cap) {
            cap = 2 * cap + 65536 + 1;
            buf = realloc(buf, cap);
        }
        size_t n = fread(buf + *size, 1, 65536, f);
        *size += n;
        if (n == 0)
            break;
    }
    fclose(f);
    buf[*size] = 0;
    return buf;
}

static uint32_t big_endian(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* 1 if path is a PNG of width x height (a failure names what is wrong). */
static int png_ok(const char *path, uint32_t width, uint32_t height, int line)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char iend[8] = {0, 0, 0, 0, 'I', 'E', 'N', 'D'};
    size_t n = 0;
    unsigned char *png = read_all(path, &n);
    const char *wrong = !png ? "cannot be read"
                        : n < 8 + 25 + 12 || memcmp(png, signature, 8) ? "has no PNG signature"
                        : memcmp(png + 12, "IHDR", 4) ? "does not start with IHDR"
                        : big_endian(png + 16) != width || big_endian(png + 20) != height
                              ? "has the wrong size"
                        : memcmp(png + n - 12, iend, 8) ? "does not end with IEND" : NULL;
    if (wrong)
        bs_test_fail(__FILE__, line, "%s %s (%ux%u wanted, %ux%u found)", path, wrong, width,
                     height, png && n > 24 ? big_endian(png + 16) : 0,
                     png && n > 24 ? big_endian(png + 20) : 0);
    free(png);
    return !wrong;
}

/* Do the tags of an XML document nest, with root `root`?  Comments,
   <?...?> and <!...> are skipped, <x/> closes itself. */
static const char *xml_nesting(const char *text, const char *root)
{
    const char *stack[64];
    size_t len[64];
    int depth = 0, roots = 0;
    for (const char *p = strchr(text, '<'); p; p = strchr(p + 1, '<')) {
        if (p[1] == '?' || p[1] == '!')
            continue;
        const char *end = strchr(p, '>');
        if (!end)
            return "a tag is not closed by '>'";
        int closing = p[1] == '/';
        const char *name = p + 1 + closing;
        size_t n = strcspn(name, " \t\r\n/>");
        if (closing) {
            if (depth == 0 || len[depth - 1] != n || strncmp(stack[depth - 1], name, n))
                return "a closing tag does not match its opening tag";
            depth--;
        } else if (end[-1] != '/') {
            if (depth == 0 && (roots++ || strncmp(name, root, n) || strlen(root) != n))
                return "the document's root is not the expected one";
            if (depth == 64)
                return "tags nest too deep";
            stack[depth] = name;
            len[depth++] = n;
        }
        p = end;
    }
    return depth ? "a tag is never closed" : roots ? NULL : "no root element";
}

static int svg_ok(const char *path, const char *title, int line)
{
    size_t n = 0;
    char *svg = (char *)read_all(path, &n);
    char want[512];
    snprintf(want, sizeof want, "<title>%s</title>", title);
    const char *open = svg ? strstr(svg, "<svg") : NULL;
    const char *close = svg ? strstr(svg, "</svg>") : NULL;
    const char *wrong = !svg ? "cannot be read" : !open ? "has no <svg ...>"
                        : !close ? "has no </svg>" : xml_nesting(svg, "svg");
    if (!wrong && !strstr(open, want))
        wrong = "does not hold the title";
    if (wrong)
        bs_test_fail(__FILE__, line, "%s %s (title wanted: %s)", path, wrong, want);
    free(svg);
    return !wrong;
}

#define CHECK_PNG(path, w, h) png_ok(path, w, h, __LINE__)
#define CHECK_SVG(path, title) svg_ok(path, title, __LINE__)

static char *tmp_text(const char *name)
{
    char path[1024];
    size_t n;
    snprintf(path, sizeof path, "%s/%s", bs_test_tmpdir, name);
    return (char *)read_all(path, &n);
}

/* Write text to tmpdir/dir/name (dir created); the path in buf. */
static void write_file(const char *dir, const char *name, const char *text, char *buf,
                       size_t size)
{
    snprintf(buf, size, "%s/%s", bs_test_tmpdir, dir);
    mkdir(buf, 0777);
    snprintf(buf, size, "%s/%s/%s", bs_test_tmpdir, dir, name);
    FILE *f = fopen(buf, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* The number of entries in tmpdir/dir that are not "." or ".." and do not
   end in ".csv": pictures and temporaries. */
static int pictures_in(const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", bs_test_tmpdir, dir);
    DIR *d = opendir(path);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d)) != NULL;) {
        size_t len = strlen(e->d_name);
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
             !(len > 4 && strcmp(e->d_name + len - 4, ".csv") == 0);
    }
    if (d)
        closedir(d);
    return n;
}

/* The SVG's metadata: the number of panels, and attribute `name` of
   panel `index` (1-based) or of the figure (index 0), "" if absent (in a
   static buffer, XML entities as written). */
static int svg_panels(const char *svg)
{
    int n = 0;
    for (const char *p = svg; (p = strstr(p, "<bs:panel ")) != NULL; p++)
        n++;
    return n;
}

static const char *svg_attribute(const char *svg, int index, const char *name)
{
    static char value[512];
    char tag[64], key[80];
    if (index)
        snprintf(tag, sizeof tag, "<bs:panel index=\"%d\"", index);
    else
        snprintf(tag, sizeof tag, "<bs:figure ");
    snprintf(key, sizeof key, " %s=\"", name);
    const char *start = strstr(svg, tag), *end = start ? strchr(start, '>') : NULL;
    const char *at = start ? strstr(start, key) : NULL;
    value[0] = 0;
    if (at && at < end) {
        at += strlen(key);
        snprintf(value, sizeof value, "%.*s", (int)strcspn(at, "\""), at);
    }
    return value;
}

/* The text of tmpdir/dir/name (to be freed). */
static char *svg_of(const char *dir, const char *name)
{
    char path[1024];
    size_t n;
    snprintf(path, sizeof path, "%s/%s/%s", bs_test_tmpdir, dir, name);
    return (char *)read_all(path, &n);
}

#define CHECK_ATTR(svg, index, name, want) \
    CHECK_STR(svg ? svg_attribute(svg, index, name) : NULL, want)

/* ---- The tests --------------------------------------------------------------- */

/* A scope with two signals, at a requested size. */
void test_plot_scope(void)
{
    CHECK(bs_test_run("tests/models/sinks_scope.yaml", NULL, "plot_scope", NULL) == 0);
    char csv[1024], base[1024], png[1100], svg[1100], err[512];
    snprintf(csv, sizeof csv, "%s", bs_test_out("plot_scope", "sc.csv"));
    snprintf(base, sizeof base, "%s", bs_test_out("plot_scope", "sc"));
    snprintf(png, sizeof png, "%s.png", base);
    snprintf(svg, sizeof svg, "%s.svg", base);
    bs_plot_options o = bs_plot_defaults();
    o.width = 800;
    o.height = 500;
    CHECK(bs_plot_csv(csv, base, &o, err, sizeof err) == 0);
    CHECK_PNG(png, 800, 500);
    CHECK_SVG(svg, "scope 'sc'");
    /* the default size, a given title (PLplot's '#' escapes and XML's &) */
    o = bs_plot_defaults();
    o.title = "#1 & <two>";
    CHECK(bs_plot_csv(csv, base, &o, err, sizeof err) == 0);
    CHECK_PNG(png, 960, 600);
    CHECK_SVG(svg, "#1 &amp; &lt;two&gt;");
}

/* A PSD, on its log density axis. */
void test_plot_psd(void)
{
    CHECK(bs_test_run("tests/models/sinks_welch.yaml", NULL, "plot_psd", NULL) == 0);
    char csv[1024], base[1024], png[1100], svg[1100], err[512];
    snprintf(csv, sizeof csv, "%s", bs_test_out("plot_psd", "hann.csv"));
    snprintf(base, sizeof base, "%s/plot_psd_hann", bs_test_tmpdir);
    snprintf(png, sizeof png, "%s.png", base);
    snprintf(svg, sizeof svg, "%s.svg", base);
    bs_plot_options o = bs_plot_defaults();
    o.name = "hann";
    CHECK(bs_plot_csv(csv, base, &o, err, sizeof err) == 0);
    CHECK_PNG(png, 960, 600);
    CHECK_SVG(svg, "psd 'hann'");
}

/* Errors are messages, not exits: a missing file, a bad size, a
   directory that cannot be written. */
void test_plot_errors(void)
{
    char err[512];
    bs_plot_options o = bs_plot_defaults();
    CHECK(bs_plot_csv("/nonexistent/x.csv", "/tmp/x", &o, err, sizeof err) == -1);
    CHECK(strstr(err, "cannot open /nonexistent/x.csv") != NULL);
    CHECK(bs_test_run("tests/models/sinks_scope.yaml", NULL, "plot_errors", NULL) == 0);
    char csv[1024];
    snprintf(csv, sizeof csv, "%s", bs_test_out("plot_errors", "sc.csv"));
    CHECK(bs_plot_csv(csv, "/nonexistent/dir/sc", &o, err, sizeof err) == -1);
    CHECK(strstr(err, "cannot write /nonexistent/dir/sc.png") != NULL);
    o.width = 10;
    CHECK(bs_plot_csv(csv, "/tmp/x", &o, err, sizeof err) == BS_PLOT_E_INPUT);
    CHECK(strstr(err, "picture width 10: expected 100 to 20000 pixels") != NULL);
}

/* run --plot: a PNG and an SVG beside every CSV, and stdout stays the
   summary (PLplot prints nothing). */
void test_plot_run_option(void)
{
    char args[2048], path[1024];
    snprintf(args, sizeof args, "run models/example.yaml --json --plot --out '%s/plot_run'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_run") == 0);
    const char *names[] = {"scope", "spectrum"};
    const char *titles[] = {"scope 'scope'", "psd 'spectrum'"};
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/plot_run/%s.png", bs_test_tmpdir, names[i]);
        CHECK_PNG(path, 960, 600);
        snprintf(path, sizeof path, "%s/plot_run/%s.svg", bs_test_tmpdir, names[i]);
        CHECK_SVG(path, titles[i]);
    }
    char *out = tmp_text("plot_run.out"), *err = tmp_text("plot_run.err");
    CHECK(out && out[0] == '{' && strchr(out, '\n') == out + strlen(out) - 1);
    CHECK(err && err[0] == 0);
    free(out);
    free(err);
}

/* A failed run plots what it has, under the .partial names. */
void test_plot_partial(void)
{
    char args[2048], path[1024];
    snprintf(args, sizeof args, "run tests/models/plot_blowup.yaml --plot --out '%s/plot_partial'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_partial") == 1);
    snprintf(path, sizeof path, "%s/plot_partial/growth.partial.png", bs_test_tmpdir);
    CHECK_PNG(path, 960, 600);
    snprintf(path, sizeof path, "%s/plot_partial/growth.partial.svg", bs_test_tmpdir);
    CHECK_SVG(path, "scope 'growth' (partial run)");
}

/* blocksim plot: re-plot CSVs into a directory, with a title and size;
   a sweep table draws its metrics; freqresp --csv FILE --plot draws a
   Bode plot beside FILE, and `blocksim plot` knows that CSV too. */
void test_plot_command(void)
{
    char args[4096], path[2048], dir[1024];
    snprintf(dir, sizeof dir, "%s/plot_cmd", bs_test_tmpdir);
    CHECK(bs_test_run("tests/models/sinks_scope.yaml", NULL, "plot_cmd_run", NULL) == 0);
    snprintf(args, sizeof args, "plot '%s' --out '%s' --title 'Two signals' --size 640x400",
             bs_test_out("plot_cmd_run", "sc.csv"), dir);
    CHECK(bs_test_cli(args, "plot_cmd") == 0);
    snprintf(path, sizeof path, "%s/sc.png", dir);
    CHECK_PNG(path, 640, 400);
    snprintf(path, sizeof path, "%s/sc.svg", dir);
    CHECK_SVG(path, "Two signals");

    snprintf(args, sizeof args, "sweep tests/models/sweep_oscillator.yaml --param c=0.5,1,2 "
             "--param A=1,2 --metric amplitude:position --metric max:both.v --stop-time 30 "
             "--csv '%s/plot_sweep.csv'", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_sweep_run") == 0);
    snprintf(args, sizeof args, "plot '%s/plot_sweep.csv'", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_sweep") == 0);
    snprintf(path, sizeof path, "%s/plot_sweep.png", bs_test_tmpdir);
    CHECK_PNG(path, 960, 600);
    snprintf(path, sizeof path, "%s/plot_sweep.svg", bs_test_tmpdir);
    CHECK_SVG(path, "sweep 'plot_sweep' over c");

    snprintf(args, sizeof args, "freqresp models/suspension.yaml --input fig11_y1 "
             "--input 'fig11_y1dot*s' --output fig11_x,fig11_theta --from 0.5 --to 100 "
             "--points 50 --csv '%s/plot_bode.csv' --plot", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_bode") == 0);
    snprintf(path, sizeof path, "%s/plot_bode.png", bs_test_tmpdir);
    CHECK_PNG(path, 960, 600);
    snprintf(path, sizeof path, "%s/plot_bode.svg", bs_test_tmpdir);
    CHECK_SVG(path, "frequency response 'plot_bode'");
    char *bode_err = tmp_text("plot_bode.err");
    CHECK(bode_err && bode_err[0] == 0);           /* PLplot is silent */
    free(bode_err);
    snprintf(args, sizeof args, "plot '%s/plot_bode.csv' --out '%s' --title 'Bode: x, theta'",
             bs_test_tmpdir, dir);
    CHECK(bs_test_cli(args, "plot_bode_again") == 0);
    snprintf(path, sizeof path, "%s/plot_bode.svg", dir);
    CHECK_SVG(path, "Bode: x, theta");
    CHECK(bs_test_cli("freqresp models/suspension.yaml --input fig11_y1 --output fig11_x "
                      "--plot", "plot_bode_no_csv") == 2);
    char *no_csv = tmp_text("plot_bode_no_csv.err");
    CHECK(no_csv && strstr(no_csv, "--plot draws the --csv file") != NULL);
    free(no_csv);

    CHECK(bs_test_cli("plot", "plot_none") == 2);
    CHECK(bs_test_cli("plot x.csv --size 5x5", "plot_size") == 2);
    CHECK(bs_test_cli("plot /nonexistent.csv", "plot_missing") == 1);
}

/* What cannot be drawn is refused (exit status 2) with the file, line and
   column, and nothing is left behind: a header that is not UTF-8 (PLplot
   would abort mid-picture), a field that is not a number, rows with too
   many or too few fields.  A sweep's status column holds words, an empty
   field is a gap: both are drawn. */
void test_plot_refusals(void)
{
    static const struct {
        const char *name, *text, *message;
    } cases[] = {
        {"utf8.csv", "# a comment\nt,x\xff [mm]\n0,1\n1,2\n",
         "utf8.csv:2:2: the column name 'x\\xff [mm]' is not UTF-8 text (byte 2)"},
        {"text.csv", "t,x,y\n0,1,2\n1,abc,3\n", "text.csv:3:2: 'abc' is not a number (column 'x')"},
        {"long.csv", "t,x\n0,1\n1,2,3\n", "long.csv:3:3: 3 fields where the header has 2"},
        {"short.csv", "t,x,y\r\n0,1,2\r\n\r\n1,2\r\n",
         "short.csv:4:3: 2 fields where the header has 3"},
        {"one.csv", "t\n0\n", "one.csv:1:1: expected a header of at least two columns"},
    };
    char path[1024], args[2048];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        write_file("plot_refuse", cases[i].name, cases[i].text, path, sizeof path);
        snprintf(args, sizeof args, "plot '%s'", path);
        CHECK(bs_test_cli(args, "plot_refuse") == 2);
        const char *err = bs_test_text("plot_refuse", "err");
        if (!strstr(err, cases[i].message))
            bs_test_fail(__FILE__, __LINE__, "%s: message %s, want %s", cases[i].name, err,
                         cases[i].message);
        CHECK(strstr(err, "PLPLOT") == NULL);
        CHECK(pictures_in("plot_refuse") == 0);
    }
    /* the library call says the same, and an earlier picture stays whole */
    char err[512];
    write_file("plot_refuse", "good.csv", "t,x\n0,1\n1,2\n", path, sizeof path);
    char base[1100], png[1200];
    snprintf(base, sizeof base, "%s/plot_refuse/text", bs_test_tmpdir);
    snprintf(png, sizeof png, "%s.png", base);
    CHECK(bs_plot_csv(path, base, NULL, err, sizeof err) == 0);
    CHECK_PNG(png, 960, 600);
    snprintf(path, sizeof path, "%s/plot_refuse/text.csv", bs_test_tmpdir);
    CHECK(bs_plot_csv(path, base, NULL, err, sizeof err) == BS_PLOT_E_INPUT);
    CHECK(strstr(err, "text.csv:3:2: 'abc' is not a number") != NULL);
    CHECK_PNG(png, 960, 600);
    CHECK(pictures_in("plot_refuse") == 2);
    /* a table in memory with a name that is not UTF-8 */
    const char *names[] = {"t", "x\xc3("};
    double v[] = {0, 1, 1, 2};
    bs_plot_table table = {names, NULL, 2, 2, v};
    snprintf(base, sizeof base, "%s/plot_refuse/memory", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&table, base, NULL, err, sizeof err) == BS_PLOT_E_INPUT);
    CHECK(strstr(err, "column 2 name is not UTF-8 text") != NULL);
    CHECK(pictures_in("plot_refuse") == 2);
    /* gaps and a sweep's words are fine */
    write_file("plot_refuse", "gap.csv", "t,x\n0,1\n1,\n2,3\n", path, sizeof path);
    snprintf(args, sizeof args, "plot '%s'", path);
    CHECK(bs_test_cli(args, "plot_refuse_gap") == 0);
    write_file("plot_refuse", "sweep.csv", "index,variants,c,amplitude:x [mm],status\n"
               "0,2,1,0.5,complete\n1,2,2,,failed: no\n", path, sizeof path);
    snprintf(args, sizeof args, "plot '%s'", path);
    CHECK(bs_test_cli(args, "plot_refuse_sweep") == 0);
    CHECK(pictures_in("plot_refuse") == 6);
}

/* Units: signals of different units go to stacked panels, each titled
   with its names and unit, a legend only where several lines share one;
   the columns' brackets or the table's units[] give them.  Small numbers
   are scaled by a power of ten that the axis title states. */
void test_plot_units(void)
{
    char path[1024], args[2048];
    FILE *f;
    snprintf(path, sizeof path, "%s/plot_units", bs_test_tmpdir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/plot_units/two.csv", bs_test_tmpdir);
    if ((f = fopen(path, "w")) != NULL) {
        fprintf(f, "t,x [mm],theta [mrad],v [mm]\n");
        for (int i = 0; i <= 400; i++) {
            double t = i * 0.025;
            fprintf(f, "%g,%g,%g,%g\n", t, 0.8 * sin(3 * t) * exp(-0.2 * t), 2e4 * cos(3 * t),
                    0.5 * sin(3 * t + 1));
        }
        fclose(f);
    }
    snprintf(args, sizeof args, "plot '%s'", path);
    CHECK(bs_test_cli(args, "plot_units") == 0);
    char *svg = svg_of("plot_units", "two.svg");
    CHECK(svg && svg_panels(svg) == 2);
    CHECK_ATTR(svg, 0, "kind", "scope");
    CHECK_ATTR(svg, 1, "y-title", "x, v [mm]");
    CHECK_ATTR(svg, 2, "y-title", "theta [mrad]");
    CHECK_ATTR(svg, 1, "x-title", "t [s]");
    CHECK_ATTR(svg, 1, "x-from", "0");
    CHECK_ATTR(svg, 1, "x-to", "10");
    CHECK(svg && strstr(svg, "<bs:series label=\"v\"") != NULL);
    CHECK_ATTR(svg, 1, "legend", "above");         /* the lines fill every corner */
    CHECK_ATTR(svg, 2, "legend", "none");          /* one line: its axis names it */
    CHECK(svg && strstr(svg, "<desc>Panel 1: x, v [mm] against t [s], 0 to 10.") != NULL);
    free(svg);

    /* a table in memory: units[] where the names have none; tiny values */
    const char *names[] = {"t", "a", "b"}, *units[] = {NULL, "m", "m"};
    double v[3 * 101];
    for (int i = 0; i <= 100; i++) {
        v[3 * i] = i * 0.1;
        v[3 * i + 1] = 3e-4 * sin(i * 0.2) * exp(-0.03 * i);
        v[3 * i + 2] = 2e-4 * exp(-0.1 * i);
    }
    bs_plot_table table = {names, units, 3, 101, v};
    char base[1100], err[512];
    snprintf(base, sizeof base, "%s/plot_units/memory", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&table, base, NULL, err, sizeof err) == 0);
    char png[1200];
    snprintf(png, sizeof png, "%s.png", base);
    CHECK_PNG(png, 960, 600);
    svg = svg_of("plot_units", "memory.svg");
    CHECK(svg && svg_panels(svg) == 1);
    CHECK_ATTR(svg, 1, "y-title", "a, b [×10⁻⁴ m]");
    CHECK_ATTR(svg, 1, "legend", "top right");     /* the decay leaves room there */
    free(svg);

    /* a sweep whose parameter carries its unit */
    snprintf(path, sizeof path, "%s/plot_units/sweep.csv", bs_test_tmpdir);
    if ((f = fopen(path, "w")) != NULL) {
        fprintf(f, "index,variants,c1 [N s/m],k [N/m],amplitude:x [mm],status\n");
        for (int i = 0; i < 6; i++)
            fprintf(f, "%d,6,%d,%d,%g,complete\n", i, 1000 * (1 + i / 2), 100 * (1 + i % 2),
                    0.1 * i);
        fclose(f);
    }
    snprintf(args, sizeof args, "plot '%s'", path);
    CHECK(bs_test_cli(args, "plot_units_sweep") == 0);
    svg = svg_of("plot_units", "sweep.svg");
    CHECK_ATTR(svg, 1, "x-title", "c1 [N s/m]");
    CHECK_ATTR(svg, 1, "y-title", "amplitude [mm]");
    CHECK_ATTR(svg, 1, "heading", "amplitude:x");
    CHECK(svg && strstr(svg, "<bs:series label=\"k = 200 N/m\"") != NULL);
    CHECK(svg && strstr(svg, "<title>sweep 'sweep' over c1</title>") != NULL);
    free(svg);
}

/* Spectra and Bode plots: frequency in Hz (rad/s on request), a PSD in
   its signal's unit squared per Hz, or per rad/s and then divided by
   2 pi; magnitude in dB over phase in degrees. */
void test_plot_spectra(void)
{
    char path[1024], base[1100], err[512];
    snprintf(path, sizeof path, "%s/plot_spectra", bs_test_tmpdir);
    mkdir(path, 0777);
    const char *names[] = {"f_hz", "omega_rad_s", "fig3_x [mm]", "fig3_theta"};
    double v[4 * 200];
    for (int i = 0; i < 200; i++) {
        double hz = 0.05 * (i + 1);
        v[4 * i] = hz;
        v[4 * i + 1] = 2 * 3.14159265358979323846 * hz;
        v[4 * i + 2] = 2 / (1 + pow(hz - 0.8, 2));     /* top: 2 mm^2/Hz at 0.8 Hz */
        v[4 * i + 3] = 0.5 / (1 + hz * hz);
    }
    bs_plot_table table = {names, NULL, 4, 200, v};
    snprintf(base, sizeof base, "%s/plot_spectra/hz", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&table, base, NULL, err, sizeof err) == 0);
    char *svg = svg_of("plot_spectra", "hz.svg");
    CHECK(svg && svg_panels(svg) == 2);            /* mm and an unknown unit */
    CHECK_ATTR(svg, 1, "x-title", "f [Hz]");
    CHECK_ATTR(svg, 1, "y-title", "PSD of fig3_x [mm²/Hz]");
    CHECK_ATTR(svg, 1, "y-scale", "log");
    CHECK_ATTR(svg, 1, "y-to", "10");              /* the whole decade above the top */
    CHECK_ATTR(svg, 2, "y-title", "PSD of fig3_theta [(unit of fig3_theta)²/Hz]");
    free(svg);
    /* a density's own unit, as a psd block's table gives it (caret powers) */
    const char *units[] = {"Hz", "rad/s", "mm^2/Hz", "m s^-2"};
    bs_plot_table given = {names, units, 4, 200, v};
    snprintf(base, sizeof base, "%s/plot_spectra/units", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&given, base, NULL, err, sizeof err) == 0);
    svg = svg_of("plot_spectra", "units.svg");
    CHECK_ATTR(svg, 1, "y-title", "PSD of fig3_x [mm²/Hz]");
    CHECK_ATTR(svg, 2, "y-title", "PSD of fig3_theta [(m s⁻²)²/Hz]");
    free(svg);
    bs_plot_options o = bs_plot_defaults();
    o.freq_unit = BS_PLOT_RAD_S;
    snprintf(base, sizeof base, "%s/plot_spectra/rad", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&table, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_spectra", "rad.svg");
    CHECK_ATTR(svg, 1, "x-title", "ω [rad/s]");
    CHECK_ATTR(svg, 1, "y-title", "PSD of fig3_x [mm²/(rad/s)]");
    CHECK_ATTR(svg, 1, "y-to", "1");               /* 1 / 2 pi: a decade lower */
    CHECK_ATTR(svg, 1, "heading", "density per rad/s: the PSD per Hz ÷ 2π");
    free(svg);

    char args[2048];
    snprintf(args, sizeof args, "freqresp models/suspension.yaml --input fig11_y1 "
             "--input 'fig11_y1dot*s' --output fig11_x --from 0.5 --to 100 --points 50 "
             "--csv '%s/plot_spectra/bode.csv' --plot", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_spectra_bode") == 0);
    svg = svg_of("plot_spectra", "bode.svg");
    CHECK(svg && svg_panels(svg) == 2);
    CHECK_ATTR(svg, 0, "kind", "frequency response");
    CHECK_ATTR(svg, 1, "y-title", "magnitude [dB]");
    CHECK_ATTR(svg, 2, "y-title", "phase [°]");
    CHECK_ATTR(svg, 2, "x-title", "f [Hz]");
    CHECK_ATTR(svg, 2, "x-scale", "log");
    CHECK_ATTR(svg, 1, "legend", "top right");
    free(svg);
}

/* A 60 s record at 0.01 s of y = A sin(17.45 t) after a transient that
   reaches 5 A (the suspension's road response), or of a decay that is
   gone by t = 5 s (its free vibration), in memory. */
typedef struct {
    const char *names[2];
    double v[2 * 6001];
    bs_plot_table t;
} record;

static void record_make(record *r, int steady)
{
    r->names[0] = "t";
    r->names[1] = steady ? "x [mm]" : "theta [rad]";
    for (int i = 0; i <= 6000; i++) {
        double t = i * 0.01;
        r->v[2 * i] = t;
        r->v[2 * i + 1] = steady ? 0.1 * sin(17.45 * t) + 0.5 * exp(-2 * t) * sin(5 * t)
                                 : exp(-1.2 * t) * cos(5.07 * t);
    }
    bs_plot_table t = {r->names, NULL, 2, 6001, r->v};
    r->t = t;
}

/* Windows: --from/--to show that range, the y axis fitting it; without
   one, a record of many periods gets its last 4 below it (the zoomed
   range shaded above), and a decay gone early gets its start. */
void test_plot_windows(void)
{
    char path[1024], base[1100], err[512];
    snprintf(path, sizeof path, "%s/plot_window", bs_test_tmpdir);
    mkdir(path, 0777);
    static record r;
    record_make(&r, 1);
    snprintf(base, sizeof base, "%s/plot_window/road", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&r.t, base, NULL, err, sizeof err) == 0);
    char *svg = svg_of("plot_window", "road.svg");
    CHECK(svg && svg_panels(svg) == 2);
    CHECK_ATTR(svg, 1, "x-from", "0");
    CHECK_ATTR(svg, 1, "x-to", "60");
    CHECK_ATTR(svg, 2, "group", "1");
    CHECK_ATTR(svg, 2, "x-to", "60");
    double period = 2 * 3.14159265358979 / 17.45;
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 2, "x-from") : "0"), 60 - 4 * period, 0, 2e-3);
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 1, "shade-from") : "0"), 60 - 4 * period, 0, 2e-3);
    CHECK(svg && strncmp(svg_attribute(svg, 2, "heading"), "the last 4 periods: t = 58.5",
                         28) == 0);
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 2, "y-to") : "0"), 0.11, 0, 0.002);   /* 0.1 + 5 % */
    free(svg);

    bs_plot_options o = bs_plot_defaults();
    o.zoom = 0;
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_window", "road.svg");
    CHECK(svg && svg_panels(svg) == 1);
    free(svg);

    o = bs_plot_defaults();
    o.from = 10;
    o.to = 12.5;
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_window", "road.svg");
    CHECK(svg && svg_panels(svg) == 1);            /* a window: no zoom */
    CHECK_ATTR(svg, 1, "x-from", "10");
    CHECK_ATTR(svg, 1, "x-to", "12.5");
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 1, "y-to") : "0"), 0.11, 0, 0.002);
    const char *points = svg ? strstr(svg, "<bs:series label=\"x\" points=\"") : NULL;
    long n = points ? atol(points + strlen("<bs:series label=\"x\" points=\"")) : 0;
    CHECK(n >= 251 && n <= 253);   /* the rows inside, and one on each side */
    free(svg);
    o.from = NAN;                  /* open at the start */
    o.to = 2;
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_window", "road.svg");
    CHECK_ATTR(svg, 1, "x-from", "0");
    CHECK_ATTR(svg, 1, "x-to", "2");
    free(svg);
    o.from = 100;
    o.to = 200;
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == BS_PLOT_E_INPUT);
    CHECK(strstr(err, "no data from 100 to 200 s (the table's t runs from 0 to 60)") != NULL);

    record_make(&r, 0);
    snprintf(base, sizeof base, "%s/plot_window/free", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&r.t, base, NULL, err, sizeof err) == 0);
    svg = svg_of("plot_window", "free.svg");
    CHECK(svg && svg_panels(svg) == 2);
    CHECK_ATTR(svg, 2, "heading", "the start, until it settles: t = 0 to 5 s");
    CHECK_ATTR(svg, 2, "x-to", "5");
    CHECK_ATTR(svg, 2, "y-title", "theta [rad]");
    free(svg);

    /* a spectrum's window is in rad/s, shown in Hz */
    const char *names[] = {"f_hz", "omega_rad_s", "x [mm]"};
    double v[3 * 100];
    for (int i = 0; i < 100; i++)
        v[3 * i] = 0.1 * i, v[3 * i + 1] = 2 * 3.14159265358979 * 0.1 * i, v[3 * i + 2] = 1 + i;
    bs_plot_table psd = {names, NULL, 3, 100, v};
    o = bs_plot_defaults();
    o.from = 2 * 3.14159265358979;
    o.to = 4 * 3.14159265358979;
    snprintf(base, sizeof base, "%s/plot_window/psd", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&psd, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_window", "psd.svg");
    CHECK_ATTR(svg, 1, "x-from", "1");
    CHECK_ATTR(svg, 1, "x-to", "2");
    CHECK_ATTR(svg, 1, "y-to", "100");             /* 11 .. 21 inside: the decade above */
    free(svg);
}

/* Marks on spectra and Bode plots, at their frequency in the axis's unit
   (given in rad/s); bands on time plots, at mean -+ amplitude, in view. */
void test_plot_marks_and_bands(void)
{
    char path[1024], base[1100], err[512];
    snprintf(path, sizeof path, "%s/plot_marks", bs_test_tmpdir);
    mkdir(path, 0777);
    const char *names[] = {"f_hz", "omega_rad_s", "x [m]"};
    double v[3 * 100];
    for (int i = 0; i < 100; i++)
        v[3 * i] = 0.05 * (i + 1), v[3 * i + 1] = 2 * 3.14159265358979 * 0.05 * (i + 1),
        v[3 * i + 2] = 1 + i;
    bs_plot_table psd = {names, NULL, 3, 100, v};
    bs_plot_mark marks[] = {{5.07, "mode1", -1}, {6.53, "mode2", -1}, {1000, "far away", -1}};
    bs_plot_options o = bs_plot_defaults();
    o.marks = marks;
    o.n_marks = 3;
    snprintf(base, sizeof base, "%s/plot_marks/psd", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&psd, base, &o, err, sizeof err) == 0);
    char *svg = svg_of("plot_marks", "psd.svg");
    CHECK(svg && strstr(svg, "<bs:mark x=\"0.806916\" label=\"mode1\"/>") != NULL);
    CHECK(svg && strstr(svg, "<bs:mark x=\"1.03928\" label=\"mode2\"/>") != NULL);
    free(svg);
    o.freq_unit = BS_PLOT_RAD_S;
    CHECK(bs_plot_table_draw(&psd, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_marks", "psd.svg");
    CHECK(svg && strstr(svg, "<bs:mark x=\"5.07\" label=\"mode1\"/>") != NULL);
    free(svg);
    marks[0].omega = NAN;
    CHECK(bs_plot_table_draw(&psd, base, &o, err, sizeof err) == BS_PLOT_E_INPUT);
    CHECK(strstr(err, "mark 1: its frequency is not a number") != NULL);

    /* a time plot: marks are not for it, a band is, in both of its groups */
    marks[0].omega = 5.07;
    static record r;
    record_make(&r, 1);
    bs_plot_band band = {"x [mm]", 0, 0.2};
    o = bs_plot_defaults();
    o.marks = marks;
    o.n_marks = 2;
    o.bands = &band;
    o.n_bands = 1;
    snprintf(base, sizeof base, "%s/plot_marks/road", bs_test_tmpdir);
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_marks", "road.svg");
    CHECK(svg && strstr(svg, "<bs:mark") == NULL);
    const char *series = svg ? strstr(svg, "<bs:panel index=\"2\"") : NULL;
    CHECK(series && strstr(series, "band-from=\"-0.2\" band-to=\"0.2\"") != NULL);
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 2, "y-to") : "0"), 0.22, 0, 1e-3);  /* in view */
    free(svg);
    band.signal = "x";             /* the name without its unit will do */
    CHECK(bs_plot_table_draw(&r.t, base, &o, err, sizeof err) == 0);
    svg = svg_of("plot_marks", "road.svg");
    CHECK(svg && strstr(svg, "band-to=\"0.2\"") != NULL);
    free(svg);
}

/* blocksim plot's options: --help, a misspelt option's closest name,
   --from/--to, --freq-unit, --mark (rad/s or Hz), --no-zoom; and --plot
   elsewhere prints nothing more than the command did without it. */
void test_plot_options(void)
{
    CHECK(bs_test_cli("plot --help", "plot_help") == 0);
    CHECK(strncmp(bs_test_text("plot_help", "out"), "usage: blocksim plot CSV...", 27) == 0);
    CHECK(strstr(bs_test_text("plot_help", "out"), "--freq-unit hz|rad/s") != NULL);
    CHECK(bs_test_cli("plot x.csv --tittle T", "plot_typo") == 2);
    CHECK(strstr(bs_test_text("plot_typo", "err"),
                 "unknown option '--tittle' (did you mean '--title'?)") != NULL);
    CHECK(bs_test_cli("plot x.csv --freq-unit khz", "plot_bad_unit") == 2);
    CHECK(bs_test_cli("plot x.csv --mark 5.07", "plot_bad_mark") == 2);
    CHECK(bs_test_cli("plot x.csv --from 3 --to 1", "plot_bad_window") == 2);
    CHECK(bs_test_cli("plot x.csv --from 3x", "plot_bad_number") == 2);

    char args[4096], dir[1024];
    snprintf(dir, sizeof dir, "%s/plot_opt", bs_test_tmpdir);
    snprintf(args, sizeof args, "run models/suspension.yaml --stop-time 30 --out '%s'", dir);
    CHECK(bs_test_cli(args, "plot_opt_run") == 0);
    snprintf(args, sizeof args, "plot '%s/fig8_bounce.csv' --from 28 --to 29.5 --out '%s/w'",
             dir, dir);
    CHECK(bs_test_cli(args, "plot_opt_window") == 0);
    char *svg = svg_of("plot_opt/w", "fig8_bounce.svg");
    CHECK(svg && svg_panels(svg) == 1);
    CHECK_ATTR(svg, 1, "x-from", "28");
    CHECK_ATTR(svg, 1, "x-to", "29.5");
    CHECK_ATTR(svg, 1, "y-title", "fig8_x [mm]");
    free(svg);
    snprintf(args, sizeof args, "plot '%s/fig8_bounce.csv' --no-zoom --out '%s/w'", dir, dir);
    CHECK(bs_test_cli(args, "plot_opt_no_zoom") == 0);
    svg = svg_of("plot_opt/w", "fig8_bounce.svg");
    CHECK(svg && svg_panels(svg) == 1);
    CHECK_ATTR(svg, 1, "x-to", "30");
    free(svg);
    snprintf(args, sizeof args, "plot '%s/fig3_bounce_psd.csv' --freq-unit rad/s --mark "
             "5.07=mode1 --mark 1.04Hz=mode2 --to 10Hz --out '%s/w'", dir, dir);
    CHECK(bs_test_cli(args, "plot_opt_marks") == 0);
    svg = svg_of("plot_opt/w", "fig3_bounce_psd.svg");
    CHECK_ATTR(svg, 1, "x-title", "ω [rad/s]");
    CHECK_CLOSE(atof(svg ? svg_attribute(svg, 1, "x-to") : "0"), 62.8319, 1e-5, 0);
    CHECK(svg && strstr(svg, "<bs:mark x=\"5.07\" label=\"mode1\"/>") != NULL);
    CHECK(svg && strstr(svg, "<bs:mark x=\"6.53451\" label=\"mode2\"/>") != NULL);
    free(svg);

    /* run's --from/--to are a time window: the scopes' pictures show it,
       the spectra's keep their whole frequency range (0.05 Hz to the
       Nyquist frequency, 500 Hz) rather than reading seconds as rad/s */
    snprintf(args, sizeof args, "run models/suspension.yaml --stop-time 20 --plot --from 5 "
             "--to 8 --out '%s/run_window'", dir);
    CHECK(bs_test_cli(args, "plot_opt_run_window") == 0);
    svg = svg_of("plot_opt/run_window", "fig11_bounce.svg");
    CHECK_ATTR(svg, 1, "x-from", "5");
    CHECK_ATTR(svg, 1, "x-to", "8");
    free(svg);
    svg = svg_of("plot_opt/run_window", "fig3_bounce_psd.svg");
    CHECK_ATTR(svg, 1, "x-title", "f [Hz]");
    CHECK_ATTR(svg, 1, "x-to", "500");
    free(svg);

    /* --plot adds pictures, not words */
    const char *variants[][2] = {
        {"run models/example.yaml --out '%s/plain'",
         "run models/example.yaml --plot --out '%s/plain'"},
        {"freqresp models/suspension.yaml --input fig11_y1 --output fig11_x --points 20 "
         "--csv '%s/f.csv'", "freqresp models/suspension.yaml --input fig11_y1 --output fig11_x "
         "--points 20 --csv '%s/f.csv' --plot"},
    };
    for (int i = 0; i < 2; i++) {
        char out[2][65536];
        for (int k = 0; k < 2; k++) {
            snprintf(args, sizeof args, variants[i][k], dir);
            CHECK(bs_test_cli(args, "plot_opt_quiet") == 0);
            snprintf(out[k], sizeof out[k], "%s", bs_test_text("plot_opt_quiet", "out"));
            CHECK(bs_test_text("plot_opt_quiet", "err")[0] == 0);
        }
        if (strcmp(out[0], out[1]) != 0)
            bs_test_fail(__FILE__, __LINE__, "--plot changed what '%s' prints", variants[i][0]);
    }
}

/* ---- The report ------------------------------------------------------------ */

/* The facts tests/tools/report_facts.py found in a report (its stdout). */
static const char *report_fact(const char *facts, const char *line_start)
{
    static char value[512];
    size_t n = strlen(line_start);
    for (const char *p = facts; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL)
        if (strncmp(p, line_start, n) == 0 && p[n] == ' ') {
            size_t len = strcspn(p + n + 1, "\n");
            snprintf(value, sizeof value, "%.*s", (int)(len < 511 ? len : 511), p + n + 1);
            return value;
        }
    return NULL;
}

/* run --report writes one self-contained HTML page: parsed by Python's
   HTML parser (a second reader, not ours), it holds the command, the
   parameters, the status, the summary's numbers (x(10) of the damped
   oscillator against its closed form), and one inline SVG per CSV with
   every reference resolved and no id twice. */
void test_plot_report(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run models/example.yaml --out '%s/report' --report",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "report") == 0);
    CHECK(strstr(bs_test_text("report", "out"), "complete") != NULL);
    snprintf(args, sizeof args, "python3 '%s/tests/tools/report_facts.py' '%s/report/report.html'"
             " > '%s/report.facts'", bs_test_srcdir, bs_test_tmpdir, bs_test_tmpdir);
    int st = system(args);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    char *facts = tmp_text("report.facts");
    CHECK(facts != NULL);
    if (!facts)
        return;
    const char *v;
    CHECK((v = report_fact(facts, "command")) &&
          strstr(v, "blocksim run models/example.yaml --out") && strstr(v, "--report"));
    CHECK((v = report_fact(facts, "param m")) && strcmp(v, "1") == 0);
    CHECK((v = report_fact(facts, "param c")) && strcmp(v, "0.4") == 0);
    CHECK((v = report_fact(facts, "param k")) && strcmp(v, "4") == 0);
    CHECK((v = report_fact(facts, "status")) && strcmp(v, "complete") == 0);
    CHECK((v = report_fact(facts, "figure")) && strcmp(v, "2") == 0);  /* scope, spectrum */
    CHECK((v = report_fact(facts, "dangling")) && strcmp(v, "0") == 0);
    CHECK((v = report_fact(facts, "duplicate")) && strcmp(v, "0") == 0);
    /* x(10) = e^(-2) (cos(wd 10) + 0.1/sqrt(0.99) sin(wd 10)), wd = 2 sqrt(0.99) */
    double wd = 2 * sqrt(0.99), want = exp(-2) * (cos(10 * wd) + 0.1 / sqrt(0.99) * sin(10 * wd));
    v = report_fact(facts, "cell scope x final");
    CHECK(v != NULL);
    if (v)
        CHECK_CLOSE(strtod(v, NULL), want, 1e-6, 0);  /* printed to 7 digits */
    free(facts);
}

/* run --plot --marks: a spectrum is marked with the damped frequencies of
   its own part's modes -- Figure 3's car: the reference's mode1.wd =
   4.967586354 and mode2.wd = 6.168110393 rad/s (the SVG's metadata keeps
   six digits of the Hz) -- and not with another part's sine (Figure 8's
   road, 2.778 Hz). */
void test_plot_marks_by_part(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run models/suspension.yaml --out '%s/marks' --stop-time 20 "
             "--plot --marks", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "plot_marks") == 0);
    char name[256];
    snprintf(name, sizeof name, "marks/fig3_bounce_psd.svg");
    char *svg = tmp_text(name);
    CHECK(svg != NULL);
    if (!svg)
        return;
    double hz[2] = {NAN, NAN};
    const char *labels[2] = {"label=\"mode 1\"", "label=\"mode 2\""};
    for (int i = 0; i < 2; i++) {
        const char *at = strstr(svg, labels[i]);
        CHECK(at != NULL);
        const char *x = NULL;
        for (const char *p = at; p > svg && !x; p--)   /* the mark's x="..." before it */
            if (strncmp(p, "<bs:mark x=\"", 12) == 0)
                x = p + 12;
        if (x)
            hz[i] = strtod(x, NULL);
    }
    CHECK_CLOSE(hz[0], 4.967586354 / (2 * 3.14159265358979), 2e-6, 0);
    CHECK_CLOSE(hz[1], 6.168110393 / (2 * 3.14159265358979), 2e-6, 0);
    CHECK(strstr(svg, "fig8_y1") == NULL);
    CHECK(strstr(svg, "fig11_y1") == NULL);
    free(svg);
}

/* freqresp --plot --marks --freq-unit rad/s: the Bode plot of Figure
   11's car in rad/s, marked with its own part's damped frequencies (the
   reference's 4.967586354 and 6.168110393 rad/s) and its road sine
   (2 pi V / lambda = 2 pi (50 / 3.6) / 5 = 17.4533 rad/s), on both panels,
   and nothing of Figure 8's road; the two flags without --plot are a
   usage error. */
void test_plot_freqresp_marks(void)
{
    char args[2048];
    snprintf(args, sizeof args, "freqresp models/suspension.yaml --input fig11_y1 --output "
             "fig11_x,fig11_theta --csv '%s/bode_marks.csv' --plot --marks --freq-unit rad/s",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "freqresp_marks") == 0);
    char *svg = tmp_text("bode_marks.svg");
    CHECK(svg != NULL);
    if (!svg)
        return;
    CHECK_ATTR(svg, 1, "x-title", "ω [rad/s]");
    CHECK_ATTR(svg, 2, "x-title", "ω [rad/s]");
    const char *want[] = {"<bs:mark x=\"4.96759\" label=\"mode 1\"/>",
                          "<bs:mark x=\"6.16811\" label=\"mode 2\"/>",
                          "<bs:mark x=\"17.4533\" label=\"fig11_y1\"/>"};
    for (int i = 0; i < 3; i++) {
        const char *first = strstr(svg, want[i]);
        CHECK(first && strstr(first + 1, want[i]));          /* on both panels */
    }
    CHECK(strstr(svg, "fig8_y1") == NULL);
    free(svg);
    CHECK(bs_test_cli("freqresp models/suspension.yaml --input fig11_y1 --output fig11_x "
                      "--marks", "freqresp_marks_alone") == 2);
    CHECK(strstr(bs_test_text("freqresp_marks_alone", "err"), "give --plot") != NULL);
    CHECK(bs_test_cli("freqresp models/suspension.yaml --input fig11_y1 --output fig11_x "
                      "--csv x.csv --plot --freq-unit khz", "freqresp_bad_unit") == 2);
}
