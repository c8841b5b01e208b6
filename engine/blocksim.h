/*
 * blocksim.h -- the public API: load a YAML block diagram, check it, run
 * it, read the results.  All types are opaque; every _new/_load has a
 * _free, and _free(NULL) is safe.
 *
 *   bs_error err;
 *   bs_model *m = bs_model_load("model.yaml", overrides, n, &err);
 *   if (!m) { bs_error_print(&err, stderr); exit(2); }
 *   bs_run_options opt = bs_run_defaults();
 *   opt.out_dir = "out";
 *   bs_results *r = NULL;
 *   int rc = bs_model_run(m, &opt, &r, &err);   -- 0, or BS_E_* < 0
 *   ... bs_results_* ...
 *   bs_results_free(r); bs_model_free(m);
 */
#ifndef BLOCKSIM_H
#define BLOCKSIM_H

#include <signal.h>
#include <stdio.h>

#include "error.h"

#define BS_VERSION "0.1.0"

typedef struct bs_model bs_model;
typedef struct bs_results bs_results;

/* A -p name=value override: value is an expression of earlier parameters. */
typedef struct {
    const char *name;
    const char *value;
} bs_override;

/* Load, resolve parameters, build ports, infer widths and schedule.  On
   failure returns NULL with *err filled (file:line:column: message). */
bs_model *bs_model_load(const char *path, const bs_override *overrides,
                        int n_overrides, bs_error *err);
void bs_model_free(bs_model *m);

/* Warnings found while loading (a block connected to nothing...). */
int bs_model_warning_count(const bs_model *m);
const bs_error *bs_model_warning(const bs_model *m, int i);

/* The schedule, for `blocksim check`: one line per block in order. */
void bs_model_print_schedule(const bs_model *m, FILE *f);
int bs_model_state_count(const bs_model *m);

typedef struct {
    double stop_time;            /* NAN: as in the model                      */
    const char *out_dir;         /* where sinks write; created if missing      */
    volatile sig_atomic_t *stop_flag; /* set asynchronously (Ctrl-C): stop cleanly */
    FILE *progress;              /* NULL: none; else a terminal to draw on     */
} bs_run_options;

bs_run_options bs_run_defaults(void);

/* Run the model.  *results receives what the sinks reported, also on
   failure (partial).  Returns 0, BS_E_SOLVER, BS_E_INTERRUPTED, BS_E_IO... */
int bs_model_run(bs_model *m, const bs_run_options *opt, bs_results **results,
                 bs_error *err);

/* ---- Results -------------------------------------------------------------- */
typedef struct {
    long steps, rhs_evals, rhs_evals_jacobian, jacobian_evals,
         linear_setups, error_test_fails, nonlinear_iters, convergence_fails;
    double last_step, t_reached;
} bs_solver_stats;

int bs_results_partial(const bs_results *r);            /* 1 if not complete */
double bs_results_t_end(const bs_results *r);
const bs_solver_stats *bs_results_stats(const bs_results *r);
int bs_results_count(const bs_results *r);               /* number of entries */
/* Entry i: block name, block type, signal (NULL for block-wide), key, value */
void bs_results_entry(const bs_results *r, int i, const char **block,
                      const char **type, const char **signal,
                      const char **key, double *value);
/* Files written, in order */
int bs_results_file_count(const bs_results *r);
const char *bs_results_file(const bs_results *r, int i, const char **block);
/* Look one up: returns 0 and *value, or -1 */
int bs_results_get(const bs_results *r, const char *block, const char *signal,
                   const char *key, double *value);
void bs_results_free(bs_results *r);

#endif
