/*
 * block.h -- what a block author sees.
 *
 * A block type is one const bs_block_type: its name, a one-line summary, a
 * parameter schema (data, validated centrally by the engine), and one
 * function per phase of a run.  The engine never names a block type; it
 * calls these slots through the registry table in blocks/registry.c.
 *
 * Phases, in order:
 *   setup    once, after parameters are resolved: declare input and output
 *            ports (count, names, direct feedthrough).  Port counts may
 *            depend on parameters (a sum's signs), never on widths.
 *   widths   repeatedly, while the engine propagates signal widths through
 *            the diagram: read the input widths known so far (0 = not yet
 *            known) and set the output widths you can.  On the final call
 *            (bs_setup_is_final) every input width is known: check them,
 *            report mismatches and declare the number of continuous states.
 *            Before the final call, never report an error -- just set
 *            what you can.
 *   init     once before the run: allocate private data (c->data), write
 *            the initial continuous state into c->x.
 *   output   at every right-hand-side evaluation and at every major time:
 *            compute c->y from c->t, c->u and c->x.  No allocation, no
 *            string work, no I/O.
 *   derivatives   after all outputs: write dx/dt into c->dx.
 *   next_event / event   for sources with discontinuities (a step): the
 *            engine stops the solver exactly at each event time, calls
 *            event() there, and restarts the integrator.
 *   zero_crossings / crossing / set_mode   for blocks with a kink or a
 *            switch in them (a saturation, a relay, a reset): see "Zero
 *            crossings and modes" below.
 *   update   for discrete blocks, at their sample hits after outputs:
 *            see "Sample times and discrete states" below.
 *   accepted_step   after every step the solver accepts (and again after
 *            each event), with the outputs at (t, x) computed: a block
 *            that keeps a history of its input (a delay) records it here.
 *   sample   at the block's sample hits (the output grid, or its own
 *            period), after outputs are computed: sinks record here.
 *   finish   once after the run, also after a failed or interrupted one:
 *            report results (tables recorded into the run's results are
 *            written to files by the engine, when the run writes files).
 *   release  free what c->data holds.  Called whenever init was called,
 *            also when it failed: it must cope with what init had set up
 *            (c->data NULL or partly filled).
 *            When the slot is NULL the engine calls free(c->data), which
 *            is all a block with one malloc'd record needs.
 * Any slot may be NULL when the block has nothing to do in that phase.
 * Outside the phases, signal_label names the signals a block reports
 * results for, so that a tool can check a signal name before any run.
 *
 * Error convention: functions return 0 on success or -1 after calling
 * bs_setup_error / bs_block_error, which record file:line:column and a message.
 */
#ifndef BS_BLOCK_H
#define BS_BLOCK_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "library.h"

/* ---- Parameters -------------------------------------------------------- */

typedef enum {
    BS_P_NUMBER,  /* one real number: a YAML number or an expression        */
    BS_P_VECTOR,  /* list of numbers (each an expression); a number is [n]  */
    BS_P_MATRIX,  /* list of rows; a number is 1x1, a flat list one row     */
    BS_P_POLY,    /* polynomial: coefficient list, highest power first, or
                     an expression in s such as "(m*s^2 + c*s + k)"        */
    BS_P_STRING,  /* text, taken literally                                  */
    BS_P_STRINGS, /* list of texts (a single text is a list of one)         */
    BS_P_POLY_Z   /* polynomial in z (discrete transfer functions): as
                     BS_P_POLY, with the variable z                         */
} bs_param_kind;

typedef struct {
    const char *name;         /* key in the YAML block mapping              */
    bs_param_kind kind;       /* what the value must be                     */
    const char *fallback;     /* default, written as in YAML ("0", "[0]",
                                 "hann"); NULL: required or absent          */
    int required;             /* 1: the model must give it                  */
    const char *doc;          /* one line for `blocksim blocks TYPE`        */
    const char *choices;      /* a text's (or each text's) values, "a|b|c";
                                 NULL: any text.  Checked when the model is
                                 loaded (the message lists them, with the
                                 closest), listed by `blocksim blocks` and
                                 given to editors by the schema            */
} bs_param_spec;

typedef struct {
    int line, column;         /* 1-based position in the model file         */
} bs_mark;

typedef struct {
    int given;                /* 1 if written in the model, 0 if defaulted
                                 or absent (absent: n == 0)                 */
    int n;                    /* number of elements (strings: n_strs)       */
    int rows, cols;           /* shape: number 1x1, vector n x 1,
                                 matrix rows x cols, poly 1 x n             */
    int nested;               /* matrix written as a list of rows           */
    const double *v;          /* elements, row-major; poly: coefficients,
                                 highest power first -- as written for a
                                 list (leading zeros kept), trimmed for an
                                 expression in s (the zero polynomial is
                                 {0})                                       */
    double num;               /* v[0], or 0 when n == 0                     */
    const char *str;          /* BS_P_STRING text (NULL if absent)          */
    const char *const *strs;  /* BS_P_STRINGS texts                         */
    bs_mark mark;             /* where the value was written (or the block) */
} bs_value;

/* ---- Setup: ports, widths, states ---------------------------------------- */

typedef struct bs_setup bs_setup;  /* engine-owned; valid during setup/widths */

BS_API const bs_value *bs_setup_param(const bs_setup *s, int index);
BS_API const char *bs_setup_block_name(const bs_setup *s);

/* setup phase.  Ports are called in1..inN and out1..outN (a single port
   also just "in" / "out") unless named; wires may use either, or the
   1-based number. */
BS_API int bs_setup_ports(bs_setup *s, int n_inputs, int n_outputs);
BS_API void bs_setup_input_name(bs_setup *s, int port, const char *name);   /* static string */
BS_API void bs_setup_output_name(bs_setup *s, int port, const char *name);  /* static string */
BS_API int bs_setup_input_count(const bs_setup *s);
BS_API void bs_setup_feedthrough(bs_setup *s, int port, int direct);        /* default 1 */
BS_API void bs_setup_sample_period(bs_setup *s, double period);  /* 0: output grid; <0: none (default) */
/* The block is discrete, with sample hits at offset + k period (k a whole
   number; period > 0, 0 <= offset < period; offset is absolute time, so
   hits fall on the same instants whatever the start time).  Its output()
   and update() run only at its hits, and its outputs hold in between (the
   solver never sees them change between hits); its sample(), if any,
   follows the same clock.  Before its first hit its outputs are what
   init() wrote to c->y (zeros if nothing).  Check period and offset
   against their parameters first: the engine takes them as given. */
BS_API void bs_setup_sample_time(bs_setup *s, double period, double offset);
/* The usual way: period and offset (NULL: 0) are parameters of the block.
   Checks them at their marks -- a positive, finite period, 0 <= offset <
   period, no more than 1e12 hits between start and stop -- then declares
   them.  0, or -1 with the error recorded. */
BS_API int bs_setup_sample_params(bs_setup *s, const bs_value *period, const bs_value *offset);

/* widths phase */
BS_API int bs_setup_is_final(const bs_setup *s);
BS_API int bs_input_width(const bs_setup *s, int port);          /* 0 = not known yet */
BS_API int bs_output_width(const bs_setup *s, int port);
/* Widths above BS_MAX_WIDTH are an error (reported by the engine). */
#define BS_MAX_WIDTH (1 << 24)
BS_API void bs_set_output_width(bs_setup *s, int port, int width);
/* A widths slot for a block whose outputs are all scalars (a source):
   every output 1 wide.  `.widths = bs_widths_scalar`. */
BS_API int bs_widths_scalar(bs_setup *s);
BS_API void bs_setup_states(bs_setup *s, int n);                 /* final call only */
/* Hybrid parts (setup or the final widths call; see below): discrete
   states (c->xd, updated at sample hits), zero-crossing functions
   (c->zc, with a direction each: +1 only rising ones count, -1 only
   falling ones, 0 both, the default) and discrete modes (c->mode). */
BS_API void bs_setup_discrete_states(bs_setup *s, int n);
BS_API void bs_setup_zero_crossings(bs_setup *s, int n);
BS_API void bs_setup_zero_crossing_direction(bs_setup *s, int i, int direction);
BS_API void bs_setup_modes(bs_setup *s, int n);
/* The whole widths() of an elementwise block: output 0 is as wide as the
   widest input; on the final call every input must be 1 wide (a scalar,
   expanded) or that wide. */
BS_API int bs_setup_elementwise(bs_setup *s);

/* Record an error at a parameter's mark (at == NULL: the block's mark). */
BS_API int bs_setup_error(bs_setup *s, const bs_value *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* ---- Setup: files a block reads, and what it keeps for its runs -----------
 *
 * A block whose parameters name a file to read (a time series) reads it
 * in setup, so that a missing file or a bad row is an error when the
 * model is loaded, at the parameter that names it, and keeps what it read
 * with the model: the runs read it (bs_block_kept), never the file again,
 * and never write it (a model is shared by the runs made from it). */

/* The path of the file `name` as written in the block's model file:
   relative to the directory of the file the block is written in (a
   sub-diagram's, for a block inside one), an absolute name as it is.
   0, or -1 with the error recorded at `at` when it does not fit. */
BS_API int bs_setup_path(bs_setup *s, const bs_value *at, const char *name, char *buf,
                         size_t size);
/* `bytes` of zeroed memory that the model owns (freed with it), held to
   simulation.memory_limit (`what` says what it is for, in the message);
   the block's kept pointer from now on.  NULL after recording an error. */
BS_API void *bs_setup_keep(bs_setup *s, size_t bytes, const char *what);
/* (bs_block_kept, below, gives it back to the runs.) */

/* ---- Random numbers for sources -------------------------------------------
 *
 * Counter-based: the k-th number of a seed is a function of (seed, k)
 * alone (splitmix64's mixing of both, twice), so a source that draws the
 * k-th value at its k-th hit gives the same run bit for bit whatever the
 * order, the number of calls or the thread, and output() stays pure. */
BS_API double bs_random_uniform(unsigned long long seed, unsigned long long k); /* in (0, 1) */
/* A standard normal deviate (Box-Muller on numbers 2k and 2k + 1). */
BS_API double bs_random_normal(unsigned long long seed, unsigned long long k);

/* ---- Run-time context ---------------------------------------------------- */

typedef struct bs_block bs_block; /* the model's record of this block       */
typedef struct bs_sim bs_sim;     /* the run this context belongs to         */

typedef struct bs_ctx {
    double t;                  /* current time (set by the engine)           */
    const double *const *u;    /* u[i]: values of input port i               */
    double *const *y;          /* y[j]: values of output port j              */
    const int *uw;             /* uw[i]: width of input port i               */
    const int *yw;             /* yw[j]: width of output port j              */
    int n_in, n_out;           /* port counts                                */
    double *x;                 /* this block's continuous states             */
    double *dx;                /* their derivatives (derivatives phase)      */
    int nx;                    /* number of continuous states                */
    const bs_value *p;         /* resolved parameters, in schema order       */
    void *data;                /* block-private, owned by the block          */
    const bs_block *block;     /* engine record, for the functions below     */
    bs_sim *sim;               /* the run (NULL outside one: signal_label)  */
    double *zc;                /* zero_crossings: write g_0 .. g_(nzc-1)     */
    int nzc;                   /* number of zero-crossing functions          */
    int *mode;                 /* this block's discrete modes (run-owned)    */
    int nmode;                 /* how many                                   */
    double *xd;                /* its discrete states (run-owned)            */
    int nxd;                   /* how many                                   */
} bs_ctx;

/* Run facts, valid in init and finish. */
BS_API double bs_run_t0(const bs_ctx *c);
BS_API double bs_run_t1(const bs_ctx *c);          /* planned stop time */
BS_API double bs_run_dt(const bs_ctx *c);          /* output interval */
/* Number of sample hits the block will see in a complete run (for
   preallocation in init; the engine never exceeds it). */
BS_API long bs_run_max_samples(const bs_ctx *c);
BS_API const char *bs_block_name(const bs_ctx *c);
/* Label of element k of input port i: the driver's name ("x", "sum1.out2"),
   with "[k]" (1-based) appended when that port is wider than 1. */
BS_API void bs_input_label(const bs_ctx *c, int port, int k, char *buf, size_t size);
BS_API int bs_run_partial(const bs_ctx *c);        /* finish: the run did not complete */
/* What setup kept (bs_setup_keep), or NULL: in any phase, and in the
   slots valid after load (signal_label). */
BS_API const void *bs_block_kept(const bs_ctx *c);

/* The run's memory budget (simulation.memory_limit): a block about to
   allocate big buffers (samples, histories) asks first.  0, or -1 after
   recording an error that says how much it would need and which setting
   raises the limit.  Tables (bs_table_new) ask by themselves. */
BS_API int bs_run_reserve(bs_ctx *c, double bytes, const char *what);

/* Record an error (init/finish) at the block's mark. */
BS_API int bs_block_error(bs_ctx *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
BS_API void bs_block_warning(bs_ctx *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Output files, written whole: bs_file_open gives a stream on a temporary
   file in the output directory; bs_file_commit closes it and renames it to
   NAME (or NAME with ".partial" before the extension when the run did not
   complete, removing any stale complete file of that name).  A file never
   committed is removed.  Both return 0 or -1 (with the error recorded). */
typedef struct bs_file bs_file;
/* Claim NAME for this block in init, so that two sinks asking for one file
   (or a name that is not a plain file name) are refused before anything
   runs.  0, or -1 with the error recorded. */
BS_API int bs_file_claim(bs_ctx *c, const char *name);
BS_API bs_file *bs_file_open(bs_ctx *c, const char *name);
BS_API FILE *bs_file_stream(bs_file *f);
BS_API int bs_file_commit(bs_ctx *c, bs_file *f);

/* Tables: what a sink records, kept in memory in the run's results (and
   written by the engine as a CSV file named `file` when the run writes
   files).  bs_table_new, in init, claims `file` as bs_file_claim does and
   preallocates `capacity` rows of `columns` numbers, so that recording
   (bs_table_append, in sample) never allocates; a row past the capacity
   is dropped.  A block that knows its rows only at the end (a spectrum)
   claims its file in init and makes its table in finish.  Label column c
   with bs_table_set_column (texts are copied; unit "" for none).  NULL /
   -1 after recording an error. */
typedef struct bs_table bs_table;
BS_API bs_table *bs_table_new(bs_ctx *c, const char *file, int columns, long capacity);
BS_API int bs_table_set_column(bs_table *t, int col, const char *label, const char *unit);
BS_API double *bs_table_append(bs_table *t);     /* the new row to fill, or NULL */
BS_API long bs_table_row_count(const bs_table *t);
BS_API const double *bs_table_row(const bs_table *t, long row);
/* Write the table in these formats ("csv", "npy", "mat"; n of them)
   instead of the run's choice (CSV unless told otherwise): NAME.csv
   becomes NAME.npy and NAME.mat beside or instead of it.  In init, after
   bs_table_new; the other names are claimed as it claims its own.  0, or
   -1 after recording an error (an unknown format). */
BS_API int bs_table_set_formats(bs_ctx *c, bs_table *t, const char *const *names, int n);

/* Results for the run summary and --json: one number per
   (signal, key), e.g. ("x", "amplitude", 1.2e-4).  signal may be NULL
   for a block-wide result.  The key and signal strings are copied. */
BS_API void bs_report(bs_ctx *c, const char *signal, const char *key, double value);
/* The summary's steady-amplitude window: the last fraction of the run. */
BS_API double bs_run_steady_fraction(const bs_ctx *c);

/* ---- Jacobian structure (the optional `dependencies` slot) ---------------- */

/* A block's part of the diagram's Jacobian: which of its outputs and
   derivatives depend on which of its inputs and states, and -- when the
   block knows it -- the partial derivative itself.  Rows are output
   elements (port, k) and derivatives (state k); columns are input elements
   (port, k) and states, all 0-based.  An output may depend only on inputs
   with direct feedthrough.  `partial` is the exact value, which must not
   change during a run (a linear block's coefficients), or
   BS_PARTIAL_UNKNOWN when only the dependency is known: the engine then
   finds the value by difference quotients of the whole diagram.  A
   dependency declared twice adds up; an exact zero may be left out.
   Without the slot every output depends on every state and feedthrough
   input and every derivative on every state and input, values unknown. */
typedef struct bs_deps bs_deps;    /* engine-owned; valid during the slot    */
#define BS_PARTIAL_UNKNOWN NAN

BS_API void bs_deps_output_input(bs_deps *d, int out_port, int out_k, int in_port, int in_k,
                                 double partial);
BS_API void bs_deps_output_state(bs_deps *d, int out_port, int out_k, int state,
                                 double partial);
BS_API void bs_deps_derivative_input(bs_deps *d, int state, int in_port, int in_k,
                                     double partial);
BS_API void bs_deps_derivative_state(bs_deps *d, int state, int of_state, double partial);
/* ---- Zero crossings and modes --------------------------------------------
 *
 * A block whose output or derivative has a kink or a jump in it (a
 * saturation at its limits, a relay, an abs) keeps a discrete mode in
 * c->mode (below / inside / above) and computes its output and derivative
 * from the mode only: between events a saturation "inside" stays linear
 * even where the solver tries a point past the limit, so the solver never
 * integrates across a kink.  Where the mode should change, the block
 * declares a zero-crossing function g_i(t, x, u, mode) that changes sign
 * there (u - upper); the engine hands every g to CVODE's root finding,
 * which locates each sign change to within about 100 rounding errors of
 * t, and there:
 *   1. computes every output at the crossing (pre-event values),
 *   2. calls crossing(c, direction) of each block with a crossing:
 *      direction[i] is +1 (g_i rose through zero), -1 (fell) or 0 (none).
 *      The block sets its modes, and may reset its states c->x (a
 *      bouncing ball's velocity); crossings at one instant are one event,
 *   3. settles: outputs again, then set_mode() of every block that has
 *      one, until no mode changes (a jump that one block's switch makes
 *      may move another past its limit),
 *   4. restarts the integrator from there if any mode or state changed.
 * set_mode() also runs at the start (after init, which sets the modes'
 * first values) and after discrete hits and time events: it sets c->mode
 * from the present (t, x, u) and returns 1 if a mode changed.  It must
 * keep the present mode on a tie (u exactly at a limit): the crossing's
 * direction decides those.  Where a function is exactly zero at a start
 * or restart, the engine settles once more a little ahead in time, so a
 * mode starts the way the signal is going (abs of -sin t at t = 0).
 * A run of events that does not let the solver advance (chattering, a
 * Zeno model) stops the run after simulation.max_consecutive_events,
 * naming the block.  zero_crossings() runs whenever the solver looks for
 * roots: like output(), no allocation, no string work.  (A diagram with
 * zero crossings but no continuous state gets a stand-in state that stays
 * 0, so that there is a solver to locate them.)
 *
 * ---- Sample times and discrete states ---------------------------------------
 *
 * A discrete block (bs_setup_sample_time) is computed at its hits only:
 * the solver stops exactly at every hit; there every output of the
 * diagram is computed in schedule order (the discrete blocks due at this
 * hit among them: y_k = g(x_k, u_k)), then update() of each due block
 * computes its next discrete state x_(k+1) = f(x_k, u_k) into c->xd.  Its
 * outputs then hold until its next hit.  A block with direct
 * feedthrough (a zero-order hold, y_k = u_k) reads inputs computed at the
 * hit.  Hits are offset + k period, computed from k each time: they do not
 * drift.  The solver restarts at a hit where a discrete output changed.
 */

/* Ask the run to end at the present time, as a complete run; the results
   say which block stopped it and when.  In crossing, set_mode, event or
   update. */
BS_API void bs_run_stop(bs_ctx *c);

/* ---- History: a block's record of a signal's past ---------------------------
 *
 * For blocks whose output is an input from the past (a transport delay).
 * The block records its input in accepted_step(); records at one time
 * twice with different values are a jump, and split the history into
 * segments (0, 1, ...: a new one at every jump).  bs_history_at
 * interpolates within one segment (cubic through the four nearest
 * records, which follows the solver's own accuracy), clamped to the
 * segment's ends, so that a value from before a jump is never mixed with
 * one after it; past the newest record of the newest segment (a delay
 * shorter than the step) the last two are extrapolated linearly.  The
 * buffer is a ring that forgets what is older than the span it was made
 * for, and grows (by doubling, rarely) only while the steps are shorter
 * than they have been; every size is asked of the memory budget first.
 * A diagram with such blocks is integrated one accepted step at a time,
 * every output time a solver stop, so that each step is recorded. */
typedef struct bs_history bs_history;
/* In init: `width` numbers per record, looked back on up to `span`
   seconds.  NULL after recording an error. */
BS_API bs_history *bs_history_new(bs_ctx *c, int width, double span);
BS_API void bs_history_free(bs_history *h);                  /* NULL is fine */
/* Record v at t (t never before the last record's).  Returns the
   segment the record went into, or -1 (out of memory or over the memory
   budget: recorded as the block's error, which ends the run). */
BS_API int bs_history_record(bs_history *h, double t, const double *v);
/* The segment of the last record (-1: none yet). */
BS_API int bs_history_segment(const bs_history *h);
/* The value at t in segment `segment` into out (width numbers). */
BS_API void bs_history_at(const bs_history *h, double t, int segment, double *out);

/* ---- Expressions of signals: compiled programs ------------------------------
 *
 * For a block whose behaviour is an expression written in the model (an
 * fcn block): in setup, bs_setup_compile compiles one text of a
 * parameter as an expression of the block's inputs -- u for one input,
 * u1 .. uN for several, elements u[k], u2[k] (1-based, k a constant) --
 * the time t, and the model's parameters as the block's scope sees them
 * (constants now: a model built with other values compiles again), with
 * the language of parameters (comparisons, &&, ||, !, c ? a : b, and
 * noevent(x), which is x).  Errors point at the character in the model
 * file.  The program is the model's; the block finds it again, by the
 * order it compiled them, with bs_setup_program / bs_block_program.
 *
 * A program computes `width` elements (bs_setup_program_width): an input
 * used without an index is read elementwise (a 1-wide one everywhere), so
 * "k*u" of a 3-wide u is 3 wide.  Evaluating it allocates nothing and
 * looks nothing up, with `stack` doubles of the block's own scratch.
 *
 * Every non-smooth point of the expression (abs, sign, min, max, floor,
 * ceil, a comparison, a number used as a condition) is a switch: per
 * element, one mode and one zero-crossing function (floor and ceil: two,
 * directions by bs_program_zero_crossing_direction), the function the
 * difference of its arguments (max(a, b): a - b; a < b: a - b; abs(x): x)
 * so that the engine locates where the switch changes.  Evaluated with
 * its modes held the expression is smooth between events; a switch in a
 * branch the modes do not reach keeps its functions at 1.  noevent(...)
 * makes no switch of what it holds.  The block's zero_crossings, crossing
 * and set_mode slots hand these on, element by element; init sets the
 * first modes with bs_program_init_modes ("not yet set": evaluated as
 * written until the engine's first settling).
 */
typedef struct bs_program bs_program;       /* model-owned, immutable       */

/* setup: compile text `item` (0 for a BS_P_STRING) of the block's
   parameter v (bs_setup_param's pointer) as an expression of n_inputs
   inputs.  0, or -1 with the error recorded at its character. */
BS_API int bs_setup_compile(bs_setup *s, const bs_value *v, int item, int n_inputs);
/* The i-th program the block compiled (0-based, in order), or NULL. */
BS_API const bs_program *bs_setup_program(const bs_setup *s, int i);
BS_API const bs_program *bs_block_program(const bs_ctx *c, int i);
/* widths: the elements the program computes from the input widths now:
   the common width of the inputs it reads without an index (1 if none);
   0 while one is not known.  On the final call, -1 after recording an
   error at the character: two such inputs of different widths (neither
   1 wide), or an index past an input's width. */
BS_API int bs_setup_program_width(bs_setup *s, const bs_program *p);
/* The same at run time (init: c->uw), once the widths are checked. */
BS_API int bs_program_width(const bs_program *p, const bs_ctx *c);
BS_API int bs_program_modes(const bs_program *p);           /* per element */
BS_API int bs_program_zero_crossings(const bs_program *p);  /* per element */
BS_API int bs_program_zero_crossing_direction(const bs_program *p, int i); /* +1, -1, 0 */
BS_API int bs_program_stack(const bs_program *p);           /* doubles of scratch */
/* init: one element's modes, not yet set. */
BS_API void bs_program_init_modes(const bs_program *p, int *mode);
/* Element `element` at c->t and c->u with its modes held; the element's
   zero-crossing functions into zc unless it is NULL. */
BS_API double bs_program_eval(const bs_program *p, const bs_ctx *c, int element,
                              const int *mode, double *zc, double *stack);
/* set_mode: one element's modes from c->t and c->u (ties kept; == and !=
   as written); 1 if one changed. */
BS_API int bs_program_set_mode(const bs_program *p, const bs_ctx *c, int element, int *mode,
                               double *stack);
/* crossing: one element's modes from the directions of its functions. */
BS_API void bs_program_crossing(const bs_program *p, int *mode, const int *direction);

/* ---- The block type ------------------------------------------------------ */

typedef struct bs_block_type {
    const char *name;                  /* type name used in YAML             */
    const char *summary;               /* one line for `blocksim blocks`     */
    const bs_param_spec *params;       /* terminated by {NULL}               */
    int (*setup)(bs_setup *s);         /* ports and feedthrough              */
    int (*widths)(bs_setup *s);        /* width propagation, states          */
    int (*init)(bs_ctx *c);            /* private data, initial state        */
    void (*output)(bs_ctx *c);         /* y = f(t, x, u)                     */
    void (*derivatives)(bs_ctx *c);    /* dx = g(t, x, u)                    */
    double (*next_event)(const bs_ctx *c, double after); /* next discontinuity
                                          time > after, or INFINITY         */
    void (*event)(bs_ctx *c);          /* at that time, before outputs       */
    void (*sample)(bs_ctx *c);         /* at sample hits, after outputs      */
    int (*finish)(bs_ctx *c);          /* files and results                  */
    void (*release)(bs_ctx *c);        /* free c->data (NULL: free() it)     */
    int linear;                        /* 1: output and derivatives are affine
                                          in (x, u) for fixed t             */
    int (*phasor)(const bs_ctx *c, double *omega, double *amplitude, double *phase);
                                       /* a sinusoidal source describes itself:
                                          y = amplitude sin(omega t + phase)
                                          (+ bias, ignored); returns 1, or 0
                                          when it is constant now           */
    int (*signal_label)(const bs_ctx *c, int k, char *buf, size_t size);
                                       /* the label of the k-th signal this
                                          block reports results for (0-based):
                                          the signal name its bs_report calls
                                          use; returns 0, or -1 when k is past
                                          the last.  Valid after load (no init
                                          needed): it may read c->p, c->uw and
                                          bs_input_label, not c->data        */
    void (*dependencies)(const bs_ctx *c, bs_deps *d);
                                       /* the block's Jacobian pattern and, for
                                          a linear block, its exact partials
                                          (bs_deps_* above; an index out of
                                          range is reported by the engine).
                                          Valid after load, like signal_label;
                                          NULL: the default (every output on
                                          every state and feedthrough input,
                                          values unknown)                    */
    /* hybrid blocks (see "Zero crossings and modes" and "Sample times
       and discrete states" above) */
    void (*zero_crossings)(bs_ctx *c); /* c->zc[i] = g_i(t, x, u, mode)      */
    void (*crossing)(bs_ctx *c, const int *direction); /* at a located
                                          crossing: set modes, reset states  */
    int (*set_mode)(bs_ctx *c);        /* c->mode from (t, x, u), ties kept;
                                          1 if a mode changed                */
    void (*update)(bs_ctx *c);         /* at sample hits: c->xd = f(xd, u)   */
    void (*accepted_step)(bs_ctx *c);  /* after each accepted solver step and
                                          after each event: c->t, c->u
                                          current (record a history)        */
} bs_block_type;

/* The registry (blocks/registry.c): NULL-terminated. */
BS_API extern const bs_block_type *const bs_block_types[];
BS_API const bs_block_type *bs_find_block_type(const char *name);
/* The registered block type that does what `name` says ("max" ->
   "min_max", "delay" -> "transport_delay"), or NULL. */
BS_API const char *bs_block_type_alias(const char *name);

#endif
