/*
 * from_csv.c -- a time series read from a CSV file: the value of one
 * column, interpolated in time.
 *
 * The file is named relative to the model file the block is written in,
 * and read when the model is loaded (setup): a missing file, a column
 * that is not there, a field that is not a number or times that do not
 * increase are load-time errors at the parameter, naming the file and
 * the row (rows are the file's lines, as a spreadsheet numbers them: the
 * header is row 1).  What it read is kept with the model
 * (bs_setup_keep): every run reads that, never the file.
 *
 * The format: a header row of column names, then rows of numbers,
 * comma-separated; blank lines and lines starting with '#' are skipped;
 * a name may be quoted, and a column asked for as `x` matches a header
 * `x [mm]` (blocksim's own scope files read back).  Only the time and
 * value columns need to be numbers.  Times are the first column, or
 * `time_column`; a road profile measured along the road gives positions
 * instead (`distance_column`, metres), which `speed` (m/s) turns into
 * times t = distance / speed.  Times must be strictly increasing.
 *
 * Interpolation: linear (the straight line between neighbouring samples)
 * or hold (each sample's value until the next).  Before the first sample
 * the output is the first value, after the last the last.  Every sample
 * time is a time event: the engine stops the solver there and event()
 * moves the block to the next segment, so a hold jumps exactly at the
 * sample times and a linear series' kinks are never stepped across.
 * output() evaluates the present segment only (its index in c->data), no
 * search.  outputs: [value, rate] adds the interpolant's slope (d value /
 * dt: the segment's slope for linear, 0 for hold), exact between events.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "blocksim/block.h"
#include "blocksim/blocksim.h"

enum { P_FILE, P_COLUMN, P_TIME_COLUMN, P_DISTANCE_COLUMN, P_SPEED, P_INTERPOLATION,
       P_OUTPUTS };

static const bs_param_spec params[] = {
    {"file", BS_P_STRING, NULL, 1, "CSV file, relative to the model file"},
    {"column", BS_P_STRING, NULL, 1, "the column to output, by its header name"},
    {"time_column", BS_P_STRING, NULL, 0, "the column of times (s; default: the first)"},
    {"distance_column", BS_P_STRING, NULL, 0, "instead of times: positions along a road (m), "
     "turned into times by speed"},
    {"speed", BS_P_NUMBER, NULL, 0, "with distance_column: the speed (m/s, > 0); "
     "t = distance / speed"},
    {"interpolation", BS_P_STRING, "linear", 0, "linear, or hold (each value until the next "
     "sample)", "linear|hold"},
    {"outputs", BS_P_STRINGS, "[value]", 0, "the output ports, in order: value, and rate "
     "(the interpolant's slope)", "value|rate"},
    {0}
};

typedef struct {
    long n;                    /* samples                                    */
    const double *t, *v;       /* their times and values, t increasing       */
} series;

/* ---- Reading the file (setup) -------------------------------------------- */

/* The next field of a row from *at: trimmed, quotes dropped, NUL-ended
   in place; *at moves past its comma (NULL after the last field). */
static char *next_field(char **at)
{
    char *f = *at, *end = strchr(f, ',');
    *at = end ? end + 1 : NULL;
    if (end)
        *end = 0;
    while (*f == ' ' || *f == '\t')
        f++;
    size_t len = strlen(f);
    while (len && (f[len - 1] == ' ' || f[len - 1] == '\t' || f[len - 1] == '\r'))
        f[--len] = 0;
    if (len >= 2 && f[0] == '"' && f[len - 1] == '"') {
        f[len - 1] = 0;
        f++;
    }
    return f;
}

static int skipped(const char *line)
{
    line += strspn(line, " \t\r\n");
    return *line == 0 || *line == '#';
}

/* The header column `name` (exactly, or as `name [unit]`), or -1 after an
   error at `at` with the closest name. */
static int find_column(bs_setup *s, const bs_value *at, const char *path, char **names, int n,
                       const char *name)
{
    size_t len = strlen(name);
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], name) == 0)
            return i;
    for (int i = 0; i < n; i++)
        if (strncmp(names[i], name, len) == 0 && strncmp(names[i] + len, " [", 2) == 0)
            return i;
    char bare[64][64];                 /* the names without their units, for a suggestion */
    const char *candidates[128] = {NULL};
    int nc = 0;
    for (int i = 0; i < n && nc < 128; i++) {
        candidates[nc++] = names[i];
        const char *unit = strstr(names[i], " [");
        if (unit && nc < 128 && i < 64) {
            snprintf(bare[i], sizeof bare[i], "%.*s", (int)(unit - names[i]), names[i]);
            candidates[nc++] = bare[i];
        }
    }
    const char *near = bs_suggest(name, candidates, (size_t)nc);
    if (near)
        return bs_setup_error(s, at, "'%s' has no column '%s' (did you mean '%s'?)", path, name,
                              near);
    char list[400] = "";
    for (int i = 0; i < n; i++) {
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", names[i]);
    }
    return bs_setup_error(s, at, "'%s' has no column '%s' (its columns: %s)", path, name, list);
}

/* A field that must be a number. */
static int number(bs_setup *s, const char *path, long row, const char *field,
                  const char *column, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(field, &end);
    if (*field == 0 || *end != 0 || !isfinite(*out))
        return bs_setup_error(s, bs_setup_param(s, P_FILE), "'%s' row %ld: '%s' in column "
                              "'%s' is not a number", path, row, field, column);
    return 0;
}

/* Read the rows of f (the header already read into names) into x (times
   or distances) and v; *n rows at most, set to the rows read. */
static int read_rows(bs_setup *s, FILE *f, const char *path, char **names, int columns,
                     int time_col, int value_col, long header_row, double *x, double *v,
                     long *n)
{
    char *line = NULL;
    size_t cap = 0;
    long row = header_row, count = 0, previous = 0;
    int rc = 0;
    while (rc == 0 && getline(&line, &cap, f) > 0) {
        row++;
        if (skipped(line))
            continue;
        line[strcspn(line, "\n")] = 0;
        char *at = line, *time_field = NULL, *value_field = NULL;
        int fields = 0;
        while (at) {
            char *field = next_field(&at);
            if (fields == time_col)
                time_field = field;
            if (fields == value_col)
                value_field = field;
            fields++;
        }
        if (fields != columns || count == *n) {   /* (never more rows than lines) */
            rc = bs_setup_error(s, bs_setup_param(s, P_FILE), "'%s' row %ld has %d fields, but "
                                "the header has %d", path, row, fields, columns);
            break;
        }
        if ((rc = number(s, path, row, time_field, names[time_col], &x[count])) != 0 ||
            (rc = number(s, path, row, value_field, names[value_col], &v[count])) != 0)
            break;
        if (count > 0 && !(x[count] > x[count - 1]))
            rc = bs_setup_error(s, bs_setup_param(s, P_FILE), "'%s' row %ld: %s %g is not after "
                                "%g in row %ld: %s must increase", path, row, names[time_col],
                                x[count], x[count - 1], previous,
                                bs_setup_param(s, P_DISTANCE_COLUMN)->str ? "distances"
                                                                          : "times");
        previous = row;
        count++;
    }
    free(line);
    *n = count;
    return rc;
}

/* The data lines of the file (an upper bound on its rows). */
static long count_lines(FILE *f)
{
    char buf[65536];
    long lines = 1;
    for (size_t got; (got = fread(buf, 1, sizeof buf, f)) > 0;)
        for (size_t i = 0; i < got; i++)
            lines += buf[i] == '\n';
    rewind(f);
    return lines;
}

static int read_series(bs_setup *s, FILE *f, const char *path)
{
    const bs_value *p_time = bs_setup_param(s, P_TIME_COLUMN);
    const bs_value *p_distance = bs_setup_param(s, P_DISTANCE_COLUMN);
    const bs_value *p_file = bs_setup_param(s, P_FILE);
    long lines = count_lines(f), header_row = 0;
    char *header = NULL, *names[1024];
    size_t cap = 0;
    int columns = 0, rc = 0, found = 0;
    while (!found && getline(&header, &cap, f) > 0) {
        header_row++;
        found = !skipped(header);
    }
    if (!found) {
        free(header);
        return bs_setup_error(s, p_file, "'%s' has no header row (the names of "
                              "its columns)",
                              path);
    }
    header[strcspn(header, "\n")] = 0;
    for (char *at = header; at && columns < 1024;)
        names[columns++] = next_field(&at);
    const bs_value *which = p_distance->str ? p_distance : p_time;
    int time_col = which->str ? find_column(s, which, path, names, columns, which->str) : 0;
    int value_col = time_col < 0 ? -1 : find_column(s, bs_setup_param(s, P_COLUMN), path, names,
                                                    columns, bs_setup_param(s, P_COLUMN)->str);
    if (value_col < 0) {
        free(header);
        return -1;
    }
    long n = lines - header_row;
    size_t bytes = sizeof(series) + 2 * (size_t)n * sizeof(double);
    series *kept = bs_setup_keep(s, bytes, "the rows of the CSV file");
    if (!kept) {
        free(header);
        return -1;
    }
    double *x = (double *)(kept + 1), *v = x + n;
    rc = read_rows(s, f, path, names, columns, time_col, value_col, header_row, x, v, &n);
    if (rc == 0 && n == 0)
        rc = bs_setup_error(s, p_file, "'%s' has no rows of numbers after its "
                                   "header", path);
    free(header);
    if (rc)
        return rc;
    memmove(x + n, v, (size_t)n * sizeof *v);   /* the values right after the n rows' times */
    double speed = p_distance->str ? bs_setup_param(s, P_SPEED)->num : 1.0;
    for (long i = 0; i < n; i++)
        x[i] /= speed;
    kept->n = n;
    kept->t = x;
    kept->v = x + n;
    return 0;
}

/* ---- Setup --------------------------------------------------------------- */

static int setup(bs_setup *s)
{
    const bs_value *file = bs_setup_param(s, P_FILE), *speed = bs_setup_param(s, P_SPEED);
    const bs_value *time = bs_setup_param(s, P_TIME_COLUMN);
    const bs_value *distance = bs_setup_param(s, P_DISTANCE_COLUMN);
    const bs_value *outputs = bs_setup_param(s, P_OUTPUTS);
    if (distance->str && time->str)
        return bs_setup_error(s, distance, "give time_column or distance_column, not both");
    if (distance->str && !speed->n)
        return bs_setup_error(s, distance, "distance_column needs a speed (m/s) to turn "
                              "distances into times");
    if (speed->n && !distance->str)
        return bs_setup_error(s, speed, "speed is for distance_column (a profile along a "
                              "road); times need none");
    if (speed->n && !(speed->num > 0 && isfinite(speed->num)))
        return bs_setup_error(s, speed, "speed must be positive (m/s), not %g", speed->num);
    if (outputs->n < 1 || outputs->n > 2)
        return bs_setup_error(s, outputs, "outputs must be [value], [rate] or both, not %d "
                              "names", outputs->n);
    if (outputs->n == 2 && strcmp(outputs->strs[0], outputs->strs[1]) == 0)
        return bs_setup_error(s, outputs, "outputs are value and rate, each at most once, "
                              "not '%s' twice", outputs->strs[0]);
    char path[1024];
    if (bs_setup_path(s, file, file->str, path, sizeof path))
        return -1;
    /* a regular file only: a FIFO or a device would block or never end */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const char *why = fd < 0 ? strerror(errno) : "not a regular file";
        if (fd >= 0)
            close(fd);
        return bs_setup_error(s, file, "cannot read '%s': %s", path, why);
    }
    FILE *f = fdopen(fd, "r");
    if (!f) {
        close(fd);
        return bs_setup_error(s, file, "cannot read '%s': %s", path, strerror(errno));
    }
    int rc = read_series(s, f, path);
    fclose(f);
    if (rc)
        return -1;
    if (bs_setup_ports(s, 0, outputs->n) < 0)
        return -1;
    for (int i = 0; i < outputs->n; i++)
        bs_setup_output_name(s, i, outputs->strs[i][0] == 'v' ? "value" : "rate");
    return 0;
}

static int widths(bs_setup *s)
{
    for (int i = 0; i < bs_setup_param(s, P_OUTPUTS)->n; i++)
        bs_set_output_width(s, i, 1);
    return 0;
}

/* ---- Run ------------------------------------------------------------------ */

/* The last sample at or before t (-1: before the first). */
static long segment_at(const series *d, double t)
{
    long lo = 0, hi = d->n;                    /* the first t_i > t is t_lo */
    while (lo < hi) {
        long mid = lo + (hi - lo) / 2;
        if (d->t[mid] > t)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo - 1;
}

static int init(bs_ctx *c)
{
    long *seg = malloc(sizeof *seg);
    if (!seg)
        return bs_block_error(c, "out of memory");
    *seg = segment_at(bs_block_kept(c), bs_run_t0(c));
    c->data = seg;
    return 0;
}

static void output(bs_ctx *c)
{
    const series *d = bs_block_kept(c);
    long i = *(const long *)c->data;
    int hold = c->p[P_INTERPOLATION].str[0] == 'h';
    double value, slope = 0.0;
    if (i < 0)
        value = d->v[0];
    else if (i >= d->n - 1 || hold)
        value = d->v[i];
    else {
        slope = (d->v[i + 1] - d->v[i]) / (d->t[i + 1] - d->t[i]);
        value = d->v[i] + slope * (c->t - d->t[i]);
    }
    for (int k = 0; k < c->n_out; k++)
        c->y[k][0] = c->p[P_OUTPUTS].strs[k][0] == 'v' ? value : slope;
}

static double next_event(const bs_ctx *c, double after)
{
    const series *d = bs_block_kept(c);
    long i = segment_at(d, after) + 1;
    return i < d->n ? d->t[i] : INFINITY;
}

static void event(bs_ctx *c)
{
    *(long *)c->data = segment_at(bs_block_kept(c), c->t);
}

const bs_block_type bs_from_csv_block = {
    .name = "from_csv",
    .summary = "a column of a CSV file against time (or distance / speed), linear or hold; "
               "every sample a time event",
    .params = params,
    .setup = setup,
    .widths = widths,
    .init = init,
    .output = output,
    .next_event = next_event,
    .event = event,
    .linear = 1,
};
