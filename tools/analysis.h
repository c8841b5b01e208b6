/*
 * analysis.h -- what the analysis commands share: their options (parsed
 * once, from the tables in cmd_analysis.c), loading and linearizing the
 * model, and the JSON pieces every one of them prints.  linearize, tf and
 * freqresp live in cmd_analysis.c, modes in cmd_modes.c, the running of
 * any of them part by part in analysis_parts.c.
 */
#ifndef BS_ANALYSIS_H
#define BS_ANALYSIS_H

#include <stdio.h>

#include "cli.h"

#define ANALYSIS_MAX_LIST 256  /* names per list option                      */
#define ANALYSIS_PI 3.14159265358979323846

enum { C_LINEARIZE, C_MODES, C_TF, C_FREQRESP };   /* the commands          */

enum {                         /* the options, as bits of a command's mask    */
    O_INPUT = 1 << 0, O_OUTPUT = 1 << 1, O_STATES = 1 << 2, O_PARAM = 1 << 3,
    O_JSON = 1 << 4, O_NORMALIZE = 1 << 5, O_SHAPE = 1 << 6, O_IC = 1 << 7,
    O_MODE = 1 << 8, O_DECOMPOSE = 1 << 9, O_SCALE = 1 << 10, O_FROM = 1 << 11,
    O_TO = 1 << 12, O_POINTS = 1 << 13, O_AT = 1 << 14, O_CSV = 1 << 15, O_STEADY = 1 << 16,
    O_OPPOINT = 1 << 17, O_PLOT = 1 << 18, O_WITH = 1 << 19, O_PART = 1 << 20,
    O_FREQ_UNIT = 1 << 21, O_MARKS = 1 << 22
};

typedef struct {
    int command;               /* C_*                                        */
    int given;                 /* O_* seen on the command line               */
    const char *model;         /* the MODEL file                             */
    const char *inputs[ANALYSIS_MAX_LIST];   /* --input, "name*s^k" kept     */
    const char *outputs[ANALYSIS_MAX_LIST];  /* --output                     */
    const char *states[ANALYSIS_MAX_LIST];   /* --states blocks              */
    const char *shape[ANALYSIS_MAX_LIST];    /* --shape-states               */
    int n_inputs, n_outputs, n_states, n_shape;
    const char *ic_param[ANALYSIS_MAX_LIST]; /* --ic-overrides PARAM=STATE   */
    const char *ic_state[ANALYSIS_MAX_LIST];
    int n_ic;
    const char *op_state[ANALYSIS_MAX_LIST]; /* --at-state STATE=VALUE       */
    double op_value[ANALYSIS_MAX_LIST];
    int n_op;
    bs_override ov[BS_CLI_MAX_OVERRIDES];    /* -p                           */
    int n_ov;
    const char *swaps[BS_CLI_MAX_SWAPS];     /* --with                       */
    int n_swaps;
    const char *part;                        /* --part NAME                  */
    const char *normalize, *scale, *csv;     /* --normalize, --scale, --csv  */
    int json, decompose, steady, marks;      /* switches                     */
    int rad_s;                               /* --freq-unit rad/s (plots)    */
    int mode, points;                        /* --mode (0: all), --points    */
    double from, to, at;                     /* --from, --to, --at           */
} analysis_args;

/* Parse argv (argv[0] is the command) into *a: 0, 1 after --help (the
   caller exits 0), 2 after a message on stderr. */
int analysis_parse(int command, int argc, char **argv, analysis_args *a);

/* Run one analysis per part of the model (bs_model_parts, those with
   states): `each` gets a copy of *a whose --states are the part's blocks
   and whose part is its name, and prints as for a whole model; the parts
   are introduced (text) or gathered under "parts" (JSON).  One part only
   when --part names it, or when every block the arguments name (inputs,
   outputs, states to show or normalize to) is in it; the whole model, as
   given, with --states, with named blocks in several parts, or when only
   one part has states.  Returns the exit status. */
typedef int (*analysis_each)(analysis_args *a);
int analysis_by_part(const analysis_args *a, analysis_each each);

/* Load a->model with these overrides, linearize it with these inputs and
   a->outputs, keep a->states.  0, or the exit status after a message;
   *m and *l are set (maybe NULL) either way, and the caller frees them. */
int analysis_build(const analysis_args *a, const bs_override *ov, int n_ov,
                   const char *const *inputs, int n_inputs, bs_model **m, bs_linear **l);
int analysis_fail(const bs_error *err);      /* print; 2 or 1               */
void analysis_warn_nonlinear(const bs_linear *l);
/* State names (or a block's name for all its states) to indices. */
int analysis_states(const bs_linear *l, const char *option, const char *const *names,
                    int n, int *index, int *count);
void analysis_print_states(FILE *f, const bs_linear *l, const char *label);

/* JSON: {"model", "linear", "nonlinear_block", "states" -- left open. */
void analysis_json_head(FILE *f, const analysis_args *a, const bs_linear *l);
void analysis_json_key(FILE *f, const char *key);          /* "key": */
/* sep "key": value, e.g. (", ", "zeta", 0.25) */
void analysis_json_field(FILE *f, const char *sep, const char *key, double value);
void analysis_json_numbers(FILE *f, const double *v, int n);

#endif
