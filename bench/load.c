/*
 * load.c -- the cost of everything around a run: loading and checking a
 * large diagram, re-evaluating a model with other parameters, and a sweep
 * of many variants.
 *
 *   bench_load [--only load|reparam|sweep] [--blocksim PATH] [--models DIR]
 *              [--srcdir DIR] [--max-blocks N]
 *
 * load     the chain of masses of bench/gen_chain.c (8 blocks a mass) at
 *          about 1e4, 1e5 and 1e6 blocks: time to read the YAML into a
 *          diagram and to build (check) the model, and the peak memory per
 *          block.  Each size is loaded in a child process of its own, so
 *          that its peak (the kernel's VmHWM, less the child's before it
 *          started) is that load's alone.  The target is < 3 s and < 600
 *          bytes a block at 1e6 blocks.
 * reparam  bs_model_with_overrides on the suspension road model (a new
 *          damping, the kept expressions evaluated again): its mean time
 *          over 2000 calls against one run of that model, as a ratio
 *          (target < 5 %).
 * sweep    `blocksim sweep` of the suspension road model with one scope
 *          (bench/models/suspension_road_scope.yaml, 0-20 s) over 200
 *          values of c1 = c2, with --jobs 1 and with --jobs N (the CPUs
 *          there are): variants per second, and the per-variant cost
 *          against one in-process run (target <= 1.2x with --jobs 1).
 *
 * Times are wall clock; each figure is the best of a few repeats, and
 * ratios are taken within one repeat, so a loaded machine shifts both
 * sides alike.
 */
#define _GNU_SOURCE            /* sched_getaffinity */

#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "blocksim/blocksim.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."
#endif
#ifndef BENCH_MODELS_DIR
#define BENCH_MODELS_DIR "bench"
#endif
#ifndef BENCH_BLOCKSIM
#define BENCH_BLOCKSIM "blocksim"
#endif
#ifndef BENCH_GEN_CHAIN
#define BENCH_GEN_CHAIN "gen_chain"
#endif

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The process's peak resident memory so far, in bytes (VmHWM). */
static double peak_bytes(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    double kb = NAN;
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "VmHWM:", 6) == 0)
            kb = atof(line + 6);
    if (f)
        fclose(f);
    return kb * 1024;
}

static void die(const char *what)
{
    fprintf(stderr, "bench_load: %s\n", what);
    exit(1);
}

/* ---- load --------------------------------------------------------------------- */

typedef struct {
    double diagram_s, model_s; /* reading the YAML; building the model      */
    double bytes;              /* peak memory the load added                */
    int blocks;
} load_figures;

static void load_in_child(const char *path, load_figures *out)
{
    int fds[2];
    if (pipe(fds))
        die("pipe");
    pid_t pid = fork();
    if (pid < 0)
        die("fork");
    if (pid == 0) {
        close(fds[0]);
        load_figures f = {0};
        bs_error err;
        double before = peak_bytes(), t0 = now();
        bs_diagram *d = bs_diagram_load(path, &err);
        double t1 = now();
        bs_model *m = d ? bs_model_build(d, NULL, 0, &err) : NULL;
        double t2 = now();
        if (!m) {
            bs_error_print(&err, stderr);
            _exit(1);
        }
        f.diagram_s = t1 - t0;
        f.model_s = t2 - t1;
        f.bytes = peak_bytes() - before;
        f.blocks = bs_model_block_count(m);
        if (write(fds[1], &f, sizeof f) != (ssize_t)sizeof f)
            _exit(1);
        _exit(0);              /* the kernel frees it all: no need to time that */
    }
    close(fds[1]);
    ssize_t got = read(fds[0], out, sizeof *out);
    close(fds[0]);
    int status;
    waitpid(pid, &status, 0);
    if (got != (ssize_t)sizeof *out || !WIFEXITED(status) || WEXITSTATUS(status))
        die("a load failed");
}

static int run_load(const char *models, long max_blocks)
{
    const long masses[] = {1250, 12500, 125000};   /* 8 blocks a mass, less one */
    double prev_blocks = 0, prev_time = 0, prev_bytes = 0;
    printf("load: the chain of masses (bench/gen_chain.c), YAML -> diagram -> model (checked)\n");
    printf("  %9s %10s %11s %11s %11s %12s %11s\n", "blocks", "file MB", "diagram s",
           "model s", "total s", "bytes/block", "time exp.");
    int bad = 0;
    for (size_t i = 0; i < sizeof masses / sizeof masses[0]; i++) {
        if (masses[i] * 8 > max_blocks)
            break;
        char path[1024], cmd[2200];
        snprintf(path, sizeof path, "%s/chain_load_%ld.yaml", models, masses[i]);
        snprintf(cmd, sizeof cmd, "'%s' %ld '%s'", BENCH_GEN_CHAIN, masses[i], path);
        if (access(path, R_OK) != 0 && system(cmd) != 0)
            die("gen_chain failed");
        FILE *f = fopen(path, "rb");
        if (!f)
            die("cannot read the generated chain");
        fseek(f, 0, SEEK_END);
        double mb = (double)ftell(f) / 1e6;
        fclose(f);
        load_figures best = {INFINITY, INFINITY, INFINITY, 0};
        for (int r = 0; r < (masses[i] > 20000 ? 2 : 3); r++) {
            load_figures lf;
            load_in_child(path, &lf);
            if (lf.diagram_s + lf.model_s < best.diagram_s + best.model_s)
                best = lf;
            best.bytes = fmin(best.bytes, lf.bytes);
        }
        double total = best.diagram_s + best.model_s, per = best.bytes / best.blocks;
        char growth[32] = "-";
        if (prev_blocks > 0)
            snprintf(growth, sizeof growth, "%.2f",
                     log(total / prev_time) / log(best.blocks / prev_blocks));
        printf("  %9d %10.1f %11.3f %11.3f %11.3f %12.0f %11s\n", best.blocks, mb,
               best.diagram_s, best.model_s, total, per, growth);
        if (best.blocks >= 900000)
            bad |= !(total < 3.0 && per < 600);
        prev_blocks = best.blocks;
        prev_time = total;
        prev_bytes = best.bytes;
    }
    (void)prev_bytes;
    printf("  targets at 1e6 blocks: < 3 s, < 600 bytes a block%s\n\n",
           bad ? " -- NOT MET" : "");
    return 0;
}

/* ---- reparam -------------------------------------------------------------------- */

static bs_model *load_or_die(const char *path)
{
    bs_error err;
    bs_model *m = bs_model_load(path, NULL, 0, &err);
    if (!m) {
        bs_error_print(&err, stderr);
        exit(1);
    }
    return m;
}

static double time_run(const bs_model *m)
{
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    bs_results *r = NULL;
    bs_error err;
    double t = now();
    if (bs_model_run(m, &opt, &r, &err) != 0) {
        bs_error_print(&err, stderr);
        exit(1);
    }
    t = now() - t;
    bs_results_free(r);
    return t;
}

static int run_reparam(const char *srcdir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/bench/models/suspension_road_scope.yaml", srcdir);
    bs_model *base = load_or_die(path);
    const int calls = 2000;
    double best_run = INFINITY, best_re = INFINITY;
    int same = 1;
    for (int r = 0; r < 5; r++) {
        best_run = fmin(best_run, time_run(base));
        double t = now();
        for (int i = 0; i < calls; i++) {
            char value[32];
            snprintf(value, sizeof value, "%d", 1000 + i);
            bs_override ov[2] = {{"c1", value}, {"c2", value}};
            bs_error err;
            bs_model *m = bs_model_with_overrides(base, ov, 2, &err);
            if (!m) {
                bs_error_print(&err, stderr);
                exit(1);
            }
            same &= bs_model_same_structure(m, base);
            bs_model_free(m);
        }
        best_re = fmin(best_re, (now() - t) / calls);
    }
    printf("reparam: bs_model_with_overrides (c1 = c2 = ...) on %s\n", path);
    printf("  one run %.3f ms; one re-evaluation %.1f us = %.2f %% of a run (target < 5 %%);"
           " structure %s\n\n", 1e3 * best_run, 1e6 * best_re, 100 * best_re / best_run,
           same ? "kept (schedule shared)" : "CHANGED");
    bs_model_free(base);
    return 0;
}

/* ---- sweep -------------------------------------------------------------------------- */

static double time_sweep(const char *blocksim, const char *model, int jobs, int variants)
{
    char cmd[3000];
    snprintf(cmd, sizeof cmd, "'%s' sweep '%s' --param 'c1=linspace(1000,6000,%d)' "
             "--tie c2=c1 --metric amplitude:scope.x --jobs %d > /dev/null", blocksim, model,
             variants, jobs);
    double t = now();
    if (system(cmd) != 0)
        die("the sweep failed");
    return now() - t;
}

static int run_sweep(const char *srcdir, const char *blocksim)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/bench/models/suspension_road_scope.yaml", srcdir);
    bs_model *m = load_or_die(path);
    cpu_set_t set;
    int cpus = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 1;
    const int variants = 200;
    double best1 = INFINITY, bestn = INFINITY, best_run = INFINITY;
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < 5; k++)    /* a warm run, as the sweep's variants are */
            best_run = fmin(best_run, time_run(m));
        best1 = fmin(best1, time_sweep(blocksim, path, 1, variants));
        if (cpus > 1)
            bestn = fmin(bestn, time_sweep(blocksim, path, cpus, variants));
    }
    double ratio = best1 / variants / best_run;  /* best against best */
    printf("sweep: %d variants of %s (whole processes, start-up included)\n", variants, path);
    printf("  one in-process run %.2f ms\n", 1e3 * best_run);
    printf("  --jobs 1: %.1f variants/s, %.2f ms a variant = %.2fx a run (target <= 1.2x)\n",
           variants / best1, 1e3 * best1 / variants, ratio);
    if (cpus > 1)
        printf("  --jobs %d: %.1f variants/s, %.2fx --jobs 1\n", cpus, variants / bestn,
               best1 / bestn);
    printf("\n");
    bs_model_free(m);
    return 0;
}

int main(int argc, char **argv)
{
    const char *only = NULL, *blocksim = BENCH_BLOCKSIM, *models = BENCH_MODELS_DIR;
    const char *srcdir = BENCH_SOURCE_DIR;
    long max_blocks = 2000000;
    for (int i = 1; i < argc; i++) {
        if (i + 1 < argc && strcmp(argv[i], "--only") == 0)
            only = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--blocksim") == 0)
            blocksim = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--models") == 0)
            models = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--srcdir") == 0)
            srcdir = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--max-blocks") == 0)
            max_blocks = atol(argv[++i]);
        else {
            fprintf(stderr, "usage: bench_load [--only load|reparam|sweep] [--blocksim PATH] "
                            "[--models DIR] [--srcdir DIR] [--max-blocks N]\n");
            return 2;
        }
    }
    int rc = 0;
    if (!only || strcmp(only, "load") == 0)
        rc |= run_load(models, max_blocks);
    if (!only || strcmp(only, "reparam") == 0)
        rc |= run_reparam(srcdir);
    if (!only || strcmp(only, "sweep") == 0)
        rc |= run_sweep(srcdir, blocksim);
    return rc;
}
