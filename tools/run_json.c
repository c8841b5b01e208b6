/*
 * run_json.c -- the summary of a run as `blocksim run --json` prints it:
 * model, status, t_end, the block that stopped it, the error of a run that
 * did not complete, every block's files, block-wide values and per-signal
 * values, the warnings of the model and the run, its events, and the
 * solver's counters (README, "--json").
 * The lab answers a run with the same keys, so the two cannot drift.
 */
#include <string.h>

#include "cli.h"

static void json_keys(bs_json *j, const bs_results *r, int b, int s)
{
    for (int k = 0; k < bs_results_key_count(r, b, s); k++) {
        double v;
        const char *key = bs_results_key(r, b, s, k, &v);
        bs_json_num(j, key, v);
    }
}

static void json_warnings(bs_json *j, const bs_model *m, const bs_results *r)
{
    char msg[2048];
    bs_json_array(j, "warnings");
    for (int i = 0; m && i < bs_model_warning_count(m); i++) {
        bs_error_format(bs_model_warning(m, i), msg, sizeof msg);
        bs_json_str(j, NULL, msg);
    }
    for (int i = 0; i < bs_results_warning_count(r); i++) {
        bs_error_format(bs_results_warning(r, i), msg, sizeof msg);
        bs_json_str(j, NULL, msg);
    }
    bs_json_end(j);
}

static void json_stats(bs_json *j, const bs_solver_stats *st)
{
    bs_json_object(j, "stats");
    bs_json_int(j, "steps", st->steps);
    bs_json_int(j, "rhs_evals", st->rhs_evals);
    bs_json_int(j, "rhs_evals_jacobian", st->rhs_evals_jacobian);
    bs_json_int(j, "jacobian_evals", st->jacobian_evals);
    bs_json_int(j, "linear_setups", st->linear_setups);
    bs_json_int(j, "error_test_fails", st->error_test_fails);
    bs_json_int(j, "nonlinear_iters", st->nonlinear_iters);
    bs_json_int(j, "convergence_fails", st->convergence_fails);
    bs_json_int(j, "events", st->events);
    bs_json_int(j, "root_evals", st->root_evals);
    bs_json_int(j, "restarts", st->restarts);
    bs_json_num(j, "last_step", st->last_step);
    bs_json_str(j, "linear_solver", st->linear_solver);  /* NULL (Adams): null */
    bs_json_int(j, "jacobian_nonzeros", st->jacobian_nonzeros);
    bs_json_int(j, "jacobian_colours", st->jacobian_colours);
    bs_json_end(j);
}

const char *bs_cli_event_direction(const bs_event *e)
{
    return e->function < 0 ? "time" : e->direction > 0 ? "rising" : "falling";
}

/* Every event: t, block, function (1-based, as in the text listing; null
   for a time event), direction. */
static void json_events(bs_json *j, const bs_results *r)
{
    bs_json_array(j, "events");
    for (long i = 0; i < bs_results_event_count(r); i++) {
        const bs_event *e = bs_results_event(r, i);
        bs_json_object(j, NULL);
        bs_json_num(j, "t", e->t);
        bs_json_str(j, "block", e->block);
        if (e->function >= 0)
            bs_json_int(j, "function", e->function + 1);
        else
            bs_json_null(j, "function");
        bs_json_str(j, "direction", bs_cli_event_direction(e));
        bs_json_end(j);
    }
    bs_json_end(j);
}

void bs_cli_run_json(bs_json *j, const char *model, const bs_model *m, const bs_results *r,
                     int rc, const bs_error *err)
{
    bs_json_str(j, "model", model);
    bs_json_str(j, "status", bs_results_partial(r) ? "partial" : "complete");
    bs_json_num(j, "t_end", bs_results_t_end(r));
    double stop_t;
    const char *stopper = bs_results_stopped_by(r, &stop_t);
    if (stopper) {
        bs_json_object(j, "stopped_by");
        bs_json_str(j, "block", stopper);
        bs_json_num(j, "t", stop_t);
        bs_json_end(j);
    }
    if (rc) {
        char msg[2048];
        bs_error_format(err, msg, sizeof msg);
        bs_json_str(j, "error", msg);
    }
    bs_json_object(j, "blocks");
    for (int b = 0; b < bs_results_block_count(r); b++) {
        const char *type, *name = bs_results_block(r, b, &type);
        bs_json_object(j, name);
        bs_json_str(j, "type", type);
        bs_json_array(j, "files");
        for (int i = 0; i < bs_results_block_file_count(r, b); i++)
            bs_json_str(j, NULL, bs_results_block_file(r, b, i));
        bs_json_end(j);
        int n_signals = bs_results_signal_count(r, b), first = 0;
        bs_json_object(j, "values");
        if (n_signals && !bs_results_signal(r, b, 0)) /* block-wide values come first */
            json_keys(j, r, b, first++);
        bs_json_end(j);
        bs_json_object(j, "signals");
        for (int s = first; s < n_signals; s++) {
            bs_json_object(j, bs_results_signal(r, b, s));
            json_keys(j, r, b, s);
            bs_json_end(j);
        }
        bs_json_end(j);
        bs_json_end(j);
    }
    bs_json_end(j);
    json_warnings(j, m, r);
    json_events(j, r);
    json_stats(j, bs_results_stats(r));
}
