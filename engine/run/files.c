/*
 * files.c -- whole files: the names a run claims, temporary + rename, and
 * the CSV writer of tables.
 *
 * A file is written into NAME.tmp-XXXXXX in the output directory and
 * committed by rename(2), which is atomic, to NAME (complete run) or NAME
 * with ".partial" before its extension (failed or interrupted run).  A
 * stale file of the other name is removed, so that a directory never
 * shows an old complete CSV beside a new partial one; a write that fails
 * removes the complete name too, so that no earlier run's file is left
 * looking like this run's.  Names are claimed when the blocks start (so
 * two sinks asking for one file are refused before anything runs).
 * Tables go out as CSV (here), .npy or .mat (formats.c), as their block
 * or the run chose; a table written as NAME.csv is NAME.npy, NAME.mat.
 */
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/memory.h"
#include "base/numfmt.h"
#include "run/run.h"

/* ---- Names ----------------------------------------------------------------------- */

int bs_mkdir_p(const char *path)
{
    char buf[4096];
    if (!path[0] || snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return -1;
    for (char *p = buf + 1; *p; p++) { /* buf[0] is set: "/a" makes no "" */
        if (*p != '/')
            continue;
        *p = 0;
        if (mkdir(buf, 0777) && errno != EEXIST)
            return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) && errno != EEXIST)
        return -1;
    struct stat st;
    return stat(buf, &st) == 0 && S_ISDIR(st.st_mode) ? 0 : -1;
}

static char *join(const char *dir, const char *name)
{
    size_t len = strlen(dir) + strlen(name) + 2;
    char *s = malloc(len);
    if (s)
        snprintf(s, len, "%s/%s", dir, name);
    return s;
}

/* NAME.ext -> NAME.partial.ext (or NAME.partial without an extension) */
static char *partial_name(const char *name)
{
    const char *dot = strrchr(name, '.');
    size_t stem = dot && dot != name ? (size_t)(dot - name) : strlen(name);
    size_t len = strlen(name) + 16;
    char *s = malloc(len);
    if (s)
        snprintf(s, len, "%.*s.partial%s", (int)stem, name, name + stem);
    return s;
}

/* A file name, or a path down from the output directory whose parts are
   file names: a sink inside subsystem car writes "car/bounce.csv". */
static int plain_name(const char *name)
{
    for (;;) {
        const char *slash = strchr(name, '/');
        size_t len = slash ? (size_t)(slash - name) : strlen(name);
        if (len == 0 || (len == 1 && name[0] == '.') || (len == 2 && !strncmp(name, "..", 2)))
            return 0;
        if (!slash)
            return 1;
        name = slash + 1;
    }
}

static int block_error(bs_sim *s, const bs_block *b, int code, bs_error *err, const char *fmt,
                       ...) __attribute__((format(printf, 5, 6)));
static int block_error(bs_sim *s, const bs_block *b, int code, bs_error *err, const char *fmt,
                       ...)
{
    char msg[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (err && !err->code)
        bs_error_set(err, code, bs_block_file(b), b->mark.line, b->mark.column,
                     "block '%s' (%s): %s", b->name, b->type->name, msg);
    (void)s;
    return -1;
}

void bs_file_claims_clear(bs_sim *s)
{
    for (int i = 0; i < s->n_claims; i++)
        free(s->claims[i]);
    free(s->claims);
    free(s->claimed_by);
    s->claims = NULL;
    s->claimed_by = NULL;
    s->n_claims = 0;
}

int bs_file_claim_name(bs_sim *s, const bs_block *b, const char *name, bs_error *err)
{
    if (!plain_name(name))
        return block_error(s, b, BS_E_MODEL, err, "output file name '%s' must be a plain "
                           "file name (or DIR/NAME, inside the output directory)", name);
    char *partial = partial_name(name);
    if (!partial)
        return block_error(s, b, BS_E_NOMEM, err, "out of memory");
    for (int i = 0; i < s->n_claims; i++) { /* NAME and NAME.partial.ext collide too */
        if (strcmp(s->claims[i], name) == 0 && strcmp(s->claimed_by[i], b->name) == 0) {
            free(partial);
            return 0;   /* a block may claim its own name again (a spectrum's table) */
        }
        char *other = partial_name(s->claims[i]);
        int same = !strcmp(s->claims[i], name) || !strcmp(s->claims[i], partial) ||
                   (other && !strcmp(other, name));
        free(other);
        if (same) {
            free(partial);
            return block_error(s, b, BS_E_MODEL, err, "output file '%s' is also written by "
                               "block '%s': give one of them another file name", name,
                               s->claimed_by[i]);
        }
    }
    free(partial);
    char **names = realloc(s->claims, ((size_t)s->n_claims + 1) * sizeof *names);
    if (names)
        s->claims = names;
    const char **by = realloc(s->claimed_by, ((size_t)s->n_claims + 1) * sizeof *by);
    if (by)
        s->claimed_by = by;
    char *copy = names && by ? strdup(name) : NULL;
    if (!copy)
        return block_error(s, b, BS_E_NOMEM, err, "out of memory");
    s->claims[s->n_claims] = copy;
    s->claimed_by[s->n_claims++] = b->name;
    return 0;
}

char *bs_format_file_name(const char *file, unsigned format)
{
    if (format == BS_TABLE_CSV)
        return strdup(file);
    const char *dot = strrchr(file, '.');
    size_t stem = dot && dot != file ? (size_t)(dot - file) : strlen(file);
    char *s = malloc(stem + 5);
    if (s)
        snprintf(s, stem + 5, "%.*s%s", (int)stem, file, format == BS_TABLE_NPY ? ".npy" : ".mat");
    return s;
}

int bs_file_claim_formats(bs_sim *s, const bs_block *b, const char *file, unsigned formats,
                          bs_error *err)
{
    for (unsigned f = BS_TABLE_NPY; f <= BS_TABLE_MAT; f <<= 1) {
        if (!(formats & f))
            continue;
        char *name = bs_format_file_name(file, f);
        if (!name)
            return block_error(s, b, BS_E_NOMEM, err, "out of memory");
        int rc = strcmp(name, file) == 0 ? 0 : bs_file_claim_name(s, b, name, err);
        free(name);
        if (rc)
            return rc;
    }
    return 0;
}

/* ---- Whole files -------------------------------------------------------------------- */

/* stdio's buffer for a whole file: large enough that a table of several
   MB goes out in tens of writes, not thousands (4 KB each by default) */
#define FILE_BUFFER (1 << 18)
#define CSV_CHUNK (1 << 18)        /* rows formatted before stdio gets them     */

struct bs_file {
    FILE *f;                   /* NULL: written by path (a .mat file)        */
    char *buffer;              /* its FILE_BUFFER bytes (NULL: stdio's own)  */
    int failed;                /* an errno: the writing failed otherwise than
                                  by the stream (0: it did not)             */
    char *tmp;                 /* the temporary it is written to (NULL: none) */
    char *name;                /* the final name, in the output directory     */
};

static bs_file *file_open(bs_sim *s, const bs_block *b, const char *name, bs_error *err)
{
    if (!plain_name(name)) {
        block_error(s, b, BS_E_MODEL, err, "output file name '%s' must be a plain file name "
                    "(or DIR/NAME, inside the output directory)", name);
        return NULL;
    }
    bs_file *f = calloc(1, sizeof *f);
    if (!f || !(f->name = strdup(name))) {
        free(f);
        block_error(s, b, BS_E_NOMEM, err, "out of memory");
        return NULL;
    }
    if (!s->out_dir) { /* a run that writes no files: the stream goes nowhere */
        if (!(f->f = fopen("/dev/null", "w"))) {
            block_error(s, b, BS_E_IO, err, "cannot open /dev/null: %s", strerror(errno));
            free(f->name);
            free(f);
            return NULL;
        }
        return f;
    }
    /* DIR/NAME: DIR is made first, and the temporary sits beside NAME */
    const char *base = strrchr(name, '/');
    size_t dir_len = base ? (size_t)(base - name) : 0;
    base = base ? base + 1 : name;
    char *tmpl_name = malloc(strlen(name) + 16);
    if (tmpl_name)
        snprintf(tmpl_name, strlen(name) + 16, "%.*s%s.%s.tmp-XXXXXX", (int)dir_len, name,
                 dir_len ? "/" : "", base);
    if (tmpl_name && dir_len) {
        char *sub = join(s->out_dir, tmpl_name);
        if (sub) {
            sub[strlen(s->out_dir) + 1 + dir_len] = 0;
            bs_mkdir_p(sub);    /* a failure shows as mkstemp's, below */
        }
        free(sub);
    }
    f->tmp = tmpl_name ? join(s->out_dir, tmpl_name) : NULL;
    free(tmpl_name);
    int fd = f->tmp ? mkstemp(f->tmp) : -1;
    if (fd >= 0)
        fchmod(fd, 0644); /* mkstemp makes 0600; these are ordinary results */
    if (fd >= 0 && (f->f = fdopen(fd, "w")) != NULL &&
        (f->buffer = bs_alloc_filled(FILE_BUFFER, FILE_BUFFER)))
        setvbuf(f->f, f->buffer, _IOFBF, FILE_BUFFER);
    if (fd < 0 || !f->f) {
        block_error(s, b, BS_E_IO, err, "cannot create a file in '%s': %s", s->out_dir,
                    strerror(errno));
        if (fd >= 0) {
            close(fd);
            unlink(f->tmp);
        }
        free(f->tmp);
        free(f->name);
        free(f);
        return NULL;
    }
    return f;
}

static int file_commit(bs_sim *s, const bs_block *b, bs_file *f, bs_error *err)
{
    int rc = 0;
    int write_failed = (f->f && ferror(f->f)) || f->failed;
    int close_failed = f->f ? fclose(f->f) != 0 : 0;
    free(f->buffer);
    char *pname = partial_name(f->name);
    char *full = s->out_dir ? join(s->out_dir, f->name) : NULL;
    char *pfull = s->out_dir && pname ? join(s->out_dir, pname) : NULL;
    if (!f->tmp) {
        rc = write_failed || close_failed ? block_error(s, b, BS_E_IO, err, "writing failed")
                                          : 0;
    } else if (!pname || !full || !pfull) {
        rc = block_error(s, b, BS_E_NOMEM, err, "out of memory");
        unlink(f->tmp);
    } else if (write_failed || close_failed) {
        int e = f->failed ? f->failed : errno;
        rc = block_error(s, b, BS_E_IO, err, "writing '%s' failed: %s", f->name, strerror(e));
        unlink(f->tmp);
        unlink(full); /* an older complete file must not pass for this run's */
    } else {
        const char *final = s->partial ? pfull : full;
        unlink(s->partial ? full : pfull); /* no stale file of the other kind */
        if (rename(f->tmp, final) != 0) {
            rc = block_error(s, b, BS_E_IO, err, "cannot rename into '%s': %s", final,
                             strerror(errno));
            unlink(f->tmp);
            unlink(full);
        } else if (s->results && bs_results_add_file(s->results, b->name, (int)(b - s->m->blocks), final)) {
            rc = block_error(s, b, BS_E_NOMEM, err, "out of memory");
        }
    }
    free(pname);
    free(full);
    free(pfull);
    free(f->tmp);
    free(f->name);
    free(f);
    return rc;
}

/* The block API's raw files (block.h): a block that writes its own format. */
bs_file *bs_file_open(bs_ctx *c, const char *name)
{
    return file_open(c->sim, c->block, name, c->sim->run_error);
}

FILE *bs_file_stream(bs_file *f)
{
    return f->f;
}

int bs_file_commit(bs_ctx *c, bs_file *f)
{
    return file_commit(c->sim, c->block, f, c->sim->run_error);
}

int bs_file_claim(bs_ctx *c, const char *name)
{
    return bs_file_claim_name(c->sim, c->block, name, c->sim->run_error);
}

/* ---- Tables as CSV --------------------------------------------------------------------- */

/* Every number in its shortest round-trip form (base/numfmt.c: several
   times faster than printf's %.17g, which was most of a big run's time),
   rows formatted into one large buffer and handed to stdio a buffer at a
   time (a call per row was a twentieth of a long run). */
int bs_table_write_csv(const bs_table *t, FILE *f)
{
    int cols = bs_table_columns(t);
    for (int c = 0; c < cols; c++) {
        fputs(c ? "," : "", f);
        fputs(bs_table_label(t, c), f);
    }
    fputc('\n', f);
    size_t row_max = (size_t)cols * (BS_FORMAT_DOUBLE_MAX + 1);
    size_t size = row_max > CSV_CHUNK / 2 ? 2 * row_max : CSV_CHUNK;
    char *chunk = bs_alloc_filled(size, size);
    if (!chunk)
        return -1;
    const double *v = bs_table_data(t);
    long rows = bs_table_rows(t);
    char *p = chunk;
    for (long r = 0; r < rows; r++) {
        const double *row = v + (size_t)r * (size_t)cols;
        for (int c = 0; c < cols; c++) {
            p += bs_format_double(row[c], p);
            *p++ = c + 1 < cols ? ',' : '\n';
        }
        if ((size_t)(p - chunk) > size - row_max) {
            fwrite(chunk, 1, (size_t)(p - chunk), f);
            p = chunk;
        }
    }
    fwrite(chunk, 1, (size_t)(p - chunk), f);
    free(chunk);
    return ferror(f) ? -1 : 0;
}

/* ---- Writing a run's tables -------------------------------------------------------- */

/* A run's tables are written in three steps: their temporaries opened,
   in order (errors in the order of the tables); the numbers formatted
   into them, CSV and .npy in parallel on the machine's cores, since each
   file is its own and formatting is most of the work (a long run's
   megabytes of CSV took a fifth of it on one core); then each file
   written by path (.mat: libmatio and HDF5 are not thread-safe) and
   committed, in order again, so that the results list the files as
   their tables come.  At most BATCH files are open at once. */
#define BATCH 64
#define PARALLEL_NUMBERS 200000    /* fewer in a batch: not worth a thread */
#define MAX_WRITERS 16

typedef struct {
    const bs_block *b;
    const bs_table *t;
    unsigned format;           /* BS_TABLE_*                                 */
    bs_file *f;                /* its temporary (NULL: could not be opened)  */
} write_job;

typedef struct {
    write_job *jobs;
    int n;
    atomic_int next;           /* the next job to take                       */
} write_queue;

static void format_job(write_job *j)
{
    if (!j->f || !j->f->f)
        return;                /* not opened, or a .mat: written by path */
    int rc = j->format == BS_TABLE_CSV ? bs_table_write_csv(j->t, j->f->f)
                                       : bs_table_write_npy(j->t, j->f->f);
    if (rc && !ferror(j->f->f))
        j->f->failed = ENOMEM; /* the formatter's own buffer */
}

static void *writer(void *arg)
{
    write_queue *q = arg;
    for (int i; (i = atomic_fetch_add(&q->next, 1)) < q->n;)
        format_job(&q->jobs[i]);
    return NULL;
}

/* Format every job, on up to as many threads as cores (the caller's among
   them); a thread that cannot start leaves its share to the others. */
static void format_jobs(write_job *jobs, int n)
{
    double numbers = 0;
    for (int i = 0; i < n; i++)
        numbers += (double)bs_table_rows(jobs[i].t) * bs_table_columns(jobs[i].t);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int threads = (int)(cores < 1 ? 1 : cores > MAX_WRITERS ? MAX_WRITERS : cores);
    if (threads > n)
        threads = n;
    if (numbers < PARALLEL_NUMBERS)
        threads = 1;
    write_queue q = {jobs, n, 0};
    pthread_t helper[MAX_WRITERS];
    int started = 0;
    while (started < threads - 1 && pthread_create(&helper[started], NULL, writer, &q) == 0)
        started++;
    writer(&q);
    for (int i = 0; i < started; i++)
        pthread_join(helper[i], NULL);
}

/* A .mat by path into its temporary (libmatio opens it itself), then the
   file committed. */
static int finish_job(bs_sim *s, write_job *j, bs_error *err)
{
    if (!j->f)
        return -1;
    if (j->format == BS_TABLE_MAT) {
        char why[300];
        if (j->f->tmp && bs_table_write_mat(j->t, j->f->tmp, why, sizeof why)) {
            j->f->failed = EIO;
            block_error(s, j->b, BS_E_IO, err, "writing '%s': %s", j->f->name, why);
        }
    }
    return file_commit(s, j->b, j->f, err);
}

/* Open the batch's temporaries (a .mat's closed again: written by path). */
static void open_jobs(bs_sim *s, write_job *jobs, int n, bs_error *err)
{
    for (int i = 0; i < n; i++) {
        write_job *j = &jobs[i];
        char *name = bs_format_file_name(bs_table_file(j->t), j->format);
        if (!name) {
            block_error(s, j->b, BS_E_NOMEM, err, "out of memory");
            continue;
        }
        j->f = file_open(s, j->b, name, err);
        free(name);
        if (j->f && j->format == BS_TABLE_MAT) {
            fclose(j->f->f);
            j->f->f = NULL;
        }
    }
}

int bs_write_tables(bs_sim *s, bs_error *err)
{
    int rc = 0;
    const bs_model *m = s->m;
    write_job jobs[BATCH];
    int n = 0, n_tables = bs_results_table_count(s->results);
    for (int i = 0; i <= n_tables; i++) {
        const bs_table *t = i < n_tables ? bs_results_table(s->results, i) : NULL;
        int b = t && bs_table_file(t) ? bs_block_find(m, bs_table_block(t)) : -1;
        unsigned formats = t && bs_table_chosen_formats(t) ? bs_table_chosen_formats(t)
                                                           : s->formats;
        for (unsigned f = BS_TABLE_CSV; b >= 0 && f <= BS_TABLE_MAT; f <<= 1)
            if (formats & f)
                jobs[n++] = (write_job){&m->blocks[b], t, f, NULL};
        /* a full batch (room kept for one table's three formats), or the end */
        if (n == 0 || (n <= BATCH - 3 && i < n_tables))
            continue;
        open_jobs(s, jobs, n, err);
        format_jobs(jobs, n);
        for (int k = 0; k < n; k++)
            if (finish_job(s, &jobs[k], err))
                rc = err->code ? err->code : BS_E_IO;
        n = 0;
    }
    return rc;
}
