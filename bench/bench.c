/*
 * bench.c -- blocksim against hand-written C on CVODE, case by case.
 *
 *   bench [--repeats R] [--only NAME] [--models DIR] [--srcdir DIR]
 *
 * How it works: each case is one system (linear, or hybrid: below), once
 * as a YAML diagram run through the public API (bs_model_load, then
 * bs_model_run with no sinks, so no file is written), and once as a plain
 * C right-hand side (hand.c) driving CVODE directly with the linear solver
 * that suits its pattern -- the one blocksim's `auto` picks, which the
 * table checks:
 *
 *   dense (small models): a dense matrix, dense LU and CVODE's own
 *     difference-quotient Jacobian, exactly as engine/run/solver.c does;
 *   band (the chains of 100 masses and more): CVODE's band matrix and
 *     band LU with the chain's Jacobian written out by hand, the best a
 *     CVODE user can do for this pattern; blocksim fills the same band
 *     from the blocks' exact partials (engine/run/jacobian.c) and, the
 *     chain being affine, evaluates it as f = J x + G s(t) rather than
 *     block by block (engine/run/sim.c).
 *
 * Both sides use scalar tolerances, max steps (and max step when set), and
 * one CVode call in CV_NORMAL mode towards each output time t0 + k dt,
 * with the stop time set before every call, as engine/run/sim.c does.  The
 * hand-written right-hand sides and Jacobians compute the same arithmetic
 * in the same order as the blocks, so CVODE sees bit-identical values and
 * every counter must agree (for the band cases, whose sums blocksim
 * forms as J x + G s, the counts must and the last step to 1e-6); the
 * table says so or shows the difference.
 *
 * Timing: each side runs in a child process of its own (fork), which times
 * itself with CLOCK_MONOTONIC and reports back through a pipe; its peak
 * resident memory from getrusage before it exits.  The two sides alternate back to back
 * over R repeats so that their ratio is measured under the same machine
 * load; the table gives the best time of each side, their ratio and the
 * median of the per-repeat ratios (steadier when other work shares the
 * machine).  Loading the YAML is timed apart from the run; the ratio is of
 * run times (the hand-written run time includes its CVODE set-up and
 * teardown, as bs_model_run's includes the engine's).  Memory is reported
 * as peak MB and as bytes per state above an idle child's peak.
 *
 * Hybrid cases ("ball", "saturation") time the event machinery the same
 * way (each child running its side once untimed before the timed run: at
 * under a millisecond, a fresh process's first touches are half of it): the hand-written side registers the same zero-crossing functions
 * with CVodeRootInit (same directions, CVodeSetNoInactiveRootWarn), and
 * at each root CVODE returns it does what the blocks do (reset the ball's
 * velocity, switch the saturation's mode) and calls CVodeReInit, summing
 * CVODE's counters over the restarts as engine/run/solver.c does.  Then
 * the events, the root function evaluations and the restarts must agree
 * with every other counter: the engine's events cost the solver restarts
 * they need and nothing more.
 *
 * The chains simulated for 1 s at 10^3, 10^4, 10^5 states (and 10^6
 * blocks) end with a scaling table and the growth exponents of time and
 * memory over N (least squares on logarithms).  Then bench_whole.c times
 * whole processes and bench_format.c the number formatting.
 *
 * This file talks to CVODE itself, unlike the engine (where solver.c is
 * the only one): that is the point of the comparison.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "blocksim/blocksim.h"
#include "bench.h"
#include "hand.h"

#ifndef BENCH_SOURCE_DIR
#define BENCH_SOURCE_DIR "."      /* the source tree: bench/models/ */
#endif
#ifndef BENCH_MODELS_DIR
#define BENCH_MODELS_DIR "bench"  /* where gen_chain wrote chain_N.yaml */
#endif

/* ---- Cases ------------------------------------------------------------------ */

typedef struct {
    const char *name;          /* label in the table                         */
    char model[512];           /* YAML file for blocksim                     */
    int n;                     /* continuous states                          */
    CVRhsFn rhs;               /* hand-written right-hand side               */
    CVLsJacFn band_jacobian;   /* its band Jacobian; NULL: dense + CVODE's DQ */
    void *data;                /* its parameters                             */
    double t0, stop, dt;       /* start, stop time (both sides), output step */
    double rtol, atol;         /* tolerances, as in the YAML                 */
    double max_step;           /* 0: none                                    */
    long max_steps;            /* per CVode call                             */
    int repeats;               /* timing repeats (best of)                   */
    int scaling;               /* one of the 1 s chains of the scaling table */
    const double *y0;          /* the initial state; NULL: from rest         */
    int n_roots;               /* hybrid cases: zero-crossing functions ...  */
    const int *directions;     /* ... the directions that count              */
    CVRootFn roots;            /* ... the functions                          */
    hand_root_fn *on_root;     /* what the blocks do at a root               */
    void (*start)(void *data); /* the case's own state (a mode) at the start */
    int warm;                  /* each child runs its side once untimed first */
} bench_case;

typedef struct {               /* CVODE's counters after a run              */
    long steps;                /* internal steps                             */
    long rhs, rhs_jac;         /* rhs evaluations: integrator, Jacobian      */
    long jacs, setups;         /* Jacobians, linear-solver setups (LU)       */
    long newton;               /* Newton iterations                          */
    long err_fails, conv_fails; /* error-test and convergence failures       */
    double last_h, t_end;      /* last step size, time reached               */
    long events, root_evals, restarts; /* zero crossings, g evaluations, ReInits */
} counters;

typedef struct {               /* what a child reports                       */
    counters c;
    double load, run;          /* seconds (load: blocksim only)              */
    int blocks;                /* blocksim: the model's blocks               */
    int colours;               /* blocksim: evaluations per Jacobian         */
    char solver[16];           /* blocksim: its linear solver                */
    long peak_kb;              /* its peak resident memory (getrusage)       */
} report;

double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, compare_doubles);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static void need(int flag, const char *call)
{
    if (flag < 0) {
        fprintf(stderr, "bench: %s failed: %s\n", call, CVodeGetReturnFlagName(flag));
        exit(1);
    }
}

static void need_ptr(const void *p, const char *call)
{
    if (!p) {
        fprintf(stderr, "bench: %s failed\n", call);
        exit(1);
    }
}

/* ---- The hand-written side ------------------------------------------------------ */

/* CVODE's counters since its last (re)start, added to *out (CVodeReInit
   sets them to zero: engine/run/solver.c banks them the same way). */
static void add_counters(void *cv, int roots, counters *out)
{
    long v[9] = {0};
    need(CVodeGetNumSteps(cv, &v[0]), "CVodeGetNumSteps");
    need(CVodeGetNumRhsEvals(cv, &v[1]), "CVodeGetNumRhsEvals");
    need(CVodeGetNumLinRhsEvals(cv, &v[2]), "CVodeGetNumLinRhsEvals");
    need(CVodeGetNumJacEvals(cv, &v[3]), "CVodeGetNumJacEvals");
    need(CVodeGetNumLinSolvSetups(cv, &v[4]), "CVodeGetNumLinSolvSetups");
    need(CVodeGetNumNonlinSolvIters(cv, &v[5]), "CVodeGetNumNonlinSolvIters");
    need(CVodeGetNumErrTestFails(cv, &v[6]), "CVodeGetNumErrTestFails");
    need(CVodeGetNumNonlinSolvConvFails(cv, &v[7]), "CVodeGetNumNonlinSolvConvFails");
    if (roots)
        need(CVodeGetNumGEvals(cv, &v[8]), "CVodeGetNumGEvals");
    out->steps += v[0], out->rhs += v[1], out->rhs_jac += v[2], out->jacs += v[3];
    out->setups += v[4], out->newton += v[5], out->err_fails += v[6];
    out->conv_fails += v[7], out->root_evals += v[8];
}

static void hand_run(const bench_case *bc, counters *out)
{
    SUNContext ctx;
    memset(out, 0, sizeof *out);
    if (bc->start)
        bc->start(bc->data);
    need(SUNContext_Create(NULL, &ctx), "SUNContext_Create");
    N_Vector y = N_VNew_Serial(bc->n, ctx);
    need_ptr(y, "N_VNew_Serial");
    N_VConst(0.0, y); /* the linear models start from rest */
    for (int i = 0; bc->y0 && i < bc->n; i++)
        N_VGetArrayPointer(y)[i] = bc->y0[i];
    void *cv = CVodeCreate(CV_BDF, ctx);
    need_ptr(cv, "CVodeCreate");
    need(CVodeInit(cv, bc->rhs, bc->t0, y), "CVodeInit");
    need(CVodeSetUserData(cv, bc->data), "CVodeSetUserData");
    need(CVodeSStolerances(cv, bc->rtol, bc->atol), "CVodeSStolerances");
    need(CVodeSetMaxNumSteps(cv, bc->max_steps), "CVodeSetMaxNumSteps");
    if (bc->max_step > 0)
        need(CVodeSetMaxStep(cv, bc->max_step), "CVodeSetMaxStep");
    SUNMatrix A;
    SUNLinearSolver ls;
    if (bc->band_jacobian) {
        A = SUNBandMatrix(bc->n, CHAIN_UPPER, CHAIN_LOWER, ctx);
        need_ptr(A, "SUNBandMatrix");
        ls = SUNLinSol_Band(y, A, ctx);
        need_ptr(ls, "SUNLinSol_Band");
    } else {
        A = SUNDenseMatrix(bc->n, bc->n, ctx);
        need_ptr(A, "SUNDenseMatrix");
        ls = SUNLinSol_Dense(y, A, ctx);
        need_ptr(ls, "SUNLinSol_Dense");
    }
    need(CVodeSetLinearSolver(cv, ls, A), "CVodeSetLinearSolver");
    if (bc->band_jacobian)
        need(CVodeSetJacFn(cv, bc->band_jacobian), "CVodeSetJacFn");
    int found[8];              /* CVodeGetRootInfo: direction per function   */
    if (bc->n_roots) {
        need(CVodeRootInit(cv, bc->n_roots, bc->roots), "CVodeRootInit");
        need(CVodeSetRootDirection(cv, (int *)bc->directions), "CVodeSetRootDirection");
        need(CVodeSetNoInactiveRootWarn(cv), "CVodeSetNoInactiveRootWarn");
    }

    /* to each output time t0 + k dt, never past the stop time; at a root,
       what the blocks do, and a restart if they changed anything (not at
       the end, where nothing is left to integrate: as engine/run/sim.c) */
    const double eps = 1e-9 * bc->dt;
    double t = bc->t0;
    for (long k = 1; t < bc->stop - eps; k++) {
        double tout = fmin(bc->stop, bc->t0 + (double)k * bc->dt);
        sunrealtype reached;
        int flag;
        do {
            need(CVodeSetStopTime(cv, bc->stop), "CVodeSetStopTime");
            need(flag = CVode(cv, tout, y, &reached, CV_NORMAL), "CVode");
            if (flag != CV_ROOT_RETURN)
                break;
            need(CVodeGetRootInfo(cv, found), "CVodeGetRootInfo");
            for (int i = 0; i < bc->n_roots; i++)
                out->events += found[i] != 0;
            if (bc->on_root(bc->data, reached, N_VGetArrayPointer(y), found) &&
                reached < bc->stop - eps) {
                add_counters(cv, 1, out);
                out->restarts++;
                need(CVodeReInit(cv, reached, y), "CVodeReInit");
            }
        } while (reached < tout - eps);
        t = tout;
    }

    sunrealtype h;
    add_counters(cv, bc->n_roots > 0, out);
    need(CVodeGetLastStep(cv, &h), "CVodeGetLastStep");
    out->last_h = h;
    out->t_end = t;

    CVodeFree(&cv);
    SUNLinSolFree(ls);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
}

/* ---- The blocksim side: the public API ---------------------------------------- */

/* The block count, from the first line of the schedule print-out. */
static int block_count(const bs_model *m)
{
    char *text = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&text, &size);
    int n = 0;
    if (f) {
        bs_model_print_schedule(m, f);
        fclose(f);
        if (sscanf(text, "%d blocks", &n) != 1)
            n = 0;
    }
    free(text);
    return n;
}

static void blocksim_side(const bench_case *bc, report *out)
{
    bs_error err;
    double t = bench_now();
    bs_model *m = bs_model_load(bc->model, NULL, 0, &err);
    out->load = bench_now() - t;
    if (!m) {
        bs_error_print(&err, stderr);
        exit(1);
    }
    if (bs_model_state_count(m) != bc->n) {
        fprintf(stderr, "bench: %s has %d states, the hand-written side %d\n", bc->model,
                bs_model_state_count(m), bc->n);
        exit(1);
    }
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;        /* no sinks anyway: write nothing */
    opt.stop_time = bc->stop;
    bs_results *r = NULL;
    if (bc->warm && bs_model_run(m, &opt, &r, &err) == 0) {
        bs_results_free(r);
        r = NULL;
    }
    t = bench_now();
    if (bs_model_run(m, &opt, &r, &err) != 0) {
        bs_error_print(&err, stderr);
        exit(1);
    }
    out->run = bench_now() - t;
    const bs_solver_stats *st = bs_results_stats(r);
    out->c = (counters){st->steps, st->rhs_evals, st->rhs_evals_jacobian, st->jacobian_evals,
                        st->linear_setups, st->nonlinear_iters, st->error_test_fails,
                        st->convergence_fails, st->last_step, bs_results_t_end(r),
                        st->events, st->root_evals, st->restarts};
    snprintf(out->solver, sizeof out->solver, "%s",
             st->linear_solver ? st->linear_solver : "none");
    out->colours = st->jacobian_colours;
    out->blocks = block_count(m);
    bs_results_free(r);
    bs_model_free(m);
}

/* ---- One side in a child of its own -------------------------------------------- */

/* side 0: blocksim, 1: hand-written, -1: nothing (the idle baseline). */
static report in_child(const bench_case *bc, int side)
{
    int fd[2];
    if (pipe(fd) != 0) {
        perror("bench: pipe");
        exit(1);
    }
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) {
        perror("bench: fork");
        exit(1);
    }
    if (pid == 0) {
        close(fd[0]);
        report r = {0};
        if (side == 0) {
            blocksim_side(bc, &r);
        } else if (side == 1) {
            if (bc->warm)
                hand_run(bc, &r.c);
            double t = bench_now();
            hand_run(bc, &r.c);
            r.run = bench_now() - t;
        }
        struct rusage ru;
        if (getrusage(RUSAGE_SELF, &ru) == 0)
            r.peak_kb = ru.ru_maxrss;
        ssize_t w = write(fd[1], &r, sizeof r);
        _exit(w == (ssize_t)sizeof r ? 0 : 1);
    }
    close(fd[1]);
    report r = {0};
    ssize_t got = read(fd[0], &r, sizeof r);
    close(fd[0]);
    int status;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) ||
        got != (ssize_t)sizeof r) {
        fprintf(stderr, "bench: the %s side of %s failed\n", side ? "hand" : "blocksim",
                bc ? bc->name : "baseline");
        exit(1);
    }
    return r;
}

/* ---- One case: alternate the sides, keep the best times ----------------------- */

typedef struct {               /* a case's outcome, for the scaling table   */
    const bench_case *bc;
    double bs_run, hand_run, median;   /* best seconds; median ratio        */
    double bs_load;
    long bs_kb, hand_kb;       /* peak resident memory                       */
} outcome;

static long idle_kb;           /* an idle child's peak: the memory floor     */

static int same_counts(const counters *a, const counters *b)
{
    return a->steps == b->steps && a->rhs == b->rhs && a->rhs_jac == b->rhs_jac &&
           a->jacs == b->jacs && a->setups == b->setups && a->newton == b->newton &&
           a->err_fails == b->err_fails && a->conv_fails == b->conv_fails &&
           a->t_end == b->t_end && a->events == b->events && a->root_evals == b->root_evals &&
           a->restarts == b->restarts;
}

static int same(const counters *a, const counters *b)
{
    return same_counts(a, b) && a->last_h == b->last_h;
}

static double per_state(long kb, int n)
{
    return kb > idle_kb ? 1024.0 * (double)(kb - idle_kb) / n : 0.0;
}

static void print_row(const char *side, double load_ms, double run_ms, long kb, int n,
                      const counters *c)
{
    char load[32] = "-";
    if (load_ms >= 0)
        snprintf(load, sizeof load, "%.2f", load_ms);
    printf("  %-9s %9s %10.2f %8.1f %7.0f %6ld %7ld %7ld %5ld %6ld %7ld %4ld  %.6e\n", side,
           load, run_ms, kb / 1024.0, per_state(kb, n), c->steps, c->rhs, c->rhs_jac, c->jacs,
           c->setups, c->newton, c->err_fails, c->last_h);
}

static int run_case(const bench_case *bc, int repeats, outcome *o)
{
    double ratios[MAX_REPEATS];  /* per repeat: the pair run back to back */
    report bs = {0}, hand = {0};
    *o = (outcome){bc, INFINITY, INFINITY, 0, INFINITY, 0, 0};
    for (int r = 0; r < repeats; r++) {
        double time[2];
        for (int k = 0; k < 2; k++) {
            int side = (k + r) % 2; /* alternate which runs first */
            report got = in_child(bc, side);
            time[side] = got.run;
            if (side) {
                hand = got;
                o->hand_run = fmin(o->hand_run, got.run);
                o->hand_kb = got.peak_kb > o->hand_kb ? got.peak_kb : o->hand_kb;
            } else {
                bs = got;
                o->bs_run = fmin(o->bs_run, got.run);
                o->bs_load = fmin(o->bs_load, got.load);
                o->bs_kb = got.peak_kb > o->bs_kb ? got.peak_kb : o->bs_kb;
            }
        }
        ratios[r] = time[0] / time[1];
    }
    o->median = bench_median(ratios, repeats);
    const char *want = bc->band_jacobian ? "band" : "dense";
    printf("%s: %d states, %d blocks, stop %g s, output every %g s, rtol %g, atol %g, "
           "%d repeats\n", bc->name, bc->n, bs.blocks, bc->stop, bc->dt, bc->rtol, bc->atol,
           repeats);
    printf("  linear solver: hand %s%s; blocksim (auto) %s, %s\n", want,
           bc->band_jacobian ? " with its Jacobian by hand" : " with CVODE's DQ Jacobian",
           bs.solver, bs.colours ? "difference quotients" : "exact Jacobian from the blocks");
    printf("  %-9s %9s %10s %8s %7s %6s %7s %7s %5s %6s %7s %4s  %s\n", "side", "load ms",
           "run ms", "peak MB", "B/state", "steps", "rhs", "rhs-jac", "jacs", "setups",
           "newton", "etf", "last step");
    print_row("blocksim", 1e3 * o->bs_load, 1e3 * o->bs_run, o->bs_kb, bc->n, &bs.c);
    print_row("hand", -1, 1e3 * o->hand_run, o->hand_kb, bc->n, &hand.c);
    if (bc->n_roots)
        printf("  events: blocksim %ld, hand %ld; root function evaluations %ld, %ld; "
               "restarts %ld, %ld\n", bs.c.events, hand.c.events, bs.c.root_evals,
               hand.c.root_evals, bs.c.restarts, hand.c.restarts);
    /* dense: the blocks evaluate the diagram, bit for bit the hand-written
       arithmetic.  band: blocksim evaluates the affine chain as J x + G s
       (run/sim.c), whose sums round in another order: the counts must
       still agree, the last step to 1e-6 */
    const char *verdict;
    int ok;
    if (same(&bs.c, &hand.c)) {
        ok = 1, verdict = "identical";
    } else if (bc->band_jacobian && same_counts(&bs.c, &hand.c) &&
               fabs(bs.c.last_h - hand.c.last_h) <= 1e-6 * fabs(hand.c.last_h)) {
        ok = 1, verdict = "identical counts, last step within 1e-6 (J x + G s rounds "
                          "otherwise)";
    } else {
        ok = 0, verdict = "DIFFER";
    }
    if (strcmp(bs.solver, want) != 0)
        ok = 0, verdict = "SOLVER DIFFERS";
    printf("  run-time ratio blocksim/hand: %.3f best/best, %.3f median of pairs; "
           "counters %s\n", o->bs_run / o->hand_run, o->median, verdict);
    long evals = bs.c.rhs + bs.c.rhs_jac;
    printf("  blocksim extra: %.3f us per rhs evaluation, %.1f ns per block and evaluation\n\n",
           1e6 * (o->bs_run - o->hand_run) / (double)evals,
           bs.blocks ? 1e9 * (o->bs_run - o->hand_run) / (double)evals / bs.blocks : 0.0);
    return ok ? 0 : 1;
}

/* ---- The scaling table -------------------------------------------------------------- */

/* Slope of log y over log x, least squares. */
static double growth(const double *x, const double *y, int n)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int i = 0; i < n; i++) {
        double lx = log(x[i]), ly = log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

static void print_scaling(const outcome *o, int n)
{
    double states[16], bs_t[16], hand_t[16], bs_m[16], hand_m[16];
    int k = 0, any = 0;
    for (int i = 0; i < n; i++)
        any |= o[i].bc && o[i].bc->scaling;
    if (!any)
        return;
    printf("scaling: the chains over 1 s, band solver on both sides\n");
    printf("  %8s %8s %9s %10s %10s %6s %8s %9s %9s %9s\n", "states", "blocks", "load ms",
           "bs run ms", "hand ms", "ratio", "median", "bs MB", "bs B/st", "hand B/st");
    for (int i = 0; i < n && k < 16; i++) {
        if (!o[i].bc || !o[i].bc->scaling)
            continue;
        int ns = o[i].bc->n;
        printf("  %8d %8d %9.1f %10.1f %10.1f %6.3f %8.3f %9.1f %9.0f %9.0f\n", ns,
               4 * ns - 1, 1e3 * o[i].bs_load, 1e3 * o[i].bs_run, 1e3 * o[i].hand_run,
               o[i].bs_run / o[i].hand_run, o[i].median, o[i].bs_kb / 1024.0,
               per_state(o[i].bs_kb, ns), per_state(o[i].hand_kb, ns));
        states[k] = ns;
        bs_t[k] = o[i].bs_run;
        hand_t[k] = o[i].hand_run;
        bs_m[k] = fmax(1.0, (double)(o[i].bs_kb - idle_kb));
        hand_m[k] = fmax(1.0, (double)(o[i].hand_kb - idle_kb));
        k++;
    }
    if (k >= 2)
        printf("  growth over N (slope of log-log): time blocksim N^%.2f, hand N^%.2f; "
               "memory blocksim N^%.2f, hand N^%.2f\n\n", growth(states, bs_t, k),
               growth(states, hand_t, k), growth(states, bs_m, k), growth(states, hand_m, k));
}

/* ---- Main ---------------------------------------------------------------------- */

static void usage(void)
{
    fprintf(stderr, "usage: bench [--repeats R] [--only NAME] [--models DIR] [--srcdir DIR]\n"
                    "  R: timing repeats for every case (default: by case size)\n"
                    "  NAME: run only that case (suspension, chain-10, chain-100, chain-500,\n"
                    "        chain-5000, chain-50000, chain-125000, scaling (the last four),\n"
                    "        chain-100-cells, ball, saturation, quarter_car (the hybrid cases),\n"
                    "        whole (whole processes), format)\n"
                    "  DIR: where chain_N.yaml are (default " BENCH_MODELS_DIR ");\n"
                    "       the source tree (default " BENCH_SOURCE_DIR ")\n");
    exit(2);
}

#define N_CHAINS 6

int main(int argc, char **argv)
{
    const char *models = BENCH_MODELS_DIR, *srcdir = BENCH_SOURCE_DIR, *only = NULL;
    int repeats = 0;
    for (int i = 1; i < argc; i++) {
        if (i + 1 < argc && strcmp(argv[i], "--repeats") == 0)
            repeats = atoi(argv[++i]);
        else if (i + 1 < argc && strcmp(argv[i], "--only") == 0)
            only = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--models") == 0)
            models = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--srcdir") == 0)
            srcdir = argv[++i];
        else
            usage();
    }
    if (repeats < 0 || repeats > MAX_REPEATS)
        usage();

    suspension susp = suspension_make();
    /* gen_chain.c's parameters m, k, c, F0, w.  The small chains keep the
       stop times of the dense comparison (each case measurable, the whole
       run within minutes); the 1 s chains are the scaling table. */
    const double m = 1, k = 400, c = 0.4, F0 = 1, w = 5;
    static chain chains[N_CHAINS];
    const long chain_n[N_CHAINS] = {10, 100, 500, 5000, 50000, 125000};
    const double chain_stop[N_CHAINS] = {40, 10, 1, 1, 1, 1};
    const int chain_repeats[N_CHAINS] = {10, 5, 5, 3, 3, 1};
    bench_case cases[5 + N_CHAINS];
    int n_cases = 0;
    cases[n_cases++] = (bench_case){.name = "suspension", .n = 4, .rhs = suspension_rhs,
                                    .data = &susp, .t0 = 0, .stop = 20, .dt = 0.01,
                                    .rtol = 1e-8, .atol = 1e-10, .max_steps = 100000,
                                    .repeats = 10};
    snprintf(cases[0].model, sizeof cases[0].model, "%s/bench/models/suspension_road.yaml",
             srcdir);
    static char names[N_CHAINS][32];
    for (int i = 0; i < N_CHAINS; i++) {
        chains[i] = (chain){.n = chain_n[i], .inv_m = 1 / m, .k = k, .c = c, .F0 = F0, .w = w};
        snprintf(names[i], sizeof names[i], "chain-%ld", chain_n[i]);
        bench_case *bc = &cases[n_cases++];
        int n = (int)(2 * chain_n[i]);
        *bc = (bench_case){.name = names[i], .n = n, .rhs = chain_rhs,
                           .band_jacobian = n >= 100 ? chain_band_jacobian : NULL,
                           .data = &chains[i], .t0 = 0, .stop = chain_stop[i], .dt = 0.01,
                           .rtol = 1e-6, .atol = 1e-9, .max_steps = 100000,
                           .repeats = chain_repeats[i], .scaling = chain_stop[i] == 1};
        snprintf(bc->model, sizeof bc->model, "%s/chain_%ld.yaml", models, chain_n[i]);
    }
    /* chain-100 from 100 subsystem instances of three files (gen_chain
       --cells): flattened, the same blocks in the same order, so the same
       hand-written side, the same counters and the same speed */
    cases[n_cases] = cases[2];
    cases[n_cases].name = "chain-100-cells";
    snprintf(cases[n_cases++].model, sizeof cases[0].model, "%s/chain_100_cells.yaml", models);

    /* the hybrid cases: bench/models/ball.yaml, saturated_oscillator.yaml
       (2 states each: dense, with CVODE's difference quotients).  They run
       in a millisecond or less, of which a fresh process's first run spends
       half on its first touches (page faults, the SUNDIALS symbols bound
       lazily): so each child runs its side once before the timed run, and
       the ratio is of the runs themselves, as on the hybrid branch, where
       both sides ran in one process */
    static ball the_ball = {-9.81, 0.8};
    static const double ball_y0[] = {0, 10};   /* [v, x]: dropped from 10 m */
    static const int ball_directions[] = {-1}, saturation_directions[] = {0, 0};
    static saturated the_oscillator = {.F = 3, .w = 2.5, .inv_m = 1 / 1.0, .k = 4, .c = 0.4};
    cases[n_cases++] = (bench_case){.name = "ball", .n = 2, .rhs = ball_rhs, .data = &the_ball,
                                    .t0 = 0, .stop = 11.5, .dt = 0.01, .rtol = 1e-8,
                                    .atol = 1e-10, .max_steps = 100000, .repeats = 10,
                                    .warm = 1, .y0 = ball_y0, .n_roots = 1, .directions = ball_directions,
                                    .roots = ball_roots, .on_root = ball_root};
    snprintf(cases[n_cases - 1].model, sizeof cases[0].model, "%s/bench/models/ball.yaml",
             srcdir);
    cases[n_cases++] = (bench_case){.name = "saturation", .n = 2, .rhs = saturated_rhs,
                                    .data = &the_oscillator, .t0 = 0, .stop = 20, .dt = 0.01,
                                    .rtol = 1e-8, .atol = 1e-10, .max_steps = 100000,
                                    .repeats = 10, .warm = 1, .n_roots = 2,
                                    .directions = saturation_directions,
                                    .roots = saturated_roots, .on_root = saturated_root,
                                    .start = saturated_start};
    snprintf(cases[n_cases - 1].model, sizeof cases[0].model,
             "%s/bench/models/saturated_oscillator.yaml", srcdir);
    /* models/quarter_car.yaml: the fcn block's switches (the road's two
       conditions, the tyre's max) and a dead zone, 5 functions, 4 states */
    static quarter_car the_car = {.ms = 400, .mu = 40, .ks = 20000, .cs = 1500, .kt = 2e5,
                                  .kb = 2e5, .gap = 0.05, .rebound_gap = 0.08, .h = 0.08,
                                  .L = 0.5, .V = 10, .t_bump = 0.2};
    static const int quarter_directions[] = {0, 0, 0, 0, 0};
    the_car.bump_end = the_car.t_bump + the_car.L / the_car.V;
    the_car.preload = (the_car.ms + the_car.mu) * 9.81;
    the_car.inv_ms = 1 / the_car.ms;
    cases[n_cases++] = (bench_case){.name = "quarter_car", .n = 4, .rhs = quarter_rhs,
                                    .data = &the_car, .t0 = 0, .stop = 2, .dt = 0.001,
                                    .rtol = 1e-10, .atol = 1e-12, .max_steps = 100000,
                                    .repeats = 10, .warm = 1, .n_roots = 5,
                                    .directions = quarter_directions,
                                    .roots = quarter_roots, .on_root = quarter_root,
                                    .start = quarter_start};
    snprintf(cases[n_cases - 1].model, sizeof cases[0].model, "%s/models/quarter_car.yaml",
             srcdir);

    printf("blocksim %s vs hand-written C on CVODE (BDF, Newton; dense LU with CVODE's\n"
           "difference-quotient Jacobian for small models, band LU with the Jacobian by\n"
           "hand for the chains of 100 masses and more).  Wall-clock ms, best of the\n"
           "repeats, each side in a child process; rhs and rhs-jac: right-hand-side\n"
           "evaluations by the integrator and for the Jacobian; jacs, setups, newton, etf:\n"
           "Jacobians, linear-solver setups, Newton iterations, error-test failures.\n\n",
           BS_VERSION);
    idle_kb = in_child(NULL, -1).peak_kb;
    int bad = 0;
    outcome done[5 + N_CHAINS] = {{0}};
    for (int i = 0; i < n_cases; i++)
        if (!only || strcmp(cases[i].name, only) == 0 ||
            (strcmp(only, "scaling") == 0 && cases[i].scaling))
            bad |= run_case(&cases[i], repeats ? repeats : cases[i].repeats, &done[i]);
    print_scaling(done, n_cases);
    if (!only || strcmp(only, "whole") == 0)
        bad |= bench_whole(srcdir, repeats ? repeats : 20);
    if (!only || strcmp(only, "format") == 0)
        bad |= bench_format(repeats ? repeats : 10);
    return bad;
}
