/*
 * cli.c -- helpers shared by the blocksim commands (see cli.h).
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

int bs_cli_usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "blocksim: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n(see blocksim --help)\n");
    va_end(ap);
    return 2;
}

int bs_cli_override(char *arg, bs_override *ov, int *n_ov)
{
    char *eq = strchr(arg, '=');
    if (!eq || eq == arg || !eq[1])
        return bs_cli_usage_error("-p %s: expected name=value", arg);
    if (*n_ov == BS_CLI_MAX_OVERRIDES)
        return bs_cli_usage_error("too many -p options (at most %d)", BS_CLI_MAX_OVERRIDES);
    *eq = 0;
    ov[*n_ov].name = arg;
    ov[(*n_ov)++].value = eq + 1;
    return 0;
}

struct bs_whole {
    FILE *f;
    char *tmp, *path;
};

bs_whole *bs_whole_open(const char *path)
{
    bs_whole *w = calloc(1, sizeof *w);
    size_t len = strlen(path) + 16;
    if (w && (w->tmp = malloc(len)) && (w->path = strdup(path))) {
        /* the temporary beside the file: rename(2) must not cross devices */
        snprintf(w->tmp, len, "%s.tmp-XXXXXX", path);
        int fd = mkstemp(w->tmp);
        if (fd >= 0) {
            fchmod(fd, 0644);
            if ((w->f = fdopen(fd, "w")) != NULL)
                return w;
            close(fd);
            unlink(w->tmp);
        }
        fprintf(stderr, "blocksim: cannot write %s: %s\n", path, strerror(errno));
    } else {
        fprintf(stderr, "blocksim: out of memory\n");
    }
    if (w) {
        free(w->tmp);
        free(w->path);
    }
    free(w);
    return NULL;
}

FILE *bs_whole_stream(bs_whole *w)
{
    return w->f;
}

int bs_whole_commit(bs_whole *w, int ok)
{
    int failed = ferror(w->f), rc = 0;
    if (fclose(w->f) != 0)
        failed = 1;
    if (ok && failed)
        fprintf(stderr, "blocksim: writing %s failed: %s\n", w->path, strerror(errno));
    if (!ok || failed) {
        unlink(w->tmp);
        rc = ok ? -1 : 0;
    } else if (rename(w->tmp, w->path) != 0) {
        fprintf(stderr, "blocksim: cannot rename into %s: %s\n", w->path, strerror(errno));
        unlink(w->tmp);
        rc = -1;
    }
    free(w->tmp);
    free(w->path);
    free(w);
    return rc;
}

static int show_source(FILE *f)
{
    const char *mode = getenv("BLOCKSIM_SOURCE");
    if (mode && strcmp(mode, "always") == 0)
        return 1;
    if (mode && strcmp(mode, "never") == 0)
        return 0;
    return isatty(fileno(f));
}

void bs_cli_error(const bs_error *e, FILE *f)
{
    bs_error_print(e, f);
    if (!e->file[0] || e->line <= 0 || e->column <= 0 || !show_source(f))
        return;
    FILE *src = fopen(e->file, "rb");
    if (!src)
        return;
    char *line = NULL;
    size_t cap = 0;
    ssize_t len = 0;
    for (int n = 0; n < e->line && (len = getline(&line, &cap, src)) >= 0; n++)
        ;
    fclose(src);
    if (len > 0) {
        line[strcspn(line, "\r\n")] = 0;
        fprintf(f, "  %s\n  ", line);
        /* under the column: tabs as in the line, a space per character
           (UTF-8 continuation bytes take no room) */
        for (int i = 0; i + 1 < e->column && line[i]; i++)
            if (line[i] == '\t')
                fputc('\t', f);
            else if (((unsigned char)line[i] & 0xC0) != 0x80)
                fputc(' ', f);
        fputs("^\n", f);
    }
    free(line);
}

int bs_cli_swap(const char *file, const char **swaps, int *n_swaps)
{
    if (*n_swaps == BS_CLI_MAX_SWAPS)
        return bs_cli_usage_error("too many --with files (at most %d)", BS_CLI_MAX_SWAPS);
    swaps[(*n_swaps)++] = file;
    return 0;
}

bs_model *bs_cli_load(const char *path, const bs_override *ov, int n_ov)
{
    return bs_cli_load_with(path, NULL, 0, ov, n_ov);
}

bs_model *bs_cli_load_with(const char *path, const char *const *swaps, int n_swaps,
                           const bs_override *ov, int n_ov)
{
    bs_error err;
    bs_model *m = bs_model_load_with(path, swaps, n_swaps, ov, n_ov, &err);
    if (!m) {
        bs_cli_error(&err, stderr);
        if (strstr(err.message, "this is a swap file, not a model"))
            fprintf(stderr, "(a swap file is given with --with: blocksim run MODEL --with %s)\n",
                    path);
        return NULL;
    }
    for (int i = 0; i < bs_model_warning_count(m); i++) {
        fprintf(stderr, "warning: ");
        bs_error_print(bs_model_warning(m, i), stderr);
    }
    return m;
}

int bs_csv_split(char *line, char **fields, int max)
{
    int n = 0;
    char *r = line;
    while (n < max) {
        char *w = r;
        fields[n++] = w;
        if (*r == '"') {
            for (r++; *r && !(r[0] == '"' && r[1] != '"'); r++) {
                if (r[0] == '"')
                    r++;               /* "" is one quote */
                *w++ = *r;
            }
            if (*r == '"')
                r++;
        }
        while (*r && *r != ',')
            *w++ = *r++;
        int more = *r == ',';
        *w = 0;
        if (!more)
            break;
        r++;
    }
    return n;
}

/* A frequency already marked in this part (two copies of one mode, or a
   sine at a mode's frequency to ten digits) is marked once. */
static int known(const double *omega, const int *part, int n, double w, int p)
{
    for (int i = 0; i < n; i++)
        if (part[i] == p && fabs(omega[i] - w) <= 1e-10 * w)
            return 1;
    return 0;
}

/* The oscillatory modes of one part: the linearization kept to the states
   of the part's blocks. */
static int part_modes(const bs_model *m, const bs_parts *parts, int p, double *omega,
                      char (*label)[64], int *part, int n, int max)
{
    int nb = bs_model_block_count(m);
    const char **blocks = malloc(((size_t)nb + 1) * sizeof *blocks);
    bs_linear *l = NULL;
    bs_modes *md = NULL;
    bs_error err;
    if (!blocks || bs_model_linearize(m, NULL, 0, NULL, 0, NULL, &l, &err) != 0) {
        free(blocks);
        return n;
    }
    int nk = 0;                        /* the part's blocks that have states */
    for (int i = 0; i < nb; i++) {
        const char *name = bs_model_block_name(m, i);
        int has = 0;
        for (int s = 0; s < bs_linear_state_count(l) && !has; s++) {
            const char *state = bs_linear_state_name(l, s);
            size_t len = strlen(name);
            has = strncmp(state, name, len) == 0 && (state[len] == 0 || state[len] == '[');
        }
        if (has && (!parts || bs_parts_of_block(parts, i) == p))
            blocks[nk++] = name;
    }
    if (nk && (!parts || bs_linear_keep_states(l, blocks, nk, &err) == 0) &&
        bs_linear_modes(l, &md, &err) == 0)
        for (int i = 0, k = 0; i < bs_modes_count(md) && n < max; i++) {
            const bs_mode *mode = bs_modes_get(md, i);
            if (!mode->pair || !(mode->wd > 0) || known(omega, part, n, mode->wd, p))
                continue;
            omega[n] = mode->wd;
            part[n] = p;
            snprintf(label[n++], 64, "mode %d", ++k);
        }
    bs_modes_free(md);
    bs_linear_free(l);
    free(blocks);
    return n;
}

int bs_cli_marks(const bs_model *m, double *omega, char (*label)[64], int *part, int max)
{
    int n = 0;
    bs_error err;
    bs_parts *parts = NULL;
    if (bs_model_parts(m, &parts, &err) != 0)
        parts = NULL;
    bs_phasor *ph = NULL;
    int n_ph = 0;
    if (bs_model_phasors(m, &ph, &n_ph, &err) == 0)
        for (int i = 0; i < n_ph && n < max; i++) {
            int b = bs_model_block_index(m, ph[i].block);
            int p = parts && b >= 0 ? bs_parts_of_block(parts, b) : -1;
            if (ph[i].omega > 0 && !known(omega, part, n, ph[i].omega, p)) {
                omega[n] = ph[i].omega;
                part[n] = p;
                snprintf(label[n++], 64, "%.60s", ph[i].block);
            }
        }
    free(ph);
    if (bs_model_state_count(m) > 0 && bs_model_state_count(m) <= 2000) {
        int np = parts ? bs_parts_count(parts) : 1;
        for (int p = 0; p < np && n < max; p++)
            n = part_modes(m, parts, parts ? p : -1, omega, label, part, n, max);
    }
    bs_parts_free(parts);
    return n;
}

char *bs_cli_slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    long n = -1;
    if (f && fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (text = malloc((size_t)n + 1)) != NULL && fread(text, 1, (size_t)n, f) == (size_t)n) {
        text[n] = 0;
        *size = (size_t)n;
    } else {
        free(text);
        text = NULL;
    }
    if (f)
        fclose(f);
    return text;
}

void bs_cli_xml_text(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

int bs_cli_freq_unit(const char *option, const char *value)
{
    if (strcmp(value, "hz") == 0 || strcmp(value, "Hz") == 0)
        return 0;
    if (strcmp(value, "rad/s") == 0)
        return 1;
    bs_cli_usage_error("%s %s: expected hz or rad/s", option, value);
    return -1;
}
