/*
 * cmd_analysis.c -- `blocksim linearize | modes | tf | freqresp`: linear
 * analysis of the diagram itself (engine/linearize.c, engine/linalg.c),
 * so a student who edits the model gets the analysis of the edited model.
 *
 *   blocksim linearize MODEL [--input SRC]... [--output SIG]... [--states B,...]
 *   blocksim modes MODEL [--states B,...] [--normalize STATE] [--shape-states S,...]
 *                  [--ic-overrides PARAM=STATE,... [--mode N]] [--decompose]
 *   blocksim tf MODEL --input SRC[*s^K]... --output SIG... [--states B,...] [--scale EXPR]
 *   blocksim freqresp MODEL --input SRC[*s^K]... --output SIG... [--states B,...]
 *                  [--from W0 --to W1 --points N | --at W] [--csv FILE [--plot]]
 *   blocksim freqresp MODEL --steady --output SIG... [--states B,...]
 * each also takes --part NAME, --with SWAP..., -p NAME=VALUE... and --json.
 *
 * How it works.  Every command loads the model (with -p), linearizes it
 * at its initial state or the --at-state one (bs_model_linearize), keeps
 * the --states blocks' states if asked (an error if they are not a system of their own), and
 * prints.  tf and freqresp treat all their inputs as one signal U that
 * enters source i as s^k_i U ("fig11_y1dot*s": the road rate is s times
 * the road height), so G = sum_i s^k_i G_i; they also drop the states the
 * inputs cannot reach or the outputs cannot see, which leaves G as it is.
 * A nonlinear diagram is a warning for linearize, modes, tf and freqresp
 * (the result is that of its linearization at the initial state, and
 * says "linear": false) and an error for --steady (superposing sines
 * needs linearity).  The options each command takes are data (the tables
 * below), checked in one place.  freqresp --plot draws the --csv file as
 * a Bode plot (plot.h), FILE less ".csv" plus .png and .svg, once the
 * file is written.
 *
 * --ic-overrides x0=fig3_x,theta0=fig3_theta: the parameters that set
 * those states' initial values.  For each mode (or only --mode N) it
 * prints "-p x0=... -p theta0=..." with the mode shape's values (the
 * real part, normalised to --normalize, else to the largest of these
 * states), checked by reloading the model with them: the states must
 * start there and the other modes must stay out.  With --mode N, and
 * without --json, stdout is exactly that argument list, so that
 *   blocksim run MODEL $(blocksim modes MODEL ... --mode 1)
 * works.
 *
 * The modes command is in cmd_modes.c; the option tables and the steps
 * the four share are here (analysis.h).
 *
 * Parts (analysis_parts.c): a diagram of several independent parts is
 * analysed part by part, as if --states were each part's blocks; --part
 * NAME (or naming blocks of one part) picks one.
 *
 * JSON (--json): one object on stdout; for several parts
 *   {"model": path, "parts": [OBJECT...]}, one OBJECT as below per part,
 * each (and the object of a part picked) with "part": name after "model".
 * Every command has
 *   "model": path, "linear": bool, "nonlinear_block": name | null,
 *   "states": [name...]   the states analysed, in order: all, or those
 *                         --states keeps; freqresp: then only those the
 *                         inputs reach and the outputs see
 * and then:
 * linearize
 *   "inputs": [{"name": s, "power": k}], "outputs": [name...],
 *   "operating_point": [x...], "A": [[...]...], "B", "C", "D": row lists
 * modes
 *   "modes": [{"mode": 1, "re": r, "im": i (>= 0), "pair": bool,
 *     "wd_rad_s", "wd_hz", "wn_rad_s", "wn_hz", "zeta" (null at 0),
 *     "repeated": bool, "normalized_to": state | null, "real_shape": bool,
 *     "shape": {state: {"re", "im", "magnitude", "phase_deg"}}}...]
 *     (shape over --shape-states, default all; NaNs are null)
 *   "decomposition" (--decompose): {"x_t0": {state: v},
 *     "modes": [{"mode": 1, "share": {state: v}, "envelope": {state: v}}],
 *     "dominant": {state: mode}, "dominance_ratio": {state: r},
 *     "dominant_mode": mode | null}   (null when the states disagree;
 *     share adds up to x_t0; envelope is the mode's amplitude at t0;
 *     the ratio is the dominant mode's envelope over the next largest)
 *   "ic_overrides" (--ic-overrides): [{"mode": 1, "args": "-p x0=...",
 *     "values": {param: v}, "other_modes": f}]  (f: largest envelope of
 *     the other modes over this one's when the model starts there)
 * tf
 *   "inputs": [...as linearize], "scale": v | null,
 *   "transfer_functions": [{"output": name, "states": [name...],
 *     "num": [...], "den": [...] (monic, highest power first),
 *     "num_scaled", "den_scaled" (times scale; only with --scale),
 *     "dc_gain": v | null}]
 * freqresp
 *   "inputs": [...], "outputs": [name...],
 *   "points": [{"omega": w, "hz": f, "response": {output: {"re", "im",
 *     "magnitude", "db", "phase_deg" (unwrapped along the sweep)}}}]
 * freqresp --steady
 *   "omega": w, "hz": f, "sources": [{"block", "amplitude", "phase"}],
 *   "outputs": {name: {"amplitude", "phase_rad", "phase_deg"}}
 *   (y = amplitude sin(omega t + phase); sources' biases and other
 *   sources ignored; a root that is not damped is warned about)
 *
 * Exit status: 0 ok; 1 a computation failed (LAPACK, a file); 2 bad
 * arguments or model: an unknown option, block, parameter or signal, a
 * non-source as --input, --states that are not autonomous, sine sources
 * at different frequencies for --steady, a frequency at a root.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis.h"
#include "plot.h"

/* ---- The commands' options, as data --------------------------------------- */

static const bs_option options[] = {
    {"--input", NULL, O_INPUT, "SRC[*s^K],...", "a source block whose output is an input (U "
     "enters it as s^K U)"},
    {"--output", NULL, O_OUTPUT, "SIG,...", "a signal: BLOCK or BLOCK.PORT"},
    {"--states", NULL, O_STATES, "BLOCK,...", "analyse only these blocks' states (they must "
     "not depend on the others)"},
    {"--part", NULL, O_PART, "NAME", "analyse one independent part of the diagram (default: "
     "each on its own)"},
    {"-p", "--param", O_PARAM, "NAME=VALUE", "override a model parameter"},
    {"--with", NULL, O_WITH, "SWAP", "apply a swap file to the model first (repeatable)"},
    {"--json", NULL, O_JSON, NULL, "print one JSON object"},
    {"--normalize", NULL, O_NORMALIZE, "STATE", "mode shapes relative to this state (default: "
     "the largest)"},
    {"--shape-states", NULL, O_SHAPE, "STATE,...", "show mode shapes over these states "
     "(default: all)"},
    {"--ic-overrides", NULL, O_IC, "PARAM=STATE,...", "print the -p arguments that start each "
     "mode"},
    {"--mode", NULL, O_MODE, "N", "only mode N for --ic-overrides (stdout: just the arguments)"},
    {"--decompose", NULL, O_DECOMPOSE, NULL, "split the initial state into the modes' shares"},
    {"--scale", NULL, O_SCALE, "EXPR", "also print num and den times EXPR (e.g. m*J)"},
    {"--from", NULL, O_FROM, "W0", "lowest frequency (rad/s; default: a decade below the "
     "modes)"},
    {"--to", NULL, O_TO, "W1", "highest frequency (rad/s; default: a decade above)"},
    {"--points", NULL, O_POINTS, "N", "number of frequencies, log spaced (default 200)"},
    {"--at", NULL, O_AT, "W", "one frequency (rad/s)"},
    {"--csv", NULL, O_CSV, "FILE", "also write the sweep as CSV"},
    {"--plot", NULL, O_PLOT, NULL, "with --csv: also draw it as a Bode plot, NAME.png and "
     "NAME.svg (NAME: FILE less .csv)"},
    {"--freq-unit", NULL, O_FREQ_UNIT, "hz|rad/s", "with --plot: the frequency axis in Hz "
     "(default) or rad/s"},
    {"--marks", NULL, O_MARKS, NULL, "with --plot: mark the modes' and the sine sources' "
     "frequencies"},
    {"--steady", NULL, O_STEADY, NULL, "steady response to the model's own sine sources"},
    {"--at-state", NULL, O_OPPOINT, "STATE=VALUE,...", "linearize here instead of at the "
     "initial state (the other states keep theirs)"},
    {NULL, NULL, 0, NULL, NULL}
};

static const char footer[] =
    "exit status: 0 ok, 1 computation failed, 2 bad model or arguments\n";

typedef struct {
    bs_command_spec spec;
    int required;              /* O_* that must be given                     */
} command_spec;

static const command_spec commands[] = {
    [C_LINEARIZE] = {{"linearize", "MODEL", "A, B, C, D of the diagram around its initial "
                      "state", options, O_INPUT | O_OUTPUT | O_STATES | O_PART | O_PARAM |
                      O_WITH | O_OPPOINT | O_JSON, 1, 1, footer}, 0},
    [C_MODES] = {{"modes", "MODEL", "roots, natural frequencies, damping ratios, mode shapes",
                  options, O_STATES | O_PART | O_PARAM | O_WITH | O_OPPOINT | O_JSON | O_NORMALIZE | O_SHAPE |
                  O_IC | O_MODE | O_DECOMPOSE, 1, 1, footer}, 0},
    [C_TF] = {{"tf", "MODEL", "transfer function coefficients from U to each output", options,
               O_INPUT | O_OUTPUT | O_STATES | O_PART | O_PARAM | O_WITH | O_OPPOINT | O_JSON |
               O_SCALE, 1, 1,
               footer}, O_INPUT | O_OUTPUT},
    [C_FREQRESP] = {{"freqresp", "MODEL", "frequency response, or --steady: the response to "
                     "the model's sines", options, O_INPUT | O_OUTPUT | O_STATES | O_PART | O_PARAM |
                     O_WITH | O_OPPOINT | O_JSON | O_FROM | O_TO | O_POINTS | O_AT | O_CSV | O_PLOT |
                     O_STEADY | O_FREQ_UNIT | O_MARKS, 1, 1, footer}, O_OUTPUT},
};

/* Append the comma-separated items of text (modified) to list. */
static int split(char *text, const char **list, int *n, const char *option)
{
    for (char *item = strtok(text, ","); item; item = strtok(NULL, ",")) {
        if (*n == ANALYSIS_MAX_LIST)
            return bs_cli_usage_error("%s: at most %d names", option, ANALYSIS_MAX_LIST);
        list[(*n)++] = item;
    }
    return 0;
}

static int number(const char *option, const char *text, double *v)
{
    char *end;
    *v = strtod(text, &end);
    if (*end || end == text || !isfinite(*v))
        return bs_cli_usage_error("%s %s: not a number", option, text);
    return 0;
}

static int parse_value(void *ctx, const bs_option *o, char *v)
{
    analysis_args *a = ctx;
    double x;
    a->given |= o->id;
    switch (o->id) {
    case O_INPUT: return split(v, a->inputs, &a->n_inputs, o->name);
    case O_OUTPUT: return split(v, a->outputs, &a->n_outputs, o->name);
    case O_STATES: return split(v, a->states, &a->n_states, o->name);
    case O_SHAPE: return split(v, a->shape, &a->n_shape, o->name);
    case O_PARAM: return bs_cli_override(v, a->ov, &a->n_ov);
    case O_WITH: return bs_cli_swap(v, a->swaps, &a->n_swaps);
    case O_NORMALIZE: a->normalize = v; return 0;
    case O_PART: a->part = v; return 0;
    case O_SCALE: a->scale = v; return 0;
    case O_CSV: a->csv = v; return 0;
    case O_FREQ_UNIT:
        if ((x = bs_cli_freq_unit("freqresp: --freq-unit", v)) < 0)
            return 2;
        a->rad_s = x != 0;
        return 0;
    case O_FROM: return number(o->name, v, &a->from);
    case O_TO: return number(o->name, v, &a->to);
    case O_AT: return number(o->name, v, &a->at);
    case O_MODE: case O_POINTS:
        if (number(o->name, v, &x))
            return 2;
        if (x < 1 || x != floor(x) || x > 1e6)
            return bs_cli_usage_error("%s %s: expected a whole number from 1", o->name, v);
        *(o->id == O_MODE ? &a->mode : &a->points) = (int)x;
        return 0;
    case O_OPPOINT:
        for (char *item = strtok(v, ","); item; item = strtok(NULL, ",")) {
            char *eq = strchr(item, '=');
            if (!eq || eq == item || !eq[1])
                return bs_cli_usage_error("--at-state %s: expected STATE=VALUE", item);
            if (a->n_op == ANALYSIS_MAX_LIST)
                return bs_cli_usage_error("--at-state: at most %d", ANALYSIS_MAX_LIST);
            *eq = 0;
            a->op_state[a->n_op] = item;
            if (number("--at-state", eq + 1, &a->op_value[a->n_op]))
                return 2;
            a->n_op++;
        }
        return 0;
    case O_IC:
        for (char *item = strtok(v, ","); item; item = strtok(NULL, ",")) {
            char *eq = strchr(item, '=');
            if (!eq || eq == item || !eq[1])
                return bs_cli_usage_error("--ic-overrides %s: expected PARAM=STATE", item);
            if (a->n_ic == ANALYSIS_MAX_LIST)
                return bs_cli_usage_error("--ic-overrides: at most %d", ANALYSIS_MAX_LIST);
            *eq = 0;
            a->ic_param[a->n_ic] = item;
            a->ic_state[a->n_ic++] = eq + 1;
        }
        return 0;
    default: return 0;
    }
}

/* 0 parsed, 1 --help printed, 2 bad arguments (message printed). */
int analysis_parse(int command, int argc, char **argv, analysis_args *a)
{
    const command_spec *c = &commands[command];
    memset(a, 0, sizeof *a);
    a->command = command;
    a->points = 200;
    char *pos[1];
    int n_pos, rc = bs_options_parse(&c->spec, argc, argv, parse_value, a, pos, &n_pos);
    if (rc)
        return rc;
    a->model = pos[0];
    a->json = (a->given & O_JSON) != 0;
    a->decompose = (a->given & O_DECOMPOSE) != 0;
    a->steady = (a->given & O_STEADY) != 0;
    int required = c->required;
    if (a->steady)
        required &= ~O_INPUT;
    else if (command == C_FREQRESP)
        required |= O_INPUT;
    for (const bs_option *o = options; o->name; o++)
        if ((required & o->id) && !(a->given & o->id))
            return bs_cli_usage_error("%s needs %s %s", c->spec.name, o->name, o->value);
    if (a->steady && (a->given & (O_INPUT | O_FROM | O_TO | O_AT | O_POINTS | O_CSV | O_PLOT)))
        return bs_cli_usage_error("freqresp --steady drives the model with its own sine "
                                  "sources: drop --input, --from, --to, --points, --at, --csv, "
                                  "--plot");
    if ((a->given & O_PLOT) && !(a->given & O_CSV))
        return bs_cli_usage_error("freqresp: --plot draws the --csv file: give --csv FILE too");
    if ((a->given & (O_FREQ_UNIT | O_MARKS)) && !(a->given & O_PLOT))
        return bs_cli_usage_error("freqresp: --freq-unit and --marks shape the Bode plot: give "
                                  "--plot (and --csv FILE) too");
    a->marks = (a->given & O_MARKS) != 0;
    if ((a->given & O_AT) && (a->given & (O_FROM | O_TO | O_POINTS)))
        return bs_cli_usage_error("freqresp: --at is one frequency; drop --from/--to/--points");
    if ((a->given & O_AT) && !(a->at >= 0))
        return bs_cli_usage_error("--at %g: a frequency is not negative", a->at);
    if ((a->given & O_MODE) && !(a->given & O_IC))
        return bs_cli_usage_error("modes: --mode chooses the mode for --ic-overrides");
    if ((a->given & O_PART) && (a->given & O_STATES))
        return bs_cli_usage_error("%s: --part keeps a part's states; --states keeps the ones "
                                  "given: use one", c->spec.name);
    return 0;
}

/* ---- Shared steps ----------------------------------------------------------- */

static int exit_status(int rc)
{
    return rc == BS_E_MODEL ? 2 : 1;
}

int analysis_fail(const bs_error *err)
{
    bs_cli_error(err, stderr);
    return exit_status(err->code);
}

/* Load, linearize with these inputs, keep --states.  0 or an exit status. */
int analysis_build(const analysis_args *a, const bs_override *ov, int n_ov,
                   const char *const *inputs, int n_inputs, bs_model **m, bs_linear **l)
{
    bs_error err;
    *l = NULL;
    *m = bs_cli_load_with(a->model, a->swaps, a->n_swaps, ov, n_ov);
    if (!*m)
        return 2;
    int rc = bs_model_linearize(*m, inputs, n_inputs, a->outputs, a->n_outputs, NULL, l, &err);
    if (rc == 0 && a->n_op) { /* again, about the operating point asked for */
        int n = bs_linear_state_count(*l);
        double *x = malloc(((size_t)n + 1) * sizeof *x);
        if (!x)
            return bs_error_set(&err, BS_E_NOMEM, "", 0, 0, "out of memory"), analysis_fail(&err);
        memcpy(x, bs_linear_operating_point(*l), (size_t)n * sizeof *x);
        for (int i = 0; i < a->n_op; i++) {
            int k = bs_linear_state_index(*l, a->op_state[i]);
            if (k < 0) {
                free(x);
                fprintf(stderr, "blocksim: --at-state %s: the model has no state '%s' "
                        "(states are named after their blocks, e.g. 'x' or 'tf[2]')\n",
                        a->op_state[i], a->op_state[i]);
                return 2;
            }
            x[k] = a->op_value[i];
        }
        bs_linear_free(*l);
        *l = NULL;
        rc = bs_model_linearize(*m, inputs, n_inputs, a->outputs, a->n_outputs, x, l, &err);
        free(x);
    }
    if (rc == 0 && a->n_states)
        rc = bs_linear_keep_states(*l, a->states, a->n_states, &err);
    if (rc)
        return analysis_fail(&err);
    return 0;
}

void analysis_warn_nonlinear(const bs_linear *l)
{
    if (bs_linear_nonlinear_block(l))
        fprintf(stderr, "warning: block '%s' is nonlinear: this is the linearization at the "
                "operating point, every switching block held in the mode it is in there "
                "(central differences)\n", bs_linear_nonlinear_block(l));
}

/* Names to state indices: a state's name, or a block standing for all its
   states ("tf1" for tf1[1] ... tf1[n]). */
int analysis_states(const bs_linear *l, const char *option, const char *const *names,
                          int n, int *index, int *count)
{
    *count = 0;
    for (int k = 0; k < n; k++) {
        int i = bs_linear_state_index(l, names[k]), e = 1;
        if (i >= 0 && *count < ANALYSIS_MAX_LIST)
            index[(*count)++] = i;
        for (char name[600]; i < 0; e++) {
            snprintf(name, sizeof name, "%s[%d]", names[k], e);
            int j = bs_linear_state_index(l, name);
            if (j < 0)
                break;
            if (*count < ANALYSIS_MAX_LIST)
                index[(*count)++] = j;
        }
        if (i < 0 && e == 1)
            return bs_cli_usage_error("%s %s: no such state among the %d analysed "
                                      "(see blocksim linearize)", option, names[k],
                                      bs_linear_state_count(l));
    }
    return 0;
}

void analysis_json_key(FILE *f, const char *key)
{
    bs_json_string(f, key);
    fputs(": ", f);
}

void analysis_json_head(FILE *f, const analysis_args *a, const bs_linear *l)
{
    fputc('{', f);
    analysis_json_key(f, "model");
    bs_json_string(f, a->model);
    if (a->part) {
        fputs(", ", f);
        analysis_json_key(f, "part");
        bs_json_string(f, a->part);
    }
    fprintf(f, ", \"linear\": %s, ", bs_linear_nonlinear_block(l) ? "false" : "true");
    analysis_json_key(f, "nonlinear_block");
    if (bs_linear_nonlinear_block(l))
        bs_json_string(f, bs_linear_nonlinear_block(l));
    else
        fputs("null", f);
    fputs(", \"states\": [", f);
    for (int i = 0; i < bs_linear_state_count(l); i++) {
        fputs(i ? ", " : "", f);
        bs_json_string(f, bs_linear_state_name(l, i));
    }
    fputs("]", f);
}

static void json_inputs(FILE *f, const bs_linear *l)
{
    fputs(", \"inputs\": [", f);
    for (int i = 0; i < bs_linear_input_count(l); i++) {
        fputs(i ? ", {\"name\": " : "{\"name\": ", f);
        bs_json_string(f, bs_linear_input_name(l, i));
        fprintf(f, ", \"power\": %d}", bs_linear_input_power(l, i));
    }
    fputs("]", f);
}

void analysis_json_field(FILE *f, const char *sep, const char *key, double value)
{
    fputs(sep, f);
    analysis_json_key(f, key);
    bs_json_number(f, value);
}

void analysis_json_numbers(FILE *f, const double *v, int n)
{
    fputc('[', f);
    for (int i = 0; i < n; i++) {
        fputs(i ? ", " : "", f);
        bs_json_number(f, v[i]);
    }
    fputc(']', f);
}

/* "U enters fig11_y1 (U), fig11_y1dot (s U)" */
static void print_inputs(FILE *f, const bs_linear *l)
{
    fprintf(f, "  U enters:");
    for (int i = 0; i < bs_linear_input_count(l); i++) {
        int k = bs_linear_input_power(l, i);
        fprintf(f, "%s %s (", i ? "," : "", bs_linear_input_name(l, i));
        if (k == 0)
            fprintf(f, "U)");
        else if (k == 1)
            fprintf(f, "s U)");
        else
            fprintf(f, "s^%d U)", k);
    }
    fputc('\n', f);
}

void analysis_print_states(FILE *f, const bs_linear *l, const char *label)
{
    fprintf(f, "  %s (%d):", label, bs_linear_state_count(l));
    for (int i = 0; i < bs_linear_state_count(l); i++)
        fprintf(f, " %s", bs_linear_state_name(l, i));
    fputc('\n', f);
}

/* ---- linearize ---------------------------------------------------------------- */

static void print_matrix(FILE *f, const char *title, const double *v, int rows, int cols,
                         const bs_linear *l, const char *(*row_name)(const bs_linear *, int),
                         const char *(*col_name)(const bs_linear *, int))
{
    if (rows == 0 || cols == 0)
        return;
    fprintf(f, "\n%-18s", title);
    for (int j = 0; j < cols; j++)
        fprintf(f, " %15.15s", col_name(l, j));
    fputc('\n', f);
    for (int i = 0; i < rows; i++) {
        fprintf(f, "%-18.18s", row_name(l, i));
        for (int j = 0; j < cols; j++)
            fprintf(f, " %15.8g", v[(size_t)i * cols + j]);
        fputc('\n', f);
    }
}

static void json_matrix(FILE *f, const char *key, const double *v, int rows, int cols)
{
    fprintf(f, ", \"%s\": [", key);
    for (int i = 0; i < rows; i++) {
        fputs(i ? ", " : "", f);
        analysis_json_numbers(f, v + (size_t)i * cols, cols);
    }
    fputc(']', f);
}

static int linearize_one(analysis_args *part)
{
    analysis_args a = *part;
    int rc;
    bs_model *m;
    bs_linear *l;
    if ((rc = analysis_build(&a, a.ov, a.n_ov, a.inputs, a.n_inputs, &m, &l)) == 0) {
        int nx = bs_linear_state_count(l), nu = bs_linear_input_count(l),
            ny = bs_linear_output_count(l);
        const double *A = bs_linear_matrix(l, 'A'), *B = bs_linear_matrix(l, 'B'),
                     *C = bs_linear_matrix(l, 'C'), *D = bs_linear_matrix(l, 'D');
        if (a.json) {
            analysis_json_head(stdout, &a, l);
            json_inputs(stdout, l);
            fputs(", \"outputs\": [", stdout);
            for (int i = 0; i < ny; i++) {
                fputs(i ? ", " : "", stdout);
                bs_json_string(stdout, bs_linear_output_name(l, i));
            }
            fputs("], \"operating_point\": ", stdout);
            analysis_json_numbers(stdout, bs_linear_operating_point(l), nx);
            json_matrix(stdout, "A", A, nx, nx);
            json_matrix(stdout, "B", B, nx, nu);
            json_matrix(stdout, "C", C, ny, nx);
            json_matrix(stdout, "D", D, ny, nu);
            fputs("}\n", stdout);
        } else {
            printf("%s%s%s: dx/dt = A x + B u, y = C x + D u at the initial state\n", a.model,
                   a.part ? ", part " : "", a.part ? a.part : "");
            if (bs_linear_nonlinear_block(l))
                printf("  NONLINEAR (block '%s'): central differences at the operating "
                       "point, switching blocks in their modes there\n",
                       bs_linear_nonlinear_block(l));
            else
                printf("  the diagram is linear: exact up to rounding\n");
            analysis_print_states(stdout, l, "states");
            printf("  operating point x:");
            for (int i = 0; i < nx; i++)
                printf(" %.10g", bs_linear_operating_point(l)[i]);
            printf("\n");
            print_matrix(stdout, "A", A, nx, nx, l, bs_linear_state_name, bs_linear_state_name);
            print_matrix(stdout, "B", B, nx, nu, l, bs_linear_state_name, bs_linear_input_name);
            print_matrix(stdout, "C", C, ny, nx, l, bs_linear_output_name,
                         bs_linear_state_name);
            print_matrix(stdout, "D", D, ny, nu, l, bs_linear_output_name,
                         bs_linear_input_name);
        }
    }
    bs_linear_free(l);
    bs_model_free(m);
    return rc;
}

int bs_cmd_linearize(int argc, char **argv)
{
    analysis_args a;
    int rc = analysis_parse(C_LINEARIZE, argc, argv, &a);
    if (rc)
        return rc == 1 ? 0 : rc;
    return analysis_by_part(&a, linearize_one);
}

/* ---- tf ---------------------------------------------------------------------------- */

static void print_poly_row(const char *label, const double *c, int n, int width, double scale)
{
    printf("  %-5s", label);
    for (int k = 0; k < width - n; k++)
        printf(" %-16s", "");
    for (int k = 0; k < n; k++)
        printf(" %-16.10g", c[k] * scale);
    printf("\n");
}

static int tf_one(analysis_args *part)
{
    analysis_args a = *part;
    int rc;
    bs_model *m;
    bs_linear *l;
    bs_error err;
    double scale = NAN;
    if ((rc = analysis_build(&a, a.ov, a.n_ov, a.inputs, a.n_inputs, &m, &l)) != 0)
        goto done;
    if (a.scale && bs_model_eval(m, a.scale, &scale, &err)) {
        rc = analysis_fail(&err);
        goto done;
    }
    if (a.scale && !(isfinite(scale) && scale != 0)) {   /* 0: every coefficient 0 */
        rc = bs_cli_usage_error("tf: --scale %s: the scale is %g; it must be nonzero and "
                                "finite", a.scale, scale);
        goto done;
    }
    analysis_warn_nonlinear(l);
    int nx = bs_linear_state_count(l), ny = bs_linear_output_count(l);
    int *used = calloc((size_t)nx + 1, sizeof *used);
    if (!used) {
        rc = 1;
        goto done;
    }
    if (a.json) {
        analysis_json_head(stdout, &a, l);
        json_inputs(stdout, l);
        analysis_json_field(stdout, ", ", "scale", scale);
        printf(", \"transfer_functions\": [");
    } else {
        printf("%s%s%s: transfer functions from U\n", a.model, a.part ? ", part " : "",
               a.part ? a.part : "");
        print_inputs(stdout, l);
    }
    for (int o = 0; o < ny && rc == 0; o++) {
        double *num, *den;
        int n_num, n_den;
        if ((rc = bs_linear_tf(l, o, &num, &n_num, &den, &n_den, used, &err)) != 0) {
            rc = analysis_fail(&err);
            break;
        }
        double dc = den[n_den - 1] != 0 ? num[n_num - 1] / den[n_den - 1] : NAN;
        if (a.json) {
            printf("%s{\"output\": ", o ? ", " : "");
            bs_json_string(stdout, bs_linear_output_name(l, o));
            printf(", \"states\": [");
            for (int i = 0, first = 1; i < nx; i++)
                if (used[i]) {
                    printf(first ? "" : ", ");
                    first = 0;
                    bs_json_string(stdout, bs_linear_state_name(l, i));
                }
            printf("], \"num\": ");
            analysis_json_numbers(stdout, num, n_num);
            printf(", \"den\": ");
            analysis_json_numbers(stdout, den, n_den);
            if (a.scale) {
                for (int k = 0; k < n_num; k++)
                    num[k] *= scale;
                for (int k = 0; k < n_den; k++)
                    den[k] *= scale;
                printf(", \"num_scaled\": ");
                analysis_json_numbers(stdout, num, n_num);
                printf(", \"den_scaled\": ");
                analysis_json_numbers(stdout, den, n_den);
            }
            analysis_json_field(stdout, ", ", "dc_gain", dc);
            printf("}");
        } else {
            int width = n_num > n_den ? n_num : n_den;
            printf("\n%s / U, over the states", bs_linear_output_name(l, o));
            for (int i = 0; i < nx; i++)
                if (used[i])
                    printf(" %s", bs_linear_state_name(l, i));
            printf(":\n  %-5s", "");
            for (int k = width - 1; k >= 0; k--) {
                char power[16];
                snprintf(power, sizeof power, "s^%d", k);
                printf(" %-16s", power);
            }
            printf("\n");
            print_poly_row("num", num, n_num, width, 1.0);
            print_poly_row("den", den, n_den, width, 1.0);
            if (a.scale) {
                printf("  times %s = %.10g:\n", a.scale, scale);
                print_poly_row("num", num, n_num, width, scale);
                print_poly_row("den", den, n_den, width, scale);
            }
            printf("  DC gain %.10g\n", dc);
        }
        free(num);
        free(den);
    }
    if (a.json && rc == 0)
        printf("]}\n");
    free(used);
done:
    bs_linear_free(l);
    bs_model_free(m);
    return rc;
}

int bs_cmd_tf(int argc, char **argv)
{
    analysis_args a;
    int rc = analysis_parse(C_TF, argc, argv, &a);
    if (rc)
        return rc == 1 ? 0 : rc;
    return analysis_by_part(&a, tf_one);
}

/* ---- freqresp ------------------------------------------------------------------------ */

/* The default sweep: a decade either side of the modes' frequencies. */
static void default_range(const bs_linear *l, double *from, double *to)
{
    bs_modes *md;
    bs_error err;
    double lo = INFINITY, hi = 0;
    if (bs_linear_modes(l, &md, &err) == 0) {
        for (int i = 0; i < bs_modes_count(md); i++) {
            double w = bs_modes_get(md, i)->wn;
            if (w > 0)
                lo = fmin(lo, w), hi = fmax(hi, w);
        }
        bs_modes_free(md);
    }
    *from = isfinite(lo) ? lo / 10 : 0.1;
    *to = hi > 0 ? hi * 10 : 100;
}

static int steady(analysis_args *a)
{
    bs_model *m = bs_cli_load_with(a->model, a->swaps, a->n_swaps, a->ov, a->n_ov);
    if (!m)
        return 2;
    bs_phasor *src = NULL;
    bs_linear *l = NULL;
    bs_modes *md = NULL;
    bs_error err;
    bs_error_clear(&err);
    int n_src = 0, rc = bs_model_phasors(m, &src, &n_src, &err);
    const char *names[ANALYSIS_MAX_LIST];
    for (int i = 0; i < n_src && i < ANALYSIS_MAX_LIST; i++)
        names[i] = src[i].block;
    if (rc == 0 && n_src == 0)
        rc = bs_error_set(&err, BS_E_MODEL, a->model, 0, 0, "--steady: the model has no sine "
                          "source with a nonzero amplitude and frequency");
    if (rc == 0 && n_src > ANALYSIS_MAX_LIST)
        rc = bs_error_set(&err, BS_E_MODEL, a->model, 0, 0, "--steady: more than %d sine "
                          "sources", ANALYSIS_MAX_LIST);
    if (rc == 0)
        rc = bs_model_linearize(m, names, n_src, a->outputs, a->n_outputs, NULL, &l, &err);
    if (rc == 0 && a->n_states)
        rc = bs_linear_keep_states(l, a->states, a->n_states, &err);
    if (rc == 0)
        rc = bs_linear_reduce(l, &err);
    if (rc == 0 && bs_linear_modes(l, &md, &err) == 0)
        for (int i = 0; i < bs_modes_count(md); i++)
            if (bs_modes_get(md, i)->re >= 0) {
                fprintf(stderr, "warning: the root %.6g%+.6gj is not damped: the response "
                        "does not settle to this steady state\n", bs_modes_get(md, i)->re,
                        bs_modes_get(md, i)->im);
                break;
            }
    int ny = l ? bs_linear_output_count(l) : 0;
    double omega = 0, *amp = calloc(2 * ((size_t)ny + 1), sizeof *amp);
    double *phase = amp ? amp + ny + 1 : NULL;
    if (rc == 0)
        rc = amp ? bs_linear_steady(l, src, &omega, amp, phase, &err) : BS_E_NOMEM;
    if (rc) {
        rc = err.code ? analysis_fail(&err) : 1;
    } else if (a->json) {
        analysis_json_head(stdout, a, l);
        analysis_json_field(stdout, ", ", "omega", omega);
        analysis_json_field(stdout, ", ", "hz", omega / (2 * ANALYSIS_PI));
        printf(", \"sources\": [");
        for (int i = 0; i < n_src; i++) {
            printf("%s{\"block\": ", i ? ", " : "");
            bs_json_string(stdout, src[i].block);
            analysis_json_field(stdout, ", ", "amplitude", src[i].amplitude);
            analysis_json_field(stdout, ", ", "phase", src[i].phase);
            printf("}");
        }
        printf("], \"outputs\": {");
        for (int o = 0; o < ny; o++) {
            printf(o ? ", " : "");
            analysis_json_key(stdout, bs_linear_output_name(l, o));
            analysis_json_field(stdout, "{", "amplitude", amp[o]);
            analysis_json_field(stdout, ", ", "phase_rad", phase[o]);
            analysis_json_field(stdout, ", ", "phase_deg", phase[o] * 180 / ANALYSIS_PI);
            printf("}");
        }
        printf("}}\n");
    } else {
        printf("%s%s%s: steady response to the sine sources at %.10g rad/s (%.10g Hz)\n",
               a->model, a->part ? ", part " : "", a->part ? a->part : "", omega,
               omega / (2 * ANALYSIS_PI));
        for (int i = 0; i < n_src; i++)
            printf("  %-18s amplitude %-14.10g phase %.10g rad\n", src[i].block,
                   src[i].amplitude, src[i].phase);
        printf("\n  %-18s %-18s %-16s %s\n", "signal", "amplitude", "phase (rad)",
               "phase (deg)");
        for (int o = 0; o < ny; o++)
            printf("  %-18s %-18.10g %-16.10g %.6g\n", bs_linear_output_name(l, o), amp[o],
                   phase[o], phase[o] * 180 / ANALYSIS_PI);
        printf("  (y = amplitude sin(omega t + phase); biases and other sources ignored)\n");
    }
    free(amp);
    free(src);
    bs_modes_free(md);
    bs_linear_free(l);
    bs_model_free(m);
    return rc;
}

/* --plot: FILE.csv (or FILE) -> FILE.png and FILE.svg, as `blocksim plot`
   would draw it.  0 or exit status 1 after a message. */
static int plot_csv(const char *csv, const analysis_args *a, const bs_model *m)
{
    char base[4096], err[1024];
    size_t n = strlen(csv);
    if (n > 4 && strcmp(csv + n - 4, ".csv") == 0)
        n -= 4;
    snprintf(base, sizeof base, "%.*s", (int)n, csv);
    bs_plot_options o = bs_plot_defaults();
    o.freq_unit = a->rad_s ? BS_PLOT_RAD_S : BS_PLOT_HZ;
    double omega[64];
    char labels[64][64];
    int parts[64];
    bs_plot_mark marks[64];
    if (a->marks && m) {       /* those of the part the first output is in */
        bs_parts *p = NULL;
        bs_error err_parts;
        char first[600];
        snprintf(first, sizeof first, "%s", a->outputs[0]);
        first[strcspn(first, ".")] = 0;
        int b = bs_model_block_index(m, first);
        int part = b >= 0 && bs_model_parts(m, &p, &err_parts) == 0 ? bs_parts_of_block(p, b)
                                                                    : -1;
        bs_parts_free(p);
        int found = bs_cli_marks(m, omega, labels, parts, 64);
        for (int i = 0; i < found; i++)
            if (part < 0 || parts[i] < 0 || parts[i] == part)
                marks[o.n_marks++] = (bs_plot_mark){omega[i], labels[i], -1};
        o.marks = marks;
    }
    if (bs_plot_csv(csv, base, &o, err, sizeof err) == 0)
        return 0;
    fprintf(stderr, "blocksim: plot: %s\n", err);
    return 1;
}

static int freqresp_one(analysis_args *part)
{
    if (part->steady)
        return steady(part);
    analysis_args a = *part;
    int rc;
    bs_model *m;
    bs_linear *l;
    bs_error err;
    FILE *csv = NULL;
    bs_whole *whole = NULL;
    double *h = NULL, *last = NULL;
    if ((rc = analysis_build(&a, a.ov, a.n_ov, a.inputs, a.n_inputs, &m, &l)) != 0)
        goto done;
    analysis_warn_nonlinear(l);
    if ((rc = bs_linear_reduce(l, &err)) != 0) {
        rc = analysis_fail(&err);
        goto done;
    }
    int nu = bs_linear_input_count(l), ny = bs_linear_output_count(l), points = a.points;
    double from = a.from, to = a.to, def_from, def_to;
    default_range(l, &def_from, &def_to);
    if (a.given & O_AT)
        from = to = a.at, points = 1;
    if (!(a.given & (O_FROM | O_AT)))
        from = (a.given & O_TO) ? fmin(def_from, to / 100) : def_from;
    if (!(a.given & (O_TO | O_AT)))
        to = fmax(def_to, from * 100);
    if (!(from >= 0 && to >= from) || (points > 1 && to == from)) {
        rc = bs_cli_usage_error("freqresp: need 0 <= --from < --to (got %g, %g)", from, to);
        goto done;
    }
    h = malloc(2 * ((size_t)ny * nu + 1) * sizeof *h);
    last = calloc((size_t)ny + 1, sizeof *last);
    if (!h || !last) {
        rc = 1;
        goto done;
    }
    if (a.csv) {
        if (!(whole = bs_whole_open(a.csv))) {
            rc = 1;
            goto done;
        }
        csv = bs_whole_stream(whole);
    }
    /* with --csv the table goes to the file; the terminal gets its summary */
    int table = !a.json && !csv;
    if (csv) {
        fprintf(csv, "omega_rad_s,f_hz");
        for (int o = 0; o < ny; o++) {
            const char *name = bs_linear_output_name(l, o);
            fprintf(csv, ",%s_abs,%s_db,%s_phase_deg", name, name, name);
        }
        fprintf(csv, "\n");
    }
    if (a.json) {
        analysis_json_head(stdout, &a, l);
        json_inputs(stdout, l);
        printf(", \"outputs\": [");
        for (int o = 0; o < ny; o++) {
            printf(o ? ", " : "");
            bs_json_string(stdout, bs_linear_output_name(l, o));
        }
        printf("], \"points\": [");
    } else {
        printf("%s%s%s: frequency response G = Y / U\n", a.model, a.part ? ", part " : "",
               a.part ? a.part : "");
        print_inputs(stdout, l);
        analysis_print_states(stdout, l, "over the states");
    }
    if (table) {
        printf("\n  %-14s %-12s", "omega (rad/s)", "f (Hz)");
        for (int o = 0; o < ny; o++) {
            char head[64];
            snprintf(head, sizeof head, "|%s|", bs_linear_output_name(l, o));
            printf("  %-14.14s %-10s %-10s", head, "dB", "phase deg");
        }
        printf("\n");
    }
    for (int p = 0; p < points && rc == 0; p++) {
        double t = points > 1 ? (double)p / (points - 1) : 0;
        double w = from > 0 ? from * pow(to / from, t) : from + (to - from) * t;
        if ((rc = bs_linear_freqresp(l, w, h, &err)) != 0) {
            rc = analysis_fail(&err);
            break;
        }
        if (a.json)
            printf("%s{\"omega\": %.10g, \"hz\": %.10g, \"response\": {", p ? ", " : "", w,
                   w / (2 * ANALYSIS_PI));
        else if (table)
            printf("  %-14.8g %-12.8g", w, w / (2 * ANALYSIS_PI));
        if (csv)
            fprintf(csv, "%.17g,%.17g", w, w / (2 * ANALYSIS_PI));
        for (int o = 0; o < ny; o++) {
            double re = 0, im = 0;
            for (int i = 0; i < nu; i++)
                re += h[2 * (o * nu + i)], im += h[2 * (o * nu + i) + 1];
            double mag = hypot(re, im), db = 20 * log10(mag);
            double deg = atan2(im, re) * 180 / ANALYSIS_PI;
            if (p > 0) /* unwrap: the branch nearest the previous point */
                deg -= 360 * round((deg - last[o]) / 360);
            last[o] = deg;
            if (a.json) {
                printf(o ? ", " : "");
                analysis_json_key(stdout, bs_linear_output_name(l, o));
                analysis_json_field(stdout, "{", "re", re);
                analysis_json_field(stdout, ", ", "im", im);
                analysis_json_field(stdout, ", ", "magnitude", mag);
                analysis_json_field(stdout, ", ", "db", db);
                analysis_json_field(stdout, ", ", "phase_deg", deg);
                printf("}");
            } else if (table) {
                printf("  %-14.8g %-10.5g %-10.5g", mag, db, deg);
            }
            if (csv)
                fprintf(csv, ",%.17g,%.17g,%.17g", mag, db, deg);
        }
        if (csv)
            fprintf(csv, "\n");
        if (a.json)
            printf("}}");
        else if (table)
            printf("\n");
    }
    if (a.json && rc == 0)
        printf("]}\n");
    else if (csv && rc == 0)
        printf("  %d frequencies from %g to %g rad/s written to %s\n", points, from, to, a.csv);
done:
    if (whole && bs_whole_commit(whole, rc == 0) != 0 && rc == 0)
        rc = 1;
    if (csv && rc == 0 && (a.given & O_PLOT))
        rc = plot_csv(a.csv, &a, m);
    free(h);
    free(last);
    bs_linear_free(l);
    bs_model_free(m);
    return rc;
}

int bs_cmd_freqresp(int argc, char **argv)
{
    analysis_args a;
    int rc = analysis_parse(C_FREQRESP, argc, argv, &a);
    if (rc)
        return rc == 1 ? 0 : rc;
    return analysis_by_part(&a, freqresp_one);
}
