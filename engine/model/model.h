/*
 * model.h -- the model: a diagram resolved and checked (engine-private).
 *
 * The second stage of the data path.  build.c reads a diagram (and the
 * parameter overrides) and writes only this structure: the parameters'
 * values, the simulation settings, and per block its type, typed
 * parameter values, ports, widths and states; then the schedule and the
 * layout of signals and states.  After bs_model_build returns, nothing
 * changes it: runs (run/) and analyses (analysis/) read it, so one model
 * can run on several threads at once.  Texts (names, port names) point
 * into the diagram, which the model holds; everything else lives in the
 * model's arena.
 *
 *   params.c     a block's diagram values -> bs_value (schema-driven)
 *   build.c      parameters, simulation, blocks, wires; the whole build
 *   ports.c      the setup API for blocks: ports, widths, states
 *   schedule.c   topological order from per-port direct feedthrough
 */
#ifndef BS_MODEL_H
#define BS_MODEL_H

#include "base/arena.h"
#include "base/expr.h"
#include "blocksim/block.h"
#include "blocksim/blocksim.h"
#include "diagram/diagram.h"

typedef struct {
    int block, port;           /* driving block index and its output port   */
    bs_mark mark;              /* where the wire was written                 */
} bs_driver;

/* The hybrid parts of a block, and what its setup kept (most blocks have
   none of either: NULL). */
typedef struct {
    double sample_offset;      /* discrete: hits at offset + k * period      */
    int discrete;              /* output() and update() only at its hits     */
    int n_discrete;            /* discrete states                            */
    int n_zc;                  /* zero-crossing functions                    */
    int n_modes;               /* discrete modes                             */
    signed char *zc_direction; /* per function: +1 rising, -1 falling, 0 both */
    const void *kept;          /* what setup kept for the runs (bs_setup_keep),
                                  in the model's arena; last, since
                                  bs_model_same_structure compares the
                                  fields before zc_direction             */
    const bs_program **programs; /* the expressions it compiled, in order     */
    int n_programs, cap_programs;
} bs_block_hybrid;

struct bs_block {
    const char *name;          /* instance name (the diagram's text)         */
    const bs_block_type *type; /* its type, from the registry                */
    const bs_model *model;     /* back pointer, for errors and labels        */
    bs_value *params;          /* resolved parameters, in schema order       */
    void *ports;               /* the port tables, one piece: see below      */
    double sample_period;      /* <0 none, 0 output grid, >0 own period      */
    bs_block_hybrid *hybrid;   /* zero crossings, modes, discrete; NULL: none */
    bs_mark mark;              /* the block's key in the model               */
    int n_params;
    int n_in, n_out;           /* port counts, from setup                    */
    int nx, x_offset;          /* continuous states and their offset         */
    uint16_t file;             /* the diagram file it is written in          */
    uint8_t connected;         /* any wire touches it                        */
};

/* The port tables of a block, carved from one piece of the model's arena
   (a large model has millions of blocks; seven pointers each would be a
   fifth of its memory):
     in_names[n_in], out_names[n_out]  port names (static strings), NULL: in<k>
     drivers[n_in]                     who drives each input (block -1: none)
     feedthrough[n_in]                 1 if the input reaches an output now
     in_width[n_in], out_width[n_out]  signal widths
     out_offset[n_out]                 each output's offset in a run's signals */
static inline const char **bs_in_names(const bs_block *b) { return (const char **)b->ports; }
static inline const char **bs_out_names(const bs_block *b)
{
    return (const char **)b->ports + b->n_in;
}
static inline bs_driver *bs_drivers(const bs_block *b)
{
    return (bs_driver *)(void *)((const char **)b->ports + b->n_in + b->n_out);
}
static inline int *bs_feedthrough(const bs_block *b) { return (int *)(bs_drivers(b) + b->n_in); }
static inline int *bs_in_width(const bs_block *b) { return bs_feedthrough(b) + b->n_in; }
static inline int *bs_out_width(const bs_block *b) { return bs_in_width(b) + b->n_in; }
static inline int *bs_out_offset(const bs_block *b) { return bs_out_width(b) + b->n_out; }

/* simulation.linear_solver: Newton's linear solver under BDF */
enum { BS_LINEAR_AUTO, BS_LINEAR_DENSE, BS_LINEAR_BAND, BS_LINEAR_KLU, BS_LINEAR_GMRES };

typedef struct {
    double t0, t1;             /* start and stop time                        */
    int adams;                 /* 0: BDF (Newton), 1: Adams (fixed point)    */
    int linear_solver;         /* BS_LINEAR_* (BDF only)                     */
    double rtol, atol;         /* tolerances                                 */
    double max_step;           /* 0: unlimited                               */
    double dt;                 /* output interval                            */
    long max_steps;            /* CVODE's mxstep per output interval         */
    double steady_fraction;    /* window for steady amplitudes               */
    long max_consecutive_events; /* events in a row without progress: Zeno  */
    double memory_limit;       /* bytes the model and one run may hold        */
} bs_sim_config;

/* The default of simulation.memory_limit: what one model and one run of
   it may allocate (values, ports, signals, states, recordings, the
   Jacobian) before a model error says how much it would need. */
#define BS_DEFAULT_MEMORY_LIMIT (4.0 * 1024 * 1024 * 1024)

typedef struct {               /* what a parameter declares beside its value */
    double min, max;           /* its range (NAN: open)                      */
    const char *unit, *doc;    /* texts of the diagram, or NULL              */
    bs_mark mark;              /* where it is written                        */
    int overridden;            /* its value came from an override            */
} bs_param_info;

struct bs_model {
    const bs_diagram *diagram; /* what it was built from (held)              */
    bs_param_info *param_info; /* per parameter, in file order               */
    const char *path;          /* the model file, for messages               */
    bs_arena arena;            /* blocks, ports, values                      */
    bs_vars *vars;             /* parameters, resolved                       */
    bs_vars **scope_vars;      /* per subsystem scope of the diagram (0: vars),
                                  NULL when it has none (scopes.c)           */
    bs_vars *all_params;       /* the model's and every scope's, by full name
                                  ("car/c1"), for listing; NULL: vars        */
    const bs_vars *eval_vars;  /* while building: the scope being evaluated
                                  (NULL: vars)                               */
    bs_override *overrides;    /* as given (copies), for with_overrides      */
    int n_overrides;
    bs_sim_config sim;         /* the simulation section                     */
    bs_block *blocks;          /* all blocks, in file order                  */
    int n_blocks;
    struct {
        int index;             /* block index + 1, 0: free                   */
        unsigned hash;         /* of its name                                */
    } *name_slots;             /* hash index of block names                  */
    int name_cap;              /* its size, a power of two                   */
    int n_inputs;              /* input ports of every block                 */
    int *order;                /* schedule: block indices                    */
    int n_signals;             /* every output port's values                 */
    int nx;                    /* total continuous states                    */
    bs_error *warnings;        /* build-time warnings                        */
    int n_warnings;
    int inspected;             /* built by bs_model_inspect: may not run     */
    int *loop;                 /* inspected: the blocks of an algebraic loop */
    int n_loop;
};

/* No clock may tick more often than this in one run (a guard against an
   output interval of 1e-300 and the like). */
#define BS_MAX_SAMPLES 1e12

/* build.c */
/* Is the model (its arena so far, plus `more` bytes) within its
   simulation.memory_limit?  0, or BS_E_MODEL with *err at block b (NULL:
   the model) saying what would be needed. */
int bs_model_budget(const bs_model *m, const bs_block *b, double more, const char *what,
                    bs_error *err);
int bs_model_add_warning(bs_model *m, const bs_block *b, const bs_mark *at, const char *fmt,
                         ...) __attribute__((format(printf, 4, 5)));
int bs_block_find(const bs_model *m, const char *name);     /* index or -1 */
int bs_block_findn(const bs_model *m, const char *name, size_t length);
const char *bs_block_port_name(const bs_block *b, int output, int port,
                               char *buf, size_t size);
const char *bs_block_file(const bs_block *b);               /* for messages */
/* A context for the slots that run outside a run (signal_label, phasor):
   parameters, port widths and the block, nothing else. */
bs_ctx bs_block_static_ctx(const bs_block *b);

/* A parameter's value node (*value) and what it declares beside it, from
   its diagram node v (a value, or {value, min, max, unit, doc}). */
int bs_parameter_form(bs_model *m, const bs_node *v, const char *name, const bs_node **value,
                      bs_param_info *info, bs_error *err);

/* params.c: resolve block b's values from its body in the diagram (the
   map of its type and parameters) */
int bs_params_resolve(bs_model *m, bs_block *b, const bs_node *body, bs_error *err);
/* An expression text node -> number, errors at the character. */
int bs_node_eval(const bs_model *m, const bs_node *n, double *out, bs_error *err);

/* Append to err the chain of inclusions of the file block b is written
   in (scopes of subsystems), for messages made at the block. */
void bs_block_explain(const bs_block *b, bs_error *err);
/* An error (BS_E_MODEL) at `at` in block b's file, or at the block. */
int bs_block_fail(const bs_block *b, const bs_mark *at, bs_error *err, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* scopes.c: every subsystem scope's parameters (used[i]: override i was
   taken); bs_model_scopes_free frees them. */
int bs_model_scopes(bs_model *m, char *used, bs_error *err);
void bs_model_scopes_free(bs_model *m);

/* ports.c: every block's setup(), wires bound to ports, widths inferred */
int bs_model_ports(bs_model *m, bs_error *err);

/* schedule.c */
int bs_schedule(bs_model *m, bs_error *err);

#endif
