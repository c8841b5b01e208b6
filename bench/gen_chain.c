/*
 * gen_chain.c -- write the YAML diagram of a chain of N mass-spring-dampers.
 *
 *   gen_chain N [FILE]        (no FILE, or "-": standard output)
 *
 * The chain: N equal masses in a line, the first tied to a wall at the left
 * by a spring k and a damper c, each neighbour pair joined by the same
 * spring and damper, the right end free.  A sine force F0 sin(w t) pushes
 * the first mass; everything starts at rest.  With x0 = 0 (the wall):
 *
 *   m v_i' = -k (x_i - x_{i-1}) - c (v_i - v_{i-1})
 *            + k (x_{i+1} - x_i) + c (v_{i+1} - v_i)    [last two: i < N]
 *            + F0 sin(w t)                               [i = 1 only]
 *   x_i' = v_i
 *
 * It is written block by block, as a student would draw it: per spring a
 * sum for its stretch (x_i - x_{i-1}) and a gain k; per damper a sum for
 * its rate and a gain c (the wall's spring and damper read x_1 and v_1
 * directly); per mass a sum of the forces on it, a gain 1/m and two
 * integrators (v_i, then x_i).  So the right-hand side costs O(N) block
 * calls, not the O(N^2) of one matrix gain.  The integrators come in file
 * order v_1, x_1, v_2, x_2, ... which is the state order the engine uses;
 * bench/bench.c's hand-written right-hand side follows the same order and
 * the same arithmetic.  No scope or PSD: the benchmark times the solver
 * and the blocks, not file writing.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Physical values and solver settings.  bench/bench.c repeats the solver
   settings for the hand-written side: change both together. */
static const char header[] =
    "parameters:\n"
    "  m: 1          # kg, every mass\n"
    "  k: 400        # N/m, every spring\n"
    "  c: 0.4        # N s/m, every damper\n"
    "  F0: 1         # N, force amplitude at mass 1\n"
    "  w: 5          # rad/s, force frequency\n"
    "simulation:\n"
    "  stop: 10\n"
    "  output_interval: 0.01\n"
    "  rtol: 1e-6\n"
    "  atol: 1e-9\n";

static void write_blocks(FILE *f, long n)
{
    fprintf(f, "blocks:\n");
    fprintf(f, "  force: {type: sine, amplitude: F0, frequency: w}\n");
    for (long i = 1; i <= n; i++) {
        fprintf(f, "  # mass %ld: m v%ld' = -spring%ld - damper%ld", i, i, i, i);
        if (i < n)
            fprintf(f, " + spring%ld + damper%ld", i + 1, i + 1);
        fprintf(f, "%s\n", i == 1 ? " + force" : "");
        fprintf(f, "  forces%ld: {type: sum, signs: \"--%s%s\"}\n", i, i < n ? "++" : "",
                i == 1 ? "+" : "");
        fprintf(f, "  accel%ld: {type: gain, gain: 1/m}\n", i);
        fprintf(f, "  v%ld: {type: integrator, x0: 0}\n", i);
        fprintf(f, "  x%ld: {type: integrator, x0: 0}\n", i);
        if (i > 1) {
            fprintf(f, "  stretch%ld: {type: sum, signs: \"+-\"}   # x%ld - x%ld\n", i, i,
                    i - 1);
            fprintf(f, "  rate%ld: {type: sum, signs: \"+-\"}      # v%ld - v%ld\n", i, i,
                    i - 1);
        }
        fprintf(f, "  spring%ld: {type: gain, gain: k}\n", i);
        fprintf(f, "  damper%ld: {type: gain, gain: c}\n", i);
    }
}

static void write_connections(FILE *f, long n)
{
    fprintf(f, "connections:\n");
    fprintf(f, "  - {from: force, to: forces1.%d}\n", n > 1 ? 5 : 3);
    for (long i = 1; i <= n; i++) {
        fprintf(f, "  - {from: forces%ld, to: accel%ld}\n", i, i);
        fprintf(f, "  - {from: accel%ld, to: v%ld}\n", i, i);
        /* v_i and x_i feed their own spring/damper (the wall's directly,
           the others through the stretch and rate sums) and the next ones */
        if (i == 1) {
            fprintf(f, "  - {from: v1, to: [x1, damper1%s]}\n", n > 1 ? ", rate2.2" : "");
            fprintf(f, "  - {from: x1, to: [spring1%s]}\n", n > 1 ? ", stretch2.2" : "");
        } else {
            fprintf(f, "  - {from: v%ld, to: [x%ld, rate%ld.1", i, i, i);
            if (i < n)
                fprintf(f, ", rate%ld.2", i + 1);
            fprintf(f, "]}\n");
            fprintf(f, "  - {from: x%ld, to: [stretch%ld.1", i, i);
            if (i < n)
                fprintf(f, ", stretch%ld.2", i + 1);
            fprintf(f, "]}\n");
            fprintf(f, "  - {from: stretch%ld, to: spring%ld}\n", i, i);
            fprintf(f, "  - {from: rate%ld, to: damper%ld}\n", i, i);
        }
        /* the forces on mass i: its own spring and damper pull back, the
           next ones (i < N) push */
        fprintf(f, "  - {from: spring%ld, to: forces%ld.1}\n", i, i);
        fprintf(f, "  - {from: damper%ld, to: forces%ld.2}\n", i, i);
        if (i > 1) {
            fprintf(f, "  - {from: spring%ld, to: forces%ld.3}\n", i, i - 1);
            fprintf(f, "  - {from: damper%ld, to: forces%ld.4}\n", i, i - 1);
        }
    }
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: gen_chain N [FILE]\n");
        return 2;
    }
    char *end;
    long n = strtol(argv[1], &end, 10);
    if (*end != '\0' || n < 1 || n > 1000000) {
        fprintf(stderr, "gen_chain: N must be a whole number from 1 to 1000000, not '%s'\n",
                argv[1]);
        return 2;
    }
    const char *path = argc == 3 ? argv[2] : "-";
    FILE *f = strcmp(path, "-") == 0 ? stdout : fopen(path, "w");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "title: chain of %ld mass-spring-dampers (written by bench/gen_chain)\n", n);
    fprintf(f, "description: >\n"
               "  %ld equal masses in a line, the first tied to a wall by a spring and a\n"
               "  damper, neighbours joined by the same; a sine force on mass 1; from rest.\n",
            n);
    fputs(header, f);
    write_blocks(f, n);
    write_connections(f, n);
    if (ferror(f) | (f != stdout ? fclose(f) : fflush(f))) {
        perror(path);
        return 1;
    }
    return 0;
}
