/*
 * test_cli_signals.c -- blocksim run and sweep stopped by SIGINT, SIGTERM
 * and SIGHUP (exit statuses 130, 143, 129, what was computed kept), and
 * what only a terminal gets (a pseudo-terminal here, forkpty): the
 * progress line, and the source line under an error message.
 *
 * Every process is started at once and signalled only once it has
 * installed its handler (read from /proc/PID/status: SigCgt) and, on the
 * terminal, once it shows progress, so the test does not depend on how
 * loaded the machine is; the whole test takes a little over the one
 * second a run waits before it shows progress.
 */
#define _GNU_SOURCE            /* forkpty */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "test.h"
#include "util.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *tmp(const char *name)
{
    static char buf[4][2048];
    static int which;
    which = (which + 1) % 4;
    snprintf(buf[which], sizeof buf[which], "%s/%s", bs_test_tmpdir, name);
    return buf[which];
}

/* ---- Processes ------------------------------------------------------------------- */

typedef struct {
    const char *name;          /* for messages                                */
    pid_t pid;
    int pty;                   /* the terminal's master side, or -1           */
    char *seen;                /* what it wrote on the terminal (malloc'd)    */
    size_t n_seen;
    int status;                /* exit status, -1 if it did not exit          */
} child;

/* BLOCKSIM_SOURCE for the children started next (NULL: unset). */
static const char *source_mode;

/* blocksim ARGV... in the source tree, stdout and stderr into tmpdir/TAG.out
   and .err -- or, with on_pty, both onto a new pseudo-terminal. */
static void start(child *c, const char *name, int on_pty, char *const argv[])
{
    memset(c, 0, sizeof *c);
    c->name = name;
    c->pty = -1;
    c->status = -1;
    char out[1200], err[1200];
    snprintf(out, sizeof out, "%s/%s.out", bs_test_tmpdir, name);
    snprintf(err, sizeof err, "%s/%s.err", bs_test_tmpdir, name);
    fflush(NULL);
    c->pid = on_pty ? forkpty(&c->pty, NULL, NULL, NULL) : fork();
    if (c->pid == 0) {
        if (!on_pty) {
            int fo = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            int fe = open(err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            dup2(fo, 1);
            dup2(fe, 2);
        }
        if (chdir(bs_test_srcdir) != 0)
            _exit(126);
        if (source_mode)
            setenv("BLOCKSIM_SOURCE", source_mode, 1);
        else
            unsetenv("BLOCKSIM_SOURCE");
        execv(bs_test_blocksim, argv);
        _exit(127);
    }
    if (c->pid < 0)
        bs_test_fail(__FILE__, __LINE__, "%s: cannot start: %s", name, strerror(errno));
    if (c->pty >= 0)
        fcntl(c->pty, F_SETFL, O_NONBLOCK);
}

/* Read what the terminal has (without waiting). */
static void drain(child *c)
{
    char buf[4096];
    for (ssize_t n; c->pty >= 0 && (n = read(c->pty, buf, sizeof buf)) > 0;) {
        char *grown = realloc(c->seen, c->n_seen + (size_t)n + 1);
        if (!grown)
            return;
        c->seen = grown;
        memcpy(c->seen + c->n_seen, buf, (size_t)n);
        c->n_seen += (size_t)n;
        c->seen[c->n_seen] = 0;
    }
}

/* Has the process a handler for sig (bit sig-1 of SigCgt)? */
static int catches(pid_t pid, int sig)
{
    char path[64], line[256];
    snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
    FILE *f = fopen(path, "r");
    unsigned long long mask = 0;
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "SigCgt:", 7) == 0)
            mask = strtoull(line + 7, NULL, 16);
    if (f)
        fclose(f);
    return (mask >> (sig - 1)) & 1;
}

/* Wait (at most `limit` s) until the child catches sig and, when `text`
   is given, has shown it on its terminal; 0 when it has. */
static int wait_ready(child *c, int sig, const char *text, double limit)
{
    double until = now() + limit;
    while (now() < until) {
        drain(c);
        if (catches(c->pid, sig) && (!text || (c->seen && strstr(c->seen, text))))
            return 0;
        struct timespec ts = {0, 10 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    bs_test_fail(__FILE__, __LINE__, "%s: not ready after %g s (terminal: %s)", c->name, limit,
                 c->seen ? c->seen : "");
    return -1;
}

/* Wait for the child to exit (at most `limit` s; then kill it). */
static void finish(child *c, double limit)
{
    double until = now() + limit;
    int st = 0;
    pid_t got = 0;
    while ((got = waitpid(c->pid, &st, WNOHANG)) == 0 && now() < until) {
        drain(c);
        struct timespec ts = {0, 10 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    if (got == 0) {
        bs_test_fail(__FILE__, __LINE__, "%s did not stop within %g s", c->name, limit);
        kill(c->pid, SIGKILL);
        waitpid(c->pid, &st, 0);
    }
    drain(c);
    if (c->pty >= 0)
        close(c->pty);
    c->status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* ---- The checks --------------------------------------------------------------- */

/* A run stopped by a signal: its status, the message, and its scope's
   rows kept whole under the partial name (x = (1 - cos 3t)/3 on the
   0.01 grid), no complete file. */
static void check_stopped_run(const child *c, const char *dir, int status, int line)
{
    if (c->status != status)
        bs_test_fail(__FILE__, line, "%s: exit status %d, want %d", c->name, c->status, status);
    const char *err = c->pty >= 0 ? (c->seen ? c->seen : "") : bs_test_text(c->name, "err");
    if (!strstr(err, "interrupted at t = "))
        bs_test_fail(__FILE__, line, "%s: no 'interrupted at t = ' in %s", c->name, err);
    char path[4200];
    snprintf(path, sizeof path, "%.2000s/sc.partial.csv", dir);
    bs_csv *csv = bs_csv_read(path);
    int last = bs_csv_rows(csv) - 1;
    if (last < 0)
        bs_test_fail(__FILE__, line, "%s: %s has no rows", c->name, path);
    double t = bs_csv_get(csv, last, 0);
    if (!(fabs(t - 0.01 * last) <= 1e-9) ||
        !(fabs(bs_csv_get(csv, last, 1) - (1 - cos(3 * t)) / 3) <= 1e-4))
        bs_test_fail(__FILE__, line, "%s: the last row (t = %g) is not whole", c->name, t);
    bs_csv_free(csv);
    snprintf(path, sizeof path, "%.2000s/sc.csv", dir);
    if (access(path, F_OK) == 0)
        bs_test_fail(__FILE__, line, "%s: a complete sc.csv was written", c->name);
}

/* A sweep stopped by a signal: its status, "K of 100 variants ran" with
   K < 100 (and K >= 1 for the one signalled once it showed a variant
   done), and K rows in its table, each complete with the closed-form
   steady amplitude of m x'' + c x' + k x = sin 3t (1e-4, the sweep
   tests' tolerance). */
static void check_stopped_sweep(const child *c, const char *csv_path, int status, int line)
{
    if (c->status != status)
        bs_test_fail(__FILE__, line, "%s: exit status %d, want %d", c->name, c->status, status);
    const char *err = c->pty >= 0 ? (c->seen ? c->seen : "") : bs_test_text(c->name, "err");
    const char *said = strstr(err, "blocksim: sweep interrupted: ");
    int ran = -1, of = -1;
    if (said)
        sscanf(said, "blocksim: sweep interrupted: %d of %d variants ran", &ran, &of);
    int least = c->pty >= 0;   /* signalled after "1 of 100 variants done" */
    if (!(of == 100 && ran >= least && ran < 100))
        bs_test_fail(__FILE__, line, "%s: stderr: %s", c->name, err);
    bs_csv *t = bs_csv_read(csv_path);
    if (bs_csv_rows(t) != ran)
        bs_test_fail(__FILE__, line, "%s: %d rows, %d variants ran", c->name, bs_csv_rows(t), ran);
    for (int i = 0; i < bs_csv_rows(t); i++) {
        double cc = bs_csv_get(t, i, 2), want = 1 / hypot(4 - 9, 3 * cc);
        if (!(fabs(bs_csv_get(t, i, 3) - want) <= 1e-4 * want))
            bs_test_fail(__FILE__, line, "%s: row %d: amplitude %.10g, want %.10g", c->name, i,
                         bs_csv_get(t, i, 3), want);
    }
    bs_csv_free(t);
}

/* Run and sweep, each stopped by SIGINT, SIGTERM and SIGHUP: 130, 143 and
   129, the results so far kept.  The SIGINT ones run on a terminal, and
   are signalled once they show their progress: the run's line
   "\r  t = T of 10000  [P%]" (after its first second, P = 100 T / 10000
   rounded), cleared when it stops; the sweep's "sweep: 1 of 100 variants
   done".  The others write into files, and their stderr never holds a
   progress line, though the piped run runs as long as the one on the
   terminal. */
void test_cli_signals(void)
{
    char *model = "tests/models/engine_long.yaml", *sweep_model = "tests/models/sweep_oscillator.yaml";
    char run_dir[3][2100], sweep_csv[3][2100];
    const char *tags[3] = {"sig_int", "sig_term", "sig_hup"};
    const int sigs[3] = {SIGINT, SIGTERM, SIGHUP}, statuses[3] = {130, 143, 129};
    child runs[3], sweeps[3];
    for (int i = 0; i < 3; i++) {
        snprintf(run_dir[i], sizeof run_dir[i], "%s", tmp(tags[i]));
        char name[64];
        snprintf(name, sizeof name, "%s_sweep.csv", tags[i]);
        snprintf(sweep_csv[i], sizeof sweep_csv[i], "%s", tmp(name));
        char *run_argv[] = {"blocksim", "run", model, "--out", run_dir[i], NULL};
        start(&runs[i], tags[i], i == 0, run_argv);
        char *sweep_argv[] = {"blocksim", "sweep", sweep_model, "--param",
                              "c=linspace(0.5,2,100)", "--metric", "amplitude:position", "--jobs",
                              "1", "--csv", sweep_csv[i], NULL};
        snprintf(name, sizeof name, "%s_sweep", tags[i]);
        start(&sweeps[i], strdup(name), i == 0, sweep_argv);
    }
    /* the terminal ones first: the run shows progress after a second */
    int ready = wait_ready(&runs[0], SIGINT, " of 10000  [", 30);
    ready |= wait_ready(&sweeps[0], SIGINT, "sweep: 1 of 100 variants done", 30);
    for (int i = 1; i < 3; i++) {
        ready |= wait_ready(&runs[i], sigs[i], NULL, 30);
        ready |= wait_ready(&sweeps[i], sigs[i], NULL, 30);
    }
    for (int i = 0; i < 3; i++) {
        kill(runs[i].pid, sigs[i]);
        kill(sweeps[i].pid, sigs[i]);
    }
    for (int i = 0; i < 3; i++) {
        finish(&runs[i], 30);
        finish(&sweeps[i], 30);
    }
    if (ready == 0) {
        for (int i = 0; i < 3; i++) {
            check_stopped_run(&runs[i], run_dir[i], statuses[i], __LINE__);
            check_stopped_sweep(&sweeps[i], sweep_csv[i], statuses[i], __LINE__);
        }
        /* the progress line on the terminal, and its erasure */
        const char *line = runs[0].seen ? strstr(runs[0].seen, "\r  t = ") : NULL;
        double t = NAN, total = NAN, percent = NAN;
        CHECK(line && sscanf(line, "\r  t = %lf of %lf  [%lf%%]", &t, &total, &percent) == 3);
        CHECK(t > 0 && t < 10000 && total == 10000);
        CHECK(fabs(percent - 100 * t / 10000) <= 0.5 + 1e-9);
        char blank[64];
        snprintf(blank, sizeof blank, "\r%60s\r", "");
        CHECK(runs[0].seen && strstr(runs[0].seen, blank) != NULL);
        /* and never in a file */
        for (int i = 1; i < 3; i++) {
            const char *err = bs_test_text(runs[i].name, "err");
            CHECK(strchr(err, '\r') == NULL && strstr(err, " of 10000") == NULL);
            char name[64];
            snprintf(name, sizeof name, "%s_sweep", tags[i]);
            err = bs_test_text(name, "err");
            CHECK(strchr(err, '\r') == NULL && strstr(err, "variants done") == NULL);
        }
    }
    for (int i = 0; i < 3; i++) {
        free(runs[i].seen);
        free(sweeps[i].seen);
        free((char *)sweeps[i].name);
    }
}

/* An error message on a terminal shows its source line with a caret under
   the column; piped, only the message; BLOCKSIM_SOURCE=always and never
   override either way.  tests/bad/unknown_param.yaml's error is at 5:5,
   "    amplitde: 0.01": the caret under its 5th character.  (On the
   terminal the line discipline turns each \n into \r\n.) */
void test_cli_source_lines(void)
{
    static const char message[] = "tests/bad/unknown_param.yaml:5:5: block 'road' (sine): "
                                  "unknown key 'amplitde' (did you mean 'amplitude'?)";
    char *argv[] = {"blocksim", "check", "tests/bad/unknown_param.yaml", NULL};
    static const struct {
        const char *mode;
        int on_pty, shown;
    } cases[] = {{NULL, 1, 1}, {"never", 1, 0}, {NULL, 0, 0}, {"always", 0, 1}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        child c;
        char name[32];
        snprintf(name, sizeof name, "source_%zu", i);
        source_mode = cases[i].mode;
        start(&c, name, cases[i].on_pty, argv);
        finish(&c, 30);
        source_mode = NULL;
        CHECK(c.status == 2);
        char want[1024];
        const char *nl = cases[i].on_pty ? "\r\n" : "\n";
        if (cases[i].shown)
            snprintf(want, sizeof want, "%s%s      amplitde: 0.01%s      ^%s", message, nl, nl, nl);
        else
            snprintf(want, sizeof want, "%s%s", message, nl);
        CHECK_STR(cases[i].on_pty ? (c.seen ? c.seen : "") : bs_test_text(name, "err"), want);
        free(c.seen);
    }
}
