/*
 * test_jacobian.c -- Newton's linear solvers (simulation.linear_solver)
 * and the Jacobian's structure from the diagram.
 *
 * The model: a chain of 60 masses (120 states, so `auto` leaves the dense
 * solver) written block by block as bench/gen_chain.c writes it, optionally
 * with a hardening cubic spring on the first mass (a product block:
 * nonlinear, so its partial is found by difference quotients).  Every
 * solver must give the dense solver's response within the tolerances the
 * model asks for (rtol 1e-6, atol 1e-9 per step; over the 500 samples of
 * 5 s the solvers stay within 20 rtol of the response's size plus 10 atol
 * of each other -- band and KLU differ from dense by 3e-10 on a response
 * of 5e-3, GMRES by 2e-8), and the counters say what was done: the structure's
 * nonzeros, no evaluations for an exact Jacobian, a few colours for the
 * one nonlinear column.
 */
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "util.h"

#define MASSES 60

/* Write the chain with `solver` as its linear_solver (NULL: none given);
   returns the path (static).  scrambled: the integrators come last in the
   file, the velocities in order and then the positions backwards, so the
   state order v1 .. vN, xN .. x1 is not banded (reverse Cuthill-McKee
   makes it so). */
static const char *write_chain_in(const char *solver, int cubic, int scrambled)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/jacobian_chain_%s_%d_%d.yaml", bs_test_tmpdir,
             solver ? solver : "default", cubic, scrambled);
    FILE *f = fopen(path, "w");
    if (!f)
        return path;
    fprintf(f, "parameters: {m: 1, k: 400, c: 0.4, F0: 1, w: 5, kc: 4e6}\n"
               "simulation:\n  stop: 5\n  output_interval: 0.01\n  rtol: 1e-6\n"
               "  atol: 1e-9\n");
    if (solver)
        fprintf(f, "  linear_solver: %s\n", solver);
    fprintf(f, "blocks:\n  force: {type: sine, amplitude: F0, frequency: w}\n"
               "  record: {type: scope, inputs: 3}\n");
    if (cubic)
        fprintf(f, "  cube: {type: product, ops: \"***\"}\n  cubic: {type: gain, gain: kc}\n");
    for (int i = 1; i <= MASSES; i++) {
        fprintf(f, "  forces%d: {type: sum, signs: \"--%s%s%s\"}\n", i, i < MASSES ? "++" : "",
                i == 1 ? "+" : "", i == 1 && cubic ? "-" : "");
        fprintf(f, "  accel%d: {type: gain, gain: 1/m}\n", i);
        if (!scrambled)
            fprintf(f, "  v%d: {type: integrator}\n  x%d: {type: integrator}\n", i, i);
        if (i > 1)
            fprintf(f, "  stretch%d: {type: sum, signs: \"+-\"}\n"
                       "  rate%d: {type: sum, signs: \"+-\"}\n", i, i);
        fprintf(f, "  spring%d: {type: gain, gain: k}\n  damper%d: {type: gain, gain: c}\n", i,
                i);
    }
    for (int i = 1; scrambled && i <= MASSES; i++)
        fprintf(f, "  v%d: {type: integrator}\n", i);
    for (int i = MASSES; scrambled && i >= 1; i--)
        fprintf(f, "  x%d: {type: integrator}\n", i);
    fprintf(f, "connections:\n  - {from: force, to: forces1.%d}\n", MASSES > 1 ? 5 : 3);
    fprintf(f, "  - {from: x1, to: record.1}\n  - {from: x%d, to: record.2}\n"
               "  - {from: x%d, to: record.3}\n", MASSES / 2, MASSES);
    if (cubic)
        fprintf(f, "  - {from: x1, to: [cube.1, cube.2, cube.3]}\n"
                   "  - {from: cube, to: cubic}\n  - {from: cubic, to: forces1.6}\n");
    for (int i = 1; i <= MASSES; i++) {
        fprintf(f, "  - {from: forces%d, to: accel%d}\n  - {from: accel%d, to: v%d}\n", i, i,
                i, i);
        if (i == 1) {
            fprintf(f, "  - {from: v1, to: [x1, damper1, rate2.2]}\n"
                       "  - {from: x1, to: [spring1, stretch2.2]}\n");
        } else {
            fprintf(f, "  - {from: v%d, to: [x%d, rate%d.1%s", i, i, i, i < MASSES ? "" : "]}\n");
            if (i < MASSES)
                fprintf(f, ", rate%d.2]}\n", i + 1);
            fprintf(f, "  - {from: x%d, to: [stretch%d.1%s", i, i, i < MASSES ? "" : "]}\n");
            if (i < MASSES)
                fprintf(f, ", stretch%d.2]}\n", i + 1);
            fprintf(f, "  - {from: stretch%d, to: spring%d}\n  - {from: rate%d, to: damper%d}\n",
                    i, i, i, i);
        }
        fprintf(f, "  - {from: spring%d, to: forces%d.1}\n  - {from: damper%d, to: forces%d.2}\n",
                i, i, i, i);
        if (i > 1)
            fprintf(f, "  - {from: spring%d, to: forces%d.3}\n"
                       "  - {from: damper%d, to: forces%d.4}\n", i, i - 1, i, i - 1);
    }
    fclose(f);
    return path;
}

static const char *write_chain(const char *solver, int cubic)
{
    return write_chain_in(solver, cubic, 0);
}

/* Run the chain with `solver`; NULL on failure (a test failure too). */
static bs_results *run_chain_in(const char *solver, int cubic, int scrambled)
{
    bs_error err;
    const char *path = write_chain_in(solver, cubic, scrambled);
    bs_model *m = bs_model_load(path, NULL, 0, &err);
    if (!m) {
        char msg[2048];
        bs_error_format(&err, msg, sizeof msg);
        bs_test_fail(__FILE__, __LINE__, "%s", msg);
        return NULL;
    }
    bs_run_options opt = bs_run_defaults();
    opt.out_dir = NULL;
    bs_results *r = NULL;
    if (bs_model_run(m, &opt, &r, &err) != 0) {
        char msg[2048];
        bs_error_format(&err, msg, sizeof msg);
        bs_test_fail(__FILE__, __LINE__, "%s: %s", solver ? solver : "auto", msg);
        bs_results_free(r);
        r = NULL;
    }
    bs_model_free(m);
    return r;
}

static bs_results *run_chain(const char *solver, int cubic)
{
    return run_chain_in(solver, cubic, 0);
}

/* The largest |a - b| over the recorded samples, against the largest |a|. */
static void compare_records(const bs_results *a, const bs_results *b, const char *what)
{
    const bs_table *ta = bs_results_find_table(a, "record");
    const bs_table *tb = bs_results_find_table(b, "record");
    CHECK(ta && tb);
    if (!ta || !tb)
        return;
    CHECK(bs_table_rows(ta) == 501 && bs_table_rows(tb) == 501);
    const double *va = bs_table_data(ta), *vb = bs_table_data(tb);
    double diff = 0, size = 0;
    for (long r = 0; r < bs_table_rows(ta) && r < bs_table_rows(tb); r++)
        for (int c = 1; c < 4; c++) {
            diff = fmax(diff, fabs(va[4 * r + c] - vb[4 * r + c]));
            size = fmax(size, fabs(va[4 * r + c]));
        }
    if (!(size > 1e-4 && diff <= 20 * 1e-6 * size + 10 * 1e-9))
        bs_test_fail(__FILE__, __LINE__, "%s: differs from dense by %g (response size %g)",
                     what, diff, size);
}

/* Structural nonzeros of the chain: per mass its v row (itself, x, and
   the neighbours' v and x: 6, 4 at the ends) and its x row (v and the
   kept diagonal: 2). */
static long chain_nonzeros(void)
{
    return 6L * MASSES - 4 + 2L * MASSES;
}

void test_jacobian_solvers_agree(void)
{
    static const char *const solvers[] = {"band", "klu", "gmres"};
    for (int cubic = 0; cubic <= 1; cubic++) {
        bs_results *dense = run_chain("dense", cubic);
        if (!dense)
            return;
        const bs_solver_stats *sd = bs_results_stats(dense);
        CHECK_STR(sd->linear_solver, "dense");
        CHECK(sd->jacobian_colours == 2 * MASSES);
        CHECK(sd->jacobian_nonzeros == chain_nonzeros());
        for (int k = 0; k < 3; k++) {
            bs_results *r = run_chain(solvers[k], cubic);
            if (!r)
                continue;
            const bs_solver_stats *st = bs_results_stats(r);
            char what[64];
            snprintf(what, sizeof what, "%s%s", solvers[k], cubic ? " (cubic)" : "");
            CHECK_STR(st->linear_solver, solvers[k]);
            CHECK(st->jacobian_nonzeros == chain_nonzeros());
            compare_records(r, dense, what);
            if (k < 2) {
                /* exact: no evaluation; with the cubic only x1's column is
                   differenced: one colour, one evaluation per Jacobian */
                CHECK(st->jacobian_colours == cubic);
                CHECK(st->rhs_evals_jacobian == (cubic ? st->jacobian_evals : 0));
                CHECK(st->jacobian_evals > 0);
            }
            bs_results_free(r);
        }
        bs_results_free(dense);
    }
}

/* auto: band for the banded chain (its counters those of band itself);
   dense for a model below 100 states. */
void test_jacobian_auto(void)
{
    bs_results *a = run_chain(NULL, 1), *b = run_chain("band", 1);
    if (a && b) {
        const bs_solver_stats *sa = bs_results_stats(a), *sb = bs_results_stats(b);
        CHECK_STR(sa->linear_solver, "band");
        CHECK(sa->steps == sb->steps && sa->nonlinear_iters == sb->nonlinear_iters &&
              sa->rhs_evals == sb->rhs_evals && sa->last_step == sb->last_step);
    }
    bs_results_free(a);
    bs_results_free(b);
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/blocks_mass_spring.yaml", NULL, "jac_auto", &r) == 0);
    if (r) {
        CHECK_STR(bs_results_stats(r)->linear_solver, "dense");
        CHECK(bs_results_stats(r)->jacobian_colours == 2);
    }
    bs_results_free(r);
}

/* Two differenced columns that share a row take two colours, one
   evaluation each per Jacobian (tests/models/jacobian_two_columns.yaml). */
void test_jacobian_colours(void)
{
    bs_results *r = NULL;
    CHECK(bs_test_run("tests/models/jacobian_two_columns.yaml", NULL, "jac_colours", &r) == 0);
    if (r) {
        const bs_solver_stats *st = bs_results_stats(r);
        CHECK_STR(st->linear_solver, "klu");
        CHECK(st->jacobian_colours == 2);
        CHECK(st->jacobian_evals > 0 && st->rhs_evals_jacobian == 2 * st->jacobian_evals);
    }
    bs_results_free(r);
}

/* The CLI reports the solver (--stats, --json). */
void test_jacobian_cli(void)
{
    char args[1400];
    snprintf(args, sizeof args, "run '%s' --stats --out '%s/jac_cli'", write_chain("klu", 1),
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "jac_cli") == 0);
    const char *out = bs_test_text("jac_cli", "out");
    CHECK(strstr(out, "  linear solver              klu\n") != NULL);
    CHECK(strstr(out, "  Jacobian nonzeros          476\n") != NULL);
    CHECK(strstr(out, "difference quotients, 1 evaluation each") != NULL);
    snprintf(args, sizeof args, "run '%s' --json --out '%s/jac_cli'", write_chain("band", 0),
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "jac_json") == 0);
    out = bs_test_text("jac_json", "out");
    CHECK(strstr(out, "\"linear_solver\": \"band\", \"jacobian_nonzeros\": 476, "
                      "\"jacobian_colours\": 0}") != NULL);
}

/* States in an order that is not banded: auto reorders them (reverse
   Cuthill-McKee) into a band, and band, KLU and GMRES still agree with
   dense in the natural order. */
void test_jacobian_reordered(void)
{
    bs_results *dense = run_chain("dense", 1);
    static const char *const solvers[] = {NULL, "band", "klu", "gmres"};
    static const char *const used[] = {"band (reordered)", "band (reordered)", "klu", "gmres"};
    for (int k = 0; dense && k < 4; k++) {
        bs_results *r = run_chain_in(solvers[k], 1, 1);
        if (!r)
            continue;
        CHECK_STR(bs_results_stats(r)->linear_solver, used[k]);
        CHECK(bs_results_stats(r)->jacobian_nonzeros == chain_nonzeros());
        compare_records(r, dense, used[k]);
        bs_results_free(r);
    }
    bs_results_free(dense);
}
