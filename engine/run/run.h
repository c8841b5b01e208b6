/*
 * run.h -- a run of a model (engine-private).
 *
 * The third stage of the data path.  A bs_sim reads one model (never
 * writing to it) and owns everything that changes while it runs: the
 * signal buffer, the blocks' contexts and private data, the file names
 * claimed, and the results being recorded.  bs_sim_new lays out the fixed
 * tables once (contexts, port pointers, call arrays, clocks); every
 * bs_sim_run is a fresh run over them.
 *
 *   sim.c       the tables, the run loop, block lifetimes
 *   events.c    zero crossings, modes, time events, the event log, Zeno
 *   discrete.c  sample hits of discrete blocks: outputs, updates
 *   history.c   the history a delay keeps of its input (block.h's bs_history)
 *   solver.c    the only file that talks to CVODE
 *   results.c   the results record: values, tables, files, warnings
 *   files.c     whole files (claims, temporary + rename) and the CSV writer
 *   context.c   the run-time half of the block API: run facts, labels,
 *               errors, reports
 */
#ifndef BS_RUN_H
#define BS_RUN_H

#include "model/model.h"
#include "run/jacobian.h"

typedef struct {
    void (*fn)(bs_ctx *c);    /* a block's output() or derivatives()         */
    bs_ctx *ctx;              /* its context                                 */
} bs_call;

typedef struct {
    double period;            /* seconds between hits                        */
    double base;              /* hits at base + k * period                   */
    long k;                   /* index of the next hit                       */
    double next;              /* base + k * period                           */
    double last;              /* time of the last hit (-INFINITY: none yet)  */
    int discrete;             /* discrete blocks follow it: hits stop the solver */
    int due;                  /* its hit is being handled now                */
    bs_call *cone;            /* outputs its samplers need, schedule order   */
    int n_cone;
} bs_clock;

typedef struct bs_solver bs_solver;

struct bs_sim {
    const bs_model *m;        /* what runs (read only)                       */
    bs_arena arena;           /* the fixed tables below                      */
    bs_ctx *ctx;              /* per block, in model order                   */
    unsigned char *inited;    /* per block: init was called, release is owed */
    double *signals;          /* every output port's values                  */
    /* the per-step tables */
    bs_call *out;             /* every output(), in schedule order           */
    int n_out;
    bs_call *deriv;           /* every derivatives()                         */
    int n_deriv;
    const bs_block **stateful; /* blocks with states                         */
    int n_stateful;
    int *eventful;            /* blocks with next_event()                    */
    double *event_next;       /* their next event times                      */
    int n_eventful;
    int *samplers;            /* blocks with sample()                        */
    int *sampler_clock;       /* which clock each one follows                */
    int n_samplers;
    bs_clock *clocks;
    int n_clocks;
    /* zero crossings and modes (events.c) */
    int *zc_blocks;           /* blocks with zero-crossing functions          */
    int n_zc_blocks;
    int n_zc;                 /* functions, all blocks                        */
    double *zc;               /* their values (the contexts' zc point here)   */
    int *zc_direction;        /* per function, for the solver                 */
    int *zc_found;            /* per function: the solver's root info         */
    bs_call *zc_cone;         /* outputs the functions read                   */
    int n_zc_cone;
    int *moded;               /* blocks with set_mode()                       */
    int n_moded;
    int *modes;               /* every block's modes (contexts point here)    */
    int n_modes;
    char *tied;               /* scratch, per moded block: a function is 0    */
    int *mode_save;           /* scratch: a block's modes before an event     */
    double *x_save;           /* scratch: its states before an event          */
    double *x_ahead;          /* scratch: the state a little ahead            */
    /* discrete blocks (discrete.c) */
    double *xd;               /* every discrete state (contexts point here)   */
    bs_call *hit_out;         /* every output(), discrete ones too, in order  */
    int *hit_clock;           /* per call: its block's clock, -1: continuous  */
    int n_hit_out;
    int *discrete;            /* discrete blocks, schedule order              */
    int *discrete_clock;      /* their clocks                                 */
    int n_discrete;
    double *y_save;           /* scratch: outputs of due discrete blocks      */
    /* histories (accepted_step) */
    int *recorders;           /* blocks with accepted_step()                  */
    int *recorder_event;      /* their index in eventful, -1: none            */
    int n_recorders;
    bs_call *record_cone;     /* outputs their inputs need                    */
    int n_record_cone;
    /* this run's events */
    bs_solver *solver;        /* NULL: no continuous states                   */
    long n_events;            /* zero crossings and time events handled       */
    long consecutive;         /* event instants in a row without progress     */
    int log_full;             /* the memory budget stopped the event log      */
    double last_event_t;      /* the last one's time                          */
    const bs_block *stop_block; /* asked the run to end (bs_run_stop)         */
    double *x;                /* the state the blocks read (x0 at the start) */
    double *scratch_dx;       /* the derivatives they write                  */
    const bs_block *culprit;  /* made the first non-finite derivative, if any */
    bs_jacobian *jacobian;    /* df/dx's structure: built by the first BDF
                                 run (jacobian.c), kept for the next       */
    double *offset;           /* an affine diagram's c0 (sim.c); NULL: the
                                 blocks evaluate f                          */
    double *source_values;    /* its s(t)                                    */
    bs_call *sources;         /* the sources' output() calls                 */
    int n_sources;
    /* this run */
    double t0, t1;            /* start and stop time                         */
    const char *out_dir;      /* where files go; NULL: none                  */
    unsigned formats;         /* tables' formats where blocks did not choose */
    bs_results *results;      /* what the run records                        */
    bs_error *run_error;      /* where block errors go                       */
    int partial;              /* the run did not complete                    */
    int refused;              /* refused before its first step (the solver's
                                 memory): no sink finishes, no file is written */
    double reserved;          /* bytes held against the memory limit         */
    double memory_limit;      /* the model's, or the run options' if smaller */
    char **claims;            /* file names claimed in this run              */
    const char **claimed_by;  /* ... and by which block                      */
    int n_claims;
};

/* sim.c: block lifetimes, for runs and analyses.  Init every block whose
   states live in x (and derivatives in dx), at time t -- all of them, or
   only those that compute something (no sinks) -- and release whatever
   init set up.  Release is safe after a partial init. */
int bs_sim_init_blocks(bs_sim *s, double *x, double *dx, double t, int sinks_too,
                       bs_error *err);
void bs_sim_release_blocks(bs_sim *s);
/* Begin a run's bookkeeping without running (analyses): stop time,
   no files, errors into err. */
void bs_sim_begin(bs_sim *s, double t1, const char *out_dir, bs_results *r, bs_error *err);

/* The budget: reserve bytes for `what` (b: the block named in the message,
   NULL: the run).  0, or BS_E_MODEL with *err saying what would be needed
   and, after "raise it, or", the hint (NULL: shorten the run...). */
int bs_sim_reserve(bs_sim *s, const bs_block *b, double bytes, const char *what,
                   const char *hint, bs_error *err);

/* sim.c: helpers the other run files share */
/* The blocks see state x from now on (copied into s->x, which their
   contexts point into). */
void bs_sim_state_in(bs_sim *s, const double *x);
/* The continuous blocks whose outputs the readers need, in schedule order
   (mark and stack: scratch of the model's size). */
int bs_sim_cone(bs_sim *s, const int *readers, int n_readers, bs_call **cone, int *n_cone,
                char *mark, int *stack);
void bs_sim_call_all(const bs_call *calls, int n, double t);

/* events.c */
/* Lay out the zero-crossing and mode tables (from bs_sim_new). */
int bs_events_layout(bs_sim *s, char *mark, int *stack);
/* The zero-crossing functions at (t, x) into g (the solver's root function). */
int bs_events_roots(double t, const double *x, double *g, void *user);
/* Outputs at t, then set_mode() of every block until no mode changes;
   where a function is exactly zero, once more a little ahead in time.
   0, or BS_E_SOLVER naming a block whose mode does not settle. */
int bs_events_settle(bs_sim *s, double t, bs_error *err);
/* At a root the solver located at t: each block's crossing(), logged.
   *changed is set when a mode or a state changed; *who is the last block
   that crossed. */
int bs_events_crossings(bs_sim *s, double t, int *changed, const bs_block **who);
/* Log one event (function -1: a time event). */
int bs_events_log(bs_sim *s, const bs_block *b, double t, int function, int direction);
/* One more event instant at t: BS_E_SOLVER when the run has had
   max_consecutive_events of them without the solver advancing. */
int bs_events_progress(bs_sim *s, double t, const bs_block *who, bs_error *err);

/* discrete.c */
int bs_discrete_layout(bs_sim *s);
/* At t, with the due clocks marked: outputs (due discrete blocks among
   them), then updates.  Returns 1 if a discrete output changed. */
int bs_discrete_hit(bs_sim *s, double t);

/* results.c (internal half) */
bs_results *bs_results_new(int n_blocks);
int bs_results_add(bs_results *r, const bs_block *b, int block_index, const char *signal,
                   const char *key, double value);
int bs_results_add_file(bs_results *r, const char *block, int block_index, const char *path);
int bs_results_add_warning(bs_results *r, const bs_error *w);
bs_table *bs_results_add_table(bs_results *r, const bs_block *b, const char *file, int columns,
                               long capacity);
void bs_results_set_status(bs_results *r, int partial, double t_end, const bs_solver_stats *st);
int bs_results_add_event(bs_results *r, const bs_block *b, int block_index, double t,
                         int function, int direction);
int bs_results_set_stop(bs_results *r, const bs_block *b, double t);
void bs_results_seal(bs_results *r);   /* group the values for the accessors */
unsigned bs_table_chosen_formats(const bs_table *t);   /* BS_TABLE_* bits; 0: the run's */
void bs_table_choose_formats(bs_table *t, unsigned formats);

/* files.c */
void bs_file_claims_clear(bs_sim *s);
/* Write every table of the results that has a file into the output
   directory, whole (complete or .partial). 0, or BS_E_IO with *err. */
int bs_write_tables(bs_sim *s, bs_error *err);
int bs_file_claim_name(bs_sim *s, const bs_block *b, const char *name, bs_error *err);
/* The name table file `file` is written under in format (one BS_TABLE_*
   bit): file itself for CSV, else its stem with .npy or .mat; malloc'd. */
char *bs_format_file_name(const char *file, unsigned format);
/* Claim the names of file in every format of `formats` but CSV. */
int bs_file_claim_formats(bs_sim *s, const bs_block *b, const char *file, unsigned formats,
                          bs_error *err);

#endif
