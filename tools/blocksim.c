/*
 * blocksim.c -- the command-line program: the command table, and the
 * commands run, check and blocks (the others live in cmd_*.c).
 *
 * Every command parses its options through the one option parser
 * (options.h) from a table of its own, so `blocksim COMMAND --help` and
 * "did you mean" work the same everywhere.
 *
 * Exit status: 0 success; 1 the run failed (solver, files); 2 the model or
 * the command line is wrong; 130 interrupted (Ctrl-C), 143 terminated
 * (SIGTERM), 129 hung up (SIGHUP) -- results kept and marked partial.
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "blocksim/block.h"
#include "blocksim/blocksim.h"
#include "cli.h"
#include "plot.h"
#include "report.h"

/* ---- The command table -------------------------------------------------------- */

static int cmd_run(int argc, char **argv);
static int cmd_check(int argc, char **argv);
static int cmd_blocks(int argc, char **argv);

typedef struct {
    const char *name;
    bs_command_fn fn;
    const char *summary;       /* one line for `blocksim --help`             */
} command;

static const command commands[] = {
    {"run", cmd_run, "load, check and simulate MODEL; sinks write into --out (default out/)"},
    {"check", cmd_check, "load and check MODEL and print the block schedule"},
    {"blocks", cmd_blocks, "list the block types, or describe one"},
    {"plot", bs_cmd_plot, "draw CSV files (scope, psd, sweep, freqresp) as PNG and SVG"},
    {"sweep", bs_cmd_sweep, "run MODEL over a grid of parameter values, in parallel"},
    {"linearize", bs_cmd_linearize, "A, B, C, D of the diagram around its initial state"},
    {"modes", bs_cmd_modes, "roots, frequencies, damping, mode shapes, modal split of x(0)"},
    {"tf", bs_cmd_tf, "transfer function coefficients from a source to a signal"},
    {"freqresp", bs_cmd_freqresp, "frequency response, or the steady response to the sines"},
    {"graph", bs_cmd_graph, "draw the diagram (Graphviz): blocks, wires, subsystems, problems"},
    {"schema", bs_cmd_schema, "the JSON Schema of model files, for editors"},
    {"lab", bs_cmd_lab, "serve MODEL as a live page: sliders re-run it, charts, summary, modes"},
    {NULL, NULL, NULL}
};

static int usage(FILE *f)
{
    fprintf(f, "usage: blocksim COMMAND [arguments] [options]   (blocksim COMMAND --help)\n"
               "       blocksim --help | --version\n\ncommands:\n");
    for (const command *c = commands; c->name; c++)
        fprintf(f, "  %-10s %s\n", c->name, c->summary);
    fprintf(f, "\nexit status: 0 ok, 1 run failed, 2 bad model or arguments, 130 interrupted\n");
    return f == stdout ? 0 : 2;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage(stderr);
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 ||
        strcmp(argv[1], "help") == 0)
        return usage(stdout);
    if (strcmp(argv[1], "--version") == 0) {
        printf("blocksim %s\n", BS_VERSION);
        return 0;
    }
    for (const command *c = commands; c->name; c++)
        if (strcmp(argv[1], c->name) == 0)
            return c->fn(argc - 1, argv + 1);
    const char *names[32];
    size_t n = 0;
    for (const command *c = commands; c->name && n < 32; c++)
        names[n++] = c->name;
    const char *near = bs_suggest(argv[1], names, n);
    if (near)
        return bs_cli_usage_error("unknown command '%s' (did you mean '%s'?)", argv[1], near);
    return bs_cli_usage_error("unknown command '%s'", argv[1]);
}

/* ---- run and check: options ------------------------------------------------------- */

enum { O_PARAM = 1, O_STOP = 2, O_OUT = 4, O_JSON = 8, O_STATS = 16, O_PLOT = 32, O_FROM = 64,
       O_TO = 128, O_MARKS = 256, O_BANDS = 512, O_FREQ_UNIT = 1024, O_REPORT = 2048,
       O_WITH = 4096, O_FORMAT = 8192, O_EVENTS = 16384 };

static const bs_option run_options[] = {
    {"--with", NULL, O_WITH, "SWAP", "apply a swap file to MODEL first: blocks replaced, added "
     "or removed, wires, parameters (repeatable)"},
    {"-p", "--param", O_PARAM, "NAME=VALUE", "override a model parameter (an expression of "
     "earlier ones; SUBSYSTEM/name for a subsystem's); everything that depends on it follows"},
    {"--stop-time", NULL, O_STOP, "T", "simulate to T instead of the model's stop time"},
    {"--out", NULL, O_OUT, "DIR", "output directory (default: out)"},
    {"--format", NULL, O_FORMAT, "csv|npy|mat", "write tables as CSV (default), numpy .npy, "
     "MATLAB .mat, or a list (npy,csv); a scope's own format: wins"},
    {"--json", NULL, O_JSON, NULL, "print the summary as one JSON object"},
    {"--stats", NULL, O_STATS, NULL, "print the solver's counters and the number of events"},
    {"--events", NULL, O_EVENTS, NULL, "list every event: time, block, zero-crossing "
     "function, direction"},
    {"--plot", NULL, O_PLOT, NULL, "also draw each table as NAME.png and NAME.svg beside its "
     "CSV (from memory; what is printed does not change)"},
    {"--from", NULL, O_FROM, "T0", "plots: show t from T0 (s; a scope's plot_from wins)"},
    {"--to", NULL, O_TO, "T1", "plots: show t up to T1 (s; a scope's plot_to wins)"},
    {"--freq-unit", NULL, O_FREQ_UNIT, "hz|rad/s", "plots: frequency axes in Hz (default) or "
     "rad/s"},
    {"--marks", NULL, O_MARKS, NULL, "plots: mark the sine sources' and the modes' frequencies "
     "on spectra"},
    {"--bands", NULL, O_BANDS, NULL, "plots: draw each scope signal's steady band (center -+ "
     "amplitude)"},
    {"--report", NULL, O_REPORT, NULL, "also write DIR/report.html: the summary, parameters, "
     "command and every plot, in one file (implies --plot)"},
    {NULL, NULL, 0, NULL, NULL}
};

static const char exit_codes[] =
    "exit status: 0 ok, 1 run failed, 2 bad model or arguments, 130 interrupted (Ctrl-C),\n"
    "143 terminated, 129 hung up\n";

static const bs_command_spec run_spec = {
    "run", "MODEL", "load, check and simulate MODEL; sinks write into DIR and a summary is "
    "printed", run_options, 0, 1, 1, exit_codes};
static const bs_command_spec check_spec = {
    "check", "MODEL", "load and check MODEL and print the block schedule", run_options,
    O_PARAM | O_WITH, 1, 1, "exit status: 0 ok, 2 bad model or arguments\n"};

typedef struct {
    bs_override ov[BS_CLI_MAX_OVERRIDES];
    int n_ov;
    const char *swaps[BS_CLI_MAX_SWAPS];     /* --with                        */
    int n_swaps;
    double stop_time;
    const char *out_dir;
    int json, stats, events, plot, marks, bands, report;
    unsigned formats;          /* --format: BS_TABLE_* bits; 0: CSV          */
    bs_plot_options picture;   /* --from, --to, --freq-unit                  */
} run_args;

static int take_run_option(void *ctx, const bs_option *o, char *value)
{
    run_args *a = ctx;
    switch (o->id) {
    case O_PARAM: return bs_cli_override(value, a->ov, &a->n_ov);
    case O_WITH: return bs_cli_swap(value, a->swaps, &a->n_swaps);
    case O_STOP: return bs_option_number(o, value, &a->stop_time);
    case O_OUT: a->out_dir = value; return 0;
    case O_FORMAT:
        if (!(a->formats = bs_table_formats(value)))
            return bs_cli_usage_error("run: --format %s: not csv, npy, mat or a list of them",
                                      value);
        return 0;
    case O_JSON: a->json = 1; return 0;
    case O_STATS: a->stats = 1; return 0;
    case O_EVENTS: a->events = 1; return 0;
    case O_PLOT: a->plot = 1; return 0;
    case O_FROM: return bs_option_number(o, value, &a->picture.from);
    case O_TO: return bs_option_number(o, value, &a->picture.to);
    case O_MARKS: a->marks = 1; return 0;
    case O_BANDS: a->bands = 1; return 0;
    case O_REPORT: a->report = a->plot = 1; return 0;
    case O_FREQ_UNIT: {
        int unit = bs_cli_freq_unit("run: --freq-unit", value);
        if (unit < 0)
            return 2;
        a->picture.freq_unit = unit ? BS_PLOT_RAD_S : BS_PLOT_HZ;
        return 0;
    }
    default: return 0;
    }
}

/* ---- run: the summary, as text or JSON (run_json.c) ------------------------------ */

static void print_summary(FILE *f, const char *model, const bs_results *r)
{
    double stop_t;
    const char *stopper = bs_results_stopped_by(r, &stop_t);
    fprintf(f, "%s: %s, t = %g", model,
            bs_results_partial(r) ? "PARTIAL (run did not finish)" : "complete",
            bs_results_t_end(r));
    if (stopper)
        fprintf(f, " (stopped by block '%s' at t = %.10g)", stopper, stop_t);
    fputc('\n', f);
    for (int b = 0; b < bs_results_block_count(r); b++) {
        const char *type, *name = bs_results_block(r, b, &type);
        fprintf(f, "\n%s '%s'", type, name);
        for (int i = 0; i < bs_results_block_file_count(r, b); i++)
            fprintf(f, "  -> %s", bs_results_block_file(r, b, i));
        fputc('\n', f);
        int n_signals = bs_results_signal_count(r, b);
        if (n_signals == 0)
            continue;
        /* header: the keys of this block's first signal, in order */
        fprintf(f, "  %-22s", "signal");
        for (int k = 0; k < bs_results_key_count(r, b, 0); k++)
            fprintf(f, " %14s", bs_results_key(r, b, 0, k, NULL));
        fputc('\n', f);
        for (int s = 0; s < n_signals; s++) {
            const char *sig = bs_results_signal(r, b, s);
            fprintf(f, "  %-22s", sig ? sig : "-");
            for (int k = 0; k < bs_results_key_count(r, b, s); k++) {
                double v;
                bs_results_key(r, b, s, k, &v);
                fprintf(f, " %14.7g", v);
            }
            fputc('\n', f);
        }
    }
}

static void print_stats(FILE *f, const bs_solver_stats *st)
{
    fprintf(f, "\nsolver statistics\n"
               "  steps                      %ld\n"
               "  rhs evaluations            %ld\n"
               "  rhs evaluations (Jacobian) %ld\n"
               "  Jacobian evaluations       %ld\n"
               "  linear solver setups       %ld\n"
               "  nonlinear iterations       %ld\n"
               "  error test failures        %ld\n"
               "  convergence failures       %ld\n"
               "  last step size             %g\n"
               "  events                     %ld\n"
               "  root function evaluations  %ld\n"
               "  solver restarts            %ld\n",
            st->steps, st->rhs_evals, st->rhs_evals_jacobian, st->jacobian_evals,
            st->linear_setups, st->nonlinear_iters, st->error_test_fails,
            st->convergence_fails, st->last_step, st->events, st->root_evals, st->restarts);
    if (!st->linear_solver)
        return;
    fprintf(f, "  linear solver              %s\n"
               "  Jacobian nonzeros          %ld\n",
            st->linear_solver, st->jacobian_nonzeros);
    if (strcmp(st->linear_solver, "gmres") == 0)
        fprintf(f, "  Jacobian                   matrix-free\n");
    else if (st->jacobian_colours == 0)
        fprintf(f, "  Jacobian                   exact (the blocks' partials)\n");
    else
        fprintf(f, "  Jacobian                   difference quotients, %d evaluation%s each\n",
                st->jacobian_colours, st->jacobian_colours == 1 ? "" : "s");
}

static void print_events(FILE *f, const bs_results *r)
{
    long n = bs_results_event_count(r);
    fprintf(f, "\nevents (%ld)\n", n);
    if (n)
        fprintf(f, "  %-20s %-22s %8s  %s\n", "t", "block", "function", "direction");
    for (long i = 0; i < n; i++) {
        const bs_event *e = bs_results_event(r, i);
        char fn[16] = "-";
        if (e->function >= 0)
            snprintf(fn, sizeof fn, "%d", e->function + 1);
        fprintf(f, "  %-20.15g %-22s %8s  %s\n", e->t, e->block, fn, bs_cli_event_direction(e));
    }
}

/* ---- run ---------------------------------------------------------------------------- */

static volatile sig_atomic_t stopped_by;   /* the signal that stops the run, or 0 */

static void on_signal(int sig)
{
    stopped_by = sig;
}

static int exit_status(int rc)
{
    switch (rc) {
    case 0: return 0;
    case BS_E_MODEL: return 2;
    case BS_E_INTERRUPTED:
        return stopped_by == SIGTERM ? 143 : stopped_by == SIGHUP ? 129 : 130;
    default: return 1;
    }
}

/* Draw the run's tables, with the marks and bands asked for. */
static int draw(const bs_results *r, const bs_model *m, run_args *a)
{
    double omega[64];
    char labels[64][64];
    int parts[64];
    bs_plot_mark marks[64];
    bs_plot_options o = a->picture;
    if (a->marks) {
        o.n_marks = bs_cli_marks(m, omega, labels, parts, 64);
        for (int i = 0; i < o.n_marks; i++)
            marks[i] = (bs_plot_mark){omega[i], labels[i], parts[i]};
        o.marks = marks;
    }
    return bs_plot_results(r, m, &o, a->bands);
}

static int cmd_run(int argc, char **argv)
{
    run_args a = {.stop_time = NAN, .out_dir = "out", .picture = bs_plot_defaults()};
    char *pos[1];
    int n_pos, rc = bs_options_parse(&run_spec, argc, argv, take_run_option, &a, pos, &n_pos);
    if (rc)
        return rc == 1 ? 0 : rc;
    const char *model = pos[0];
    /* from here on Ctrl-C, SIGTERM or SIGHUP stop the run at its next
       output time, keeping what it has (marked partial); one during
       loading stops it before the first step */
    struct sigaction sa = {0};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    bs_model *m = bs_cli_load_with(model, a.swaps, a.n_swaps, a.ov, a.n_ov);
    if (!m)
        return 2;
    bs_run_options opt = bs_run_defaults();
    opt.stop_time = a.stop_time;
    opt.out_dir = a.out_dir;
    opt.stop_flag = &stopped_by;
    opt.progress = isatty(STDERR_FILENO) ? stderr : NULL;
    opt.formats = a.formats;
    bs_results *r = NULL;
    bs_error err;
    rc = bs_model_run(m, &opt, &r, &err);
    if (rc)
        bs_cli_error(&err, stderr);
    if (r && !a.json)
        for (int i = 0; i < bs_results_warning_count(r); i++) {
            fprintf(stderr, "warning: ");
            bs_error_print(bs_results_warning(r, i), stderr);
        }
    if (r) {
        if (a.json) {
            bs_json j = bs_json_start(stdout);
            bs_json_object(&j, NULL);
            bs_cli_run_json(&j, model, m, r, rc, &err);
            bs_json_finish(&j);
        } else {
            if (rc != BS_E_MODEL) /* a model error at init: nothing ran */
                print_summary(stdout, model, r);
            if (a.stats)
                print_stats(stdout, bs_results_stats(r));
            if (a.events)
                print_events(stdout, r);
        }
    }
    if ((a.marks || a.bands || !isnan(a.picture.from) || !isnan(a.picture.to)) && !a.plot)
        fprintf(stderr, "warning: --from, --to, --marks and --bands shape the pictures of "
                        "--plot: without it they do nothing\n");
    if (r && a.plot && draw(r, m, &a) && rc == 0)
        rc = BS_E_IO;                 /* the run was fine, a picture was not */
    if (r && a.report && rc != BS_E_MODEL) {
        char path[4096];
        snprintf(path, sizeof path, "%s/report.html", a.out_dir);
        if (bs_report_write(path, model, m, r, argc, argv) != 0 && rc == 0)
            rc = BS_E_IO;
        else if (!a.json)
            fprintf(stderr, "report: %s\n", path);
    }
    bs_results_free(r);
    bs_model_free(m);
    return exit_status(rc);
}

/* ---- check -------------------------------------------------------------------------- */

static int cmd_check(int argc, char **argv)
{
    run_args a = {.stop_time = NAN};
    char *pos[1];
    int n_pos, rc = bs_options_parse(&check_spec, argc, argv, take_run_option, &a, pos, &n_pos);
    if (rc)
        return rc == 1 ? 0 : rc;
    bs_model *m = bs_cli_load_with(pos[0], a.swaps, a.n_swaps, a.ov, a.n_ov);
    if (!m)
        return 2;
    printf("%s: ok\n", pos[0]);
    bs_model_print_schedule(m, stdout);
    int n = bs_model_parameter_count(m);
    if (n)
        printf("\n%d parameters\n", n);
    for (int i = 0; i < n; i++) {
        double v, lo, hi;
        const char *unit, *doc;
        bs_model_parameter_info(m, i, &v, &lo, &hi, &unit, &doc);
        printf("  %-16s %-14.10g", bs_model_parameter_name(m, i), v);
        if (unit)
            printf(" %-10s", unit);
        if (!isnan(lo) || !isnan(hi))
            printf("  range [%g, %g]", lo, hi);
        if (doc)
            printf("  %s", doc);
        putchar('\n');
    }
    bs_model_free(m);
    return 0;
}

/* ---- blocks ------------------------------------------------------------------------- */

static const bs_option no_options[] = {{NULL, NULL, 0, NULL, NULL}};
static const bs_command_spec blocks_spec = {
    "blocks", "[TYPE]", "list the block types, or describe one (its parameters, from the "
    "schema the loader checks)", no_options, 0, 0, 1, NULL};

static int no_option(void *ctx, const bs_option *o, char *value)
{
    return 0;
}

static const char *kind_name(bs_param_kind k)
{
    static const char *const names[] = {"number", "vector", "matrix", "polynomial", "text",
                                        "texts", "poly in z"};
    return names[k];
}

/* The diagram's own types: flattened away when a model is read, so not
   in the registry (engine/diagram/subsystem.c). */
static const struct {
    const char *name, *summary, *keys;
} structural[] = {
    {"subsystem", "a diagram used as one block: from a file, or written under it",
     "  file             text       the sub-diagram's model file (relative to this one)\n"
     "  parameters       mapping    values for its parameters, expressions in this scope\n"
     "  blocks           mapping    or: its blocks, inline (it sees this scope's parameters)\n"
     "  connections      list       and its wires\n"},
    {"inport", "an input port of a sub-diagram: wired as SUBSYSTEM.NAME or SUBSYSTEM.N",
     "  port             number     its number (default: the order of the inports)\n"},
    {"outport", "an output port of a sub-diagram: wired as SUBSYSTEM.NAME or SUBSYSTEM.N",
     "  port             number     its number (default: the order of the outports)\n"},
};

static int cmd_blocks(int argc, char **argv)
{
    char *pos[1];
    int n_pos, rc = bs_options_parse(&blocks_spec, argc, argv, no_option, NULL, pos, &n_pos);
    if (rc)
        return rc == 1 ? 0 : rc;
    size_t n_structural = sizeof structural / sizeof structural[0];
    if (n_pos == 0) {
        for (int i = 0; bs_block_types[i]; i++)
            printf("  %-26s %s\n", bs_block_types[i]->name, bs_block_types[i]->summary);
        printf("\ndiagram structure (see README, \"Subsystems\"):\n");
        for (size_t i = 0; i < n_structural; i++)
            printf("  %-26s %s\n", structural[i].name, structural[i].summary);
        return 0;
    }
    for (size_t i = 0; i < n_structural; i++)
        if (strcmp(pos[0], structural[i].name) == 0) {
            printf("%s: %s\n\nkeys:\n%s", pos[0], structural[i].summary, structural[i].keys);
            return 0;
        }
    const bs_block_type *t = bs_find_block_type(pos[0]);
    if (!t) {
        const char *names[256];
        size_t n = 0;
        for (; bs_block_types[n] && n < 256; n++)
            names[n] = bs_block_types[n]->name;
        const char *near = bs_block_type_alias(pos[0]);
        if (!near)
            near = bs_suggest(pos[0], names, n);
        return bs_cli_usage_error("blocks: unknown block type '%s'%s%s%s", pos[0],
                                  near ? " (did you mean '" : "", near ? near : "",
                                  near ? "'?)" : " (blocksim blocks lists them)");
    }
    printf("%s: %s\n\nparameters:\n", t->name, t->summary);
    for (const bs_param_spec *p = t->params; p && p->name; p++) {
        printf("  %-16s %-10s %-14s %s\n", p->name, kind_name(p->kind),
               p->required ? "(required)" : p->fallback ? p->fallback : "(optional)", p->doc);
        if (p->choices)
            printf("  %-16s %-10s %-14s one of: %s\n", "", "", "", p->choices);
    }
    if (!t->params || !t->params[0].name)
        printf("  (none)\n");
    return 0;
}
