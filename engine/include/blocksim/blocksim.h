/*
 * blocksim.h -- the public API.
 *
 * The data path runs one way, and so does this header:
 *
 *   YAML file --bs_diagram_load--> diagram     plain data: blocks, parameters
 *   (or C calls: bs_diagram_new...)            as expression text, wires, marks
 *   diagram --bs_model_build--> model          immutable: resolved parameters,
 *                                              ports, widths, schedule
 *   model --bs_model_run / bs_sim--> results   a run owns everything that
 *                                              changes; results stay in memory
 *   results --> tables, values, CSV files      what the sinks recorded
 *
 *   bs_error err;
 *   bs_model *m = bs_model_load("model.yaml", NULL, 0, &err);  -- load + build
 *   if (!m) { bs_error_print(&err, stderr); exit(2); }
 *   bs_run_options opt = bs_run_defaults();
 *   opt.out_dir = NULL;                       -- keep results in memory only
 *   bs_results *r = NULL;
 *   int rc = bs_model_run(m, &opt, &r, &err); -- 0, or BS_E_* < 0
 *   const bs_table *t = bs_results_find_table(r, "scope");
 *   ... bs_table_data(t) ...
 *   bs_results_free(r); bs_model_free(m);
 *
 * All types are opaque; every _new/_load/_build has a _free, and _free(NULL)
 * is safe.  A model is never changed by a run, so one model may run on
 * several threads at once (each run is its own bs_sim); a diagram is
 * shared, read-only, by the models built from it.
 */
#ifndef BLOCKSIM_H
#define BLOCKSIM_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "blocksim/version.h"

typedef struct bs_diagram bs_diagram;
typedef struct bs_model bs_model;
typedef struct bs_sim bs_sim;
typedef struct bs_results bs_results;
typedef struct bs_table bs_table;

/* ---- Expressions and names, for tools --------------------------------------- */

/* Evaluate an expression (the language of model parameters) over the
   given named values.  0 with *value, or BS_E_MODEL with *err (its column
   is the 1-based character at fault). */
BS_API int bs_expression_eval(const char *text, const char *const *names, const double *values,
                              int n, double *value, bs_error *err);
/* v as the shortest text that strtod reads back to the same double (the
   CSV files' numbers): 1.5e-07, 3.14, 123456, -0, inf, nan.  buf must have
   BS_FORMAT_DOUBLE_MAX bytes (all may be written); returns the length. */
#define BS_FORMAT_DOUBLE_MAX 32
BS_API size_t bs_format_double(double v, char *buf);
/* The candidate closest to word, if it is close enough to be a plausible
   typo ("did you mean ...?"), else NULL. */
BS_API const char *bs_suggest(const char *word, const char *const *candidates, size_t n);

/* ---- Diagram: the model file as plain data -------------------------------- */

/* Read a model file: its YAML parsed (streaming), its sections checked for
   shape.  Nothing is resolved yet: block types, parameters, expressions
   and wires are the model's to check.  NULL with *err on failure. */
BS_API bs_diagram *bs_diagram_load(const char *path, bs_error *err);
/* The same from text in memory (length bytes; `name` stands for the file
   in messages). */
BS_API bs_diagram *bs_diagram_parse(const char *name, const char *text, size_t length,
                                    bs_error *err);
/* bs_diagram_load, then the edits of each swap file in `swaps` (in order:
   blocks replaced, set, removed or added, wires added or cut, parameters
   and simulation settings set -- the format is in README.md).  Subsystems
   (`type: subsystem`) are flattened by either: the diagram holds their
   blocks under full names ("car/front_spring"), each evaluated in its
   subsystem's scope. */
BS_API bs_diagram *bs_diagram_load_with(const char *path, const char *const *swaps,
                                        int n_swaps, bs_error *err);
/* An empty diagram to fill by the calls below; `name` stands for the file
   in messages.  Values are YAML texts, exactly as in a file: "k/m",
   "[1, 2]", "[[0, 1], [-k, -c]]", "\"+-\"".  Each returns 0 or BS_E_*. */
BS_API bs_diagram *bs_diagram_new(const char *name);
BS_API int bs_diagram_add_parameter(bs_diagram *d, const char *name, const char *expression,
                                    bs_error *err);
BS_API int bs_diagram_set_simulation(bs_diagram *d, const char *key, const char *value,
                                     bs_error *err);
BS_API int bs_diagram_add_block(bs_diagram *d, const char *name, const char *type,
                                bs_error *err);
BS_API int bs_diagram_set_block_parameter(bs_diagram *d, const char *block, const char *key,
                                          const char *value, bs_error *err);
/* from: "block" or "block.port"; to: likewise, an input. */
BS_API int bs_diagram_connect(bs_diagram *d, const char *from, const char *to, bs_error *err);
/* Drops the caller's hold; models built from it keep it alive. */
BS_API void bs_diagram_free(bs_diagram *d);

BS_API const char *bs_diagram_path(const bs_diagram *d);
BS_API const char *bs_diagram_title(const bs_diagram *d);          /* NULL: none */
BS_API int bs_diagram_block_count(const bs_diagram *d);
BS_API const char *bs_diagram_block_name(const bs_diagram *d, int i);     /* file order */
BS_API const char *bs_diagram_block_type(const bs_diagram *d, int i);     /* as written */
BS_API int bs_diagram_parameter_count(const bs_diagram *d);
BS_API const char *bs_diagram_parameter_name(const bs_diagram *d, int i); /* file order */
/* Parameter i's expression as written ("2*pi*V/lambda"; the `value:` of
   the {value, min, max, ...} form), or NULL when it is not a text or
   there is no parameter i.  A tool tells a parameter set by a number
   from one derived from others by evaluating it over no names. */
BS_API const char *bs_diagram_parameter_expression(const bs_diagram *d, int i);
/* 1 if block i's mapping gives `key` (not defaulted). */
BS_API int bs_diagram_block_has(const bs_diagram *d, int i, const char *key);
/* The wires, one per destination, between blocks: each end "block" or
   "block.port" as written (with full names inside subsystems).  via_in
   and via_out (either may be NULL) get the full names of the outermost
   subsystem inport and outport the wire was drawn through ("car/road"),
   or NULL. */
BS_API int bs_diagram_wire_count(const bs_diagram *d);
BS_API void bs_diagram_wire(const bs_diagram *d, int i, const char **from, const char **to,
                            const char **via_in, const char **via_out);
/* Subsystem instances, parents before children: the full name
   ("car/front"), and *file its diagram's file (NULL: inline). */
BS_API int bs_diagram_subsystem_count(const bs_diagram *d);
BS_API const char *bs_diagram_subsystem(const bs_diagram *d, int i, const char **file);
/* Their ports: the full name ("car/front_road"), *subsystem the instance
   (its index above), *output 0 for an inport, *number from 1. */
BS_API int bs_diagram_port_count(const bs_diagram *d);
BS_API const char *bs_diagram_port(const bs_diagram *d, int i, int *subsystem, int *output,
                                   int *number);

/* The keys of a model's `simulation:` section, as data (NULL-terminated):
   what the loader accepts, and what `blocksim schema` describes. */
typedef struct {
    const char *name;          /* the key                                     */
    int text;                  /* 0: a number (an expression); 1: a text      */
    const char *fallback;      /* its default as written, NULL: computed      */
    const char *choices;       /* a text's values, "bdf|adams"; NULL: any     */
    const char *doc;           /* one line                                    */
} bs_setting_spec;
BS_API extern const bs_setting_spec bs_simulation_settings[];

/* ---- Model: resolved, checked, immutable ------------------------------------ */

/* A parameter override: name = value, value an expression of the
   parameters above it in the model; everything that depends on the name
   follows. */
typedef struct {
    const char *name;
    const char *value;
} bs_override;

/* Build a model from a diagram: evaluate the parameters (with the
   overrides) and every block's values, declare ports, bind wires, infer
   widths, schedule.  The model holds the diagram (and its own copies of
   the overrides).  NULL with *err (file:line:column: message) on failure. */
BS_API bs_model *bs_model_build(const bs_diagram *d, const bs_override *overrides,
                                int n_overrides, bs_error *err);
/* bs_diagram_load + bs_model_build. */
BS_API bs_model *bs_model_load(const char *path, const bs_override *overrides,
                               int n_overrides, bs_error *err);
/* bs_diagram_load_with + bs_model_build. */
BS_API bs_model *bs_model_load_with(const char *path, const char *const *swaps, int n_swaps,
                                    const bs_override *overrides, int n_overrides,
                                    bs_error *err);
/* The same diagram with more overrides (on top of base's own): the kept
   expressions are evaluated again, nothing is read from the file.  When
   the ports and widths come out as base's, the new model shares base's
   schedule instead of computing it (bs_model_same_structure says which).
   The new model is independent of base: either may be freed first. */
BS_API bs_model *bs_model_with_overrides(const bs_model *base, const bs_override *overrides,
                                         int n_overrides, bs_error *err);
/* For tools that show a diagram (blocksim graph): bs_model_build, except
   that an input left unconnected (read as a scalar) and an algebraic loop
   are not errors but warnings (bs_model_warning), so that the diagram
   still has its ports, widths and values.  Such a model cannot run or be
   linearized: bs_sim_new and bs_model_linearize refuse it. */
BS_API bs_model *bs_model_inspect(const bs_diagram *d, const bs_override *overrides,
                                  int n_overrides, bs_error *err);
/* The algebraic loop an inspected model has: its blocks in the signal's
   direction (block indices, file order); count 0 when none. */
BS_API int bs_model_loop_count(const bs_model *m);
BS_API int bs_model_loop_block(const bs_model *m, int i);

/* 1 when a and b have the same blocks, ports, widths and states. */
BS_API int bs_model_same_structure(const bs_model *a, const bs_model *b);
BS_API void bs_model_free(bs_model *m);

BS_API const bs_diagram *bs_model_diagram(const bs_model *m);
BS_API const char *bs_model_path(const bs_model *m);
/* The simulation's start and stop time, as the model sets them. */
BS_API void bs_model_time_span(const bs_model *m, double *start, double *stop);

/* Warnings found while building (a block connected to nothing...). */
BS_API int bs_model_warning_count(const bs_model *m);
BS_API const bs_error *bs_model_warning(const bs_model *m, int i);

/* The schedule, for `blocksim check`: one line per block in order. */
BS_API void bs_model_print_schedule(const bs_model *m, FILE *f);
BS_API int bs_model_state_count(const bs_model *m);

/* The model's blocks and parameters, for tools that check their arguments
   before a run.  Strings are owned by the model. */
BS_API int bs_model_block_count(const bs_model *m);
BS_API const char *bs_model_block_name(const bs_model *m, int i);  /* file order */
/* The file-order index of the block named `name` (a hash lookup), or -1. */
BS_API int bs_model_block_index(const bs_model *m, const char *name);
/* The type name of the block named `block`, or NULL if there is none. */
BS_API const char *bs_model_block_type(const bs_model *m, const char *block);
/* The label of the k-th signal (0-based) that `block` reports results
   for -- the signal name under which a run's bs_results hold them, e.g.
   "x", "k[2]", "pos [mm]" -- into buf.  Returns 0, or -1 when k is past
   the last, there is no such block or it reports no signals.  Needs no
   run. */
BS_API int bs_model_signal_label(const bs_model *m, const char *block, int k, char *buf,
                                 size_t size);
/* A block's resolved values: the numbers of parameter `key` (row-major;
   *rows x *cols, either may be NULL), or its text; NULL when the block or
   the parameter does not exist, or is of the other kind.  A polynomial
   is one row, highest power first. */
BS_API const double *bs_model_block_numbers(const bs_model *m, const char *block,
                                            const char *key, int *rows, int *cols);
BS_API const char *bs_model_block_text(const bs_model *m, const char *block, const char *key);
/* Block i's ports (output: 1 for outputs, 0 for inputs): their count, a
   port's name into buf ("in2" when it has none of its own), its width;
   an input's driver: the driving block (-1: not connected, in an
   inspected model) and *port its output. */
BS_API int bs_model_block_port_count(const bs_model *m, int block, int output);
BS_API const char *bs_model_block_port_name(const bs_model *m, int block, int output,
                                            int port, char *buf, size_t size);
BS_API int bs_model_block_port_width(const bs_model *m, int block, int output, int port);
BS_API int bs_model_block_driver(const bs_model *m, int block, int port, int *driver_port);
/* Diagram wire i (bs_diagram_wire) as the model bound it: 0 and the
   blocks and ports of its ends, or -1 when it names no such port. */
BS_API int bs_model_wire(const bs_model *m, int wire, int *from_block, int *from_port,
                         int *to_block, int *to_port);
BS_API int bs_model_parameter_count(const bs_model *m);
BS_API const char *bs_model_parameter_name(const bs_model *m, int i); /* file order */
/* Evaluate an expression of the model's parameters ("m*J"). */
BS_API int bs_model_eval(const bs_model *m, const char *text, double *value, bs_error *err);
/* The value of parameter `name` (after overrides): 0, or -1 if none. */
BS_API int bs_model_parameter(const bs_model *m, const char *name, double *value);
/* Parameter i (file order): its value, and what it declares in the form
   {value: 3000, min: 500, max: 8000, unit: "N s/m", doc: "..."} -- the
   range (NAN where open; both NAN for a plain `c1: 3000`), unit and doc
   (NULL when not given).  Any pointer may be NULL.  0, or -1 if no such. */
BS_API int bs_model_parameter_info(const bs_model *m, int i, double *value, double *min,
                                   double *max, const char **unit, const char **doc);

/* The diagram's independent parts: the connected components of its block
   graph (blocks joined by a wire are in one part), in the order of their
   first block.  Each is named by its blocks' common prefix up to a '_'
   or '/' ("fig3" for fig3_x, fig3_xdot...; "car" for car/...), else by
   the one subsystem among its blocks, else "partN"; names are unique.
   *parts is the caller's (bs_parts_free). */
typedef struct bs_parts bs_parts;
BS_API int bs_model_parts(const bs_model *m, bs_parts **parts, bs_error *err);
BS_API void bs_parts_free(bs_parts *p);
BS_API int bs_parts_count(const bs_parts *p);
BS_API const char *bs_parts_name(const bs_parts *p, int i);
BS_API int bs_parts_of_block(const bs_parts *p, int block);   /* block: file order */
BS_API int bs_parts_find(const bs_parts *p, const char *name); /* -1: none */

/* ---- Running ------------------------------------------------------------------ */

typedef struct {
    double stop_time;            /* NAN: as in the model                      */
    const char *out_dir;         /* where the sinks' files go (created if
                                    missing); NULL: write no file, keep the
                                    results in memory only                  */
    volatile sig_atomic_t *stop_flag; /* set asynchronously (a signal, another
                                    thread): the run stops cleanly at its
                                    next output time, BS_E_INTERRUPTED     */
    FILE *progress;              /* NULL: none; else a terminal to draw on     */
    double memory_limit;         /* bytes; 0: the model's simulation.memory_limit,
                                    else the smaller of the two             */
    double time_limit;           /* wall-clock seconds; 0: none.  Past it the
                                    run stops at its next output time,
                                    BS_E_INTERRUPTED, results partial       */
    unsigned formats;            /* BS_TABLE_* bits: how tables are written
                                    where their block did not choose (a
                                    scope's `format`); 0: CSV              */
} bs_run_options;

/* Table file formats (bits): CSV, numpy's .npy, MATLAB's .mat.  A table
   whose file is NAME.csv is written as NAME.csv, NAME.npy, NAME.mat. */
#define BS_TABLE_CSV 1u
#define BS_TABLE_NPY 2u
#define BS_TABLE_MAT 4u
/* "csv", "npy", "mat", or a comma-separated list of them -> bits; 0 when
   a name is none of those. */
BS_API unsigned bs_table_formats(const char *names);

BS_API bs_run_options bs_run_defaults(void);  /* out_dir "out", no stop flag */

/* Create a directory and its parents, as a run does for out_dir (so a
   tool can fail early on one it cannot make).  0, or -1 with errno set. */
BS_API int bs_mkdir_p(const char *path);

/* A run of a model: the signals, states, block data, file claims and
   results of one simulation.  bs_sim_run may be called again for a fresh
   run of the same model. */
BS_API bs_sim *bs_sim_new(const bs_model *m, bs_error *err);
/* *results receives what the sinks reported, also on failure (then
   partial; NULL only when out of memory).  Returns 0, BS_E_SOLVER,
   BS_E_INTERRUPTED, BS_E_IO, BS_E_MODEL (a block refused to start). */
BS_API int bs_sim_run(bs_sim *s, const bs_run_options *opt, bs_results **results,
                      bs_error *err);
BS_API void bs_sim_free(bs_sim *s);
/* bs_sim_new + bs_sim_run + bs_sim_free. */
BS_API int bs_model_run(const bs_model *m, const bs_run_options *opt, bs_results **results,
                        bs_error *err);

/* ---- Results ------------------------------------------------------------------ */

/* The solver's counters, over the whole run (summed over its restarts),
   and the run's events. */
typedef struct {
    long steps, rhs_evals, rhs_evals_jacobian, jacobian_evals,
         linear_setups, error_test_fails, nonlinear_iters, convergence_fails;
    double last_step, t_reached;
    const char *linear_solver;   /* Newton's: "dense", "band", "klu", "gmres";
                                    NULL: none (Adams, or no states)        */
    long jacobian_nonzeros;      /* structural nonzeros of df/dx (dense: n^2) */
    int jacobian_colours;        /* diagram evaluations per Jacobian: 0 when
                                    the blocks gave every partial exactly,
                                    the column colours of the difference
                                    quotients, n for dense                 */
    long events;               /* zero crossings and time events handled     */
    long root_evals;           /* evaluations of the zero-crossing functions  */
    long restarts;             /* times the integrator was restarted          */
} bs_solver_stats;

BS_API int bs_results_partial(const bs_results *r);            /* 1 if not complete */
BS_API double bs_results_t_end(const bs_results *r);
BS_API const bs_solver_stats *bs_results_stats(const bs_results *r);
/* The block that ended the run early (a `stop`), and when (into *t if
   not NULL); NULL when the run went to its stop time or failed. */
BS_API const char *bs_results_stopped_by(const bs_results *r, double *t);

/* Events, in the order they were handled: every zero crossing located
   (one entry per function that crossed) and every time event. */
typedef struct {
    double t;                  /* when                                        */
    const char *block;         /* whose (owned by the results)                */
    int function;              /* which of its zero-crossing functions (0-based);
                                  -1: a time event (a step's switching time) */
    int direction;             /* +1 rose through zero, -1 fell; 0: time event */
} bs_event;
BS_API long bs_results_event_count(const bs_results *r);
BS_API const bs_event *bs_results_event(const bs_results *r, long i);

/* Values the blocks reported, grouped: blocks in the order they first
   reported, each block's signals likewise, each signal's keys in order.
   A block-wide value has signal NULL (listed first, as a group of its own). */
BS_API int bs_results_block_count(const bs_results *r);
BS_API const char *bs_results_block(const bs_results *r, int b, const char **type);
BS_API int bs_results_signal_count(const bs_results *r, int b);    /* groups of block b */
BS_API const char *bs_results_signal(const bs_results *r, int b, int s); /* NULL: block-wide */
BS_API int bs_results_key_count(const bs_results *r, int b, int s);
BS_API const char *bs_results_key(const bs_results *r, int b, int s, int k, double *value);
/* Look one up: returns 0 and *value, or -1 */
BS_API int bs_results_get(const bs_results *r, const char *block, const char *signal,
                          const char *key, double *value);

/* Files written, in order; *block (if not NULL) gets the block that wrote it. */
BS_API int bs_results_file_count(const bs_results *r);
BS_API const char *bs_results_file(const bs_results *r, int i, const char **block);
/* The files of the block that reported as group b (bs_results_block),
   in the order they were written: k from 0 to the count - 1. */
BS_API int bs_results_block_file_count(const bs_results *r, int b);
BS_API const char *bs_results_block_file(const bs_results *r, int b, int k);

/* Warnings of the run (a block's), after the model's own. */
BS_API int bs_results_warning_count(const bs_results *r);
BS_API const bs_error *bs_results_warning(const bs_results *r, int i);

/* Tables: what a sink recorded (a scope's samples against t, a PSD's
   densities against frequency), in memory.  Column 0 is the x column
   ("t", "f_hz"); the data is rows x columns, row-major. */
BS_API int bs_results_table_count(const bs_results *r);
BS_API const bs_table *bs_results_table(const bs_results *r, int i);
BS_API const bs_table *bs_results_find_table(const bs_results *r, const char *block);
BS_API const char *bs_table_block(const bs_table *t);     /* the block that recorded it */
BS_API const char *bs_table_type(const bs_table *t);      /* its type ("scope")         */
BS_API const char *bs_table_file(const bs_table *t);      /* "NAME.csv" it is written as */
BS_API int bs_table_columns(const bs_table *t);
BS_API long bs_table_rows(const bs_table *t);
BS_API const char *bs_table_label(const bs_table *t, int col);  /* "t", "x [mm]"        */
BS_API const char *bs_table_unit(const bs_table *t, int col);   /* "s", "mm"; "": none  */
BS_API int bs_table_column(const bs_table *t, const char *label); /* index, or -1       */
BS_API const double *bs_table_data(const bs_table *t);
/* Write t as CSV: a header of labels, then one line per row, every number
   in the shortest form that reads back to the same double. */
BS_API int bs_table_write_csv(const bs_table *t, FILE *f);
/* Write t as .npy: a structured array of one float64 field per column,
   named by its label (numpy.load(path)["t"]). */
BS_API int bs_table_write_npy(const bs_table *t, FILE *f);
/* Write t as a MATLAB level-5 .mat file at path: the matrix `data` and one
   column vector per column, named by its label as a MATLAB name ("x [mm]"
   -> x_mm).  Loads libmatio when first called.  0, or -1 with why. */
BS_API int bs_table_write_mat(const bs_table *t, const char *path, char *why, size_t size);
BS_API void bs_results_free(bs_results *r);

/* ---- Linear analysis (analysis/) ----------------------------------------------- */
/* The diagram as a linear system around an operating point:
     dx/dt = A x + B u,   y = C x + D u
   x: every continuous state (or those bs_linear_keep_states keeps), u: the
   outputs of chosen source blocks, y: chosen signals.  States are named
   after their block, with [k] (1-based) for a block with several; inputs
   and outputs likewise ("block", "block.port", "[k]" for wide ports). */
typedef struct bs_linear bs_linear;

/* inputs: source blocks (no input ports), each "name" or "name*s^k"
   ("name*s" is k = 1): the same input U enters that source as s^k U,
   which tf/freqresp apply (A..D do not).  Every other source keeps its
   value at t0.  outputs: "block" (all its output ports) or "block.port"
   (name or 1-based number).  x_op: the operating point, one value per
   state, or NULL for the initial state at t0.  A linear diagram (every
   block type flagged linear) is differenced with unit steps, exact up to
   rounding; otherwise with scaled central differences.  Returns 0 with
   *result (free with bs_linear_free), or BS_E_MODEL with *err naming the
   bad input or output. */
BS_API int bs_model_linearize(const bs_model *m, const char *const *inputs, int n_inputs,
                              const char *const *outputs, int n_outputs, const double *x_op,
                              bs_linear **result, bs_error *err);
BS_API void bs_linear_free(bs_linear *l);

BS_API int bs_linear_state_count(const bs_linear *l);
BS_API int bs_linear_input_count(const bs_linear *l);
BS_API int bs_linear_output_count(const bs_linear *l);
BS_API const char *bs_linear_state_name(const bs_linear *l, int i);
BS_API const char *bs_linear_input_name(const bs_linear *l, int i);
BS_API int bs_linear_input_power(const bs_linear *l, int i);      /* k of its s^k */
BS_API const char *bs_linear_output_name(const bs_linear *l, int i);
BS_API int bs_linear_state_index(const bs_linear *l, const char *name);  /* -1: none */
/* 'A' (n x n), 'B' (n x nu), 'C' (ny x n) or 'D' (ny x nu), row-major */
BS_API const double *bs_linear_matrix(const bs_linear *l, char which);
BS_API const double *bs_linear_operating_point(const bs_linear *l);  /* x, n values */
/* NULL for a linear diagram, else the name of its first nonlinear block */
BS_API const char *bs_linear_nonlinear_block(const bs_linear *l);

/* Keep only the states of these blocks, in this order.  BS_E_MODEL if a
   kept derivative or a chosen output depends on a dropped state: the
   kept part would not be a system of its own. */
BS_API int bs_linear_keep_states(bs_linear *l, const char *const *blocks, int n,
                                 bs_error *err);
/* Drop the states that the inputs cannot reach or the outputs cannot see
   (structurally): the transfer functions do not change. */
BS_API int bs_linear_reduce(bs_linear *l, bs_error *err);

/* Modes: the eigenvalues of A, a conjugate pair listed once (Im > 0),
   sorted by undamped natural frequency. */
typedef struct {
    double re, im;             /* the root lambda                            */
    double wn;                 /* undamped natural frequency |lambda|, rad/s */
    double zeta;               /* damping ratio -Re lambda / |lambda| (NAN at 0) */
    double wd;                 /* damped natural frequency |Im lambda|, rad/s */
    int pair;                  /* 1: lambda and its conjugate; 0: a real root */
    int repeated;              /* another mode has this root: shape not unique */
} bs_mode;

typedef struct bs_modes bs_modes;
BS_API int bs_linear_modes(const bs_linear *l, bs_modes **modes, bs_error *err);
BS_API void bs_modes_free(bs_modes *md);
BS_API int bs_modes_count(const bs_modes *md);
BS_API const bs_mode *bs_modes_get(const bs_modes *md, int i);
/* Component `state` of mode i's eigenvector divided by its component at
   `reference` (reference < 0: as LAPACK scales it).  -1 (and NANs) when
   the reference component is zero. */
BS_API int bs_modes_shape(const bs_modes *md, int i, int state, int reference, double *re,
                          double *im);
/* Split the state x (n values) into the modes' contributions: share and
   envelope are count x n; share[i][s] is mode i's part of x[s] (they add
   up to x), envelope[i][s] the amplitude of that part's oscillation at
   t0 (|share| for a real root).  BS_E_MODEL if A is defective. */
BS_API int bs_modes_decompose(const bs_modes *md, const double *x, double *share,
                              double *envelope, bs_error *err);

/* The transfer function from U (every input: G = sum s^k G_i) to output
   `output`, over the states the inputs reach and the output sees: num
   (*n_num coefficients) over den (monic, *n_den = degree + 1), highest
   power first, malloc'd (caller frees both).  used: NULL, or one flag per
   state, set for the states kept. */
BS_API int bs_linear_tf(const bs_linear *l, int output, double **num, int *n_num,
                        double **den, int *n_den, int *used, bs_error *err);
/* H(j omega): h[2*(o*nu + i)] + j h[2*(o*nu + i) + 1] is input i's part
   (j omega)^k_i (C (j omega I - A)^-1 B + D)_(o,i); G_o is the sum over i. */
BS_API int bs_linear_freqresp(const bs_linear *l, double omega, double *h, bs_error *err);

/* A sinusoidal source: y = amplitude sin(omega t + phase) (+ bias). */
typedef struct {
    const char *block;         /* its name (owned by the model)              */
    double omega;              /* angular frequency, rad/s                   */
    double amplitude;          /* peak deviation                             */
    double phase;              /* at t = 0, rad                              */
} bs_phasor;
/* The model's blocks that describe themselves as sinusoids (the phasor
   slot), in file order; *list is malloc'd (caller frees), NULL if none. */
BS_API int bs_model_phasors(const bs_model *m, bs_phasor **list, int *n, bs_error *err);
/* Steady sinusoidal response of l's outputs when input i is drive[i]
   (all at one frequency, else BS_E_MODEL; a nonlinear diagram is
   BS_E_MODEL too): y_o = amplitude[o] sin(omega t + phase[o]). */
BS_API int bs_linear_steady(const bs_linear *l, const bs_phasor *drive, double *omega,
                            double *amplitude, double *phase, bs_error *err);

#endif
