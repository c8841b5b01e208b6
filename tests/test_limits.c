/*
 * test_limits.c -- every bad input is refused by name: through the CLI
 * every bad model exits 2 with a message that starts with its position;
 * every block type builds from its defaults (no block can fail without
 * saying why); sizes over the memory budget are model errors that say
 * how much and which setting raises it; what is not a regular file is
 * refused as such.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "blocksim/block.h"
#include "test.h"
#include "util.h"

/* Every file of tests/bad through `blocksim check` (a swap file, which
   names its base model on a "# base:" line, through `check BASE --with
   FILE`): exit 2, and the first line of stderr names a file of tests/bad
   (the mistake may be in a file it includes) -- never an empty message. */
void test_limits_every_bad_model_says_why(void)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/tests/bad", bs_test_srcdir);
    DIR *d = opendir(dir);
    CHECK(d != NULL);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) {
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0)
            continue;
        char args[2600], path[1300], line[1024], base[1024] = "";
        const char *want = "tests/bad/";
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *f = fopen(path, "r");
        for (int k = 0; f && k < 3 && fgets(line, sizeof line, f); k++)
            if (strncmp(line, "# base: ", 8) == 0)
                snprintf(base, sizeof base, "%.*s", (int)strcspn(line + 8, "\n"), line + 8);
        if (f)
            fclose(f);
        if (base[0])
            snprintf(args, sizeof args, "check %s --with tests/bad/%s", base, e->d_name);
        else
            snprintf(args, sizeof args, "check tests/bad/%s", e->d_name);
        int rc = bs_test_cli(args, "limits_bad");
        const char *err = bs_test_text("limits_bad", "err");
        /* "FILE.yaml:..." with FILE in tests/bad (or the base a swap edits) */
        const char *colon = strstr(err, ".yaml:");
        int placed = colon && (strncmp(err, want, strlen(want)) == 0 ||
                               (base[0] && strncmp(err, base, strlen(base)) == 0)) &&
                     !memchr(err, ' ', (size_t)(colon - err));
        if (rc != 2 || !placed || strlen(colon) < 10)
            bs_test_fail(__FILE__, __LINE__, "%s: exit %d, stderr \"%.200s\"", e->d_name, rc,
                         err);
        n++;
    }
    if (d)
        closedir(d);
    CHECK(n >= 40);
}

/* Every block type whose parameters all have defaults builds alone, its
   inputs driven by constants, or is refused at the block with a reason;
   one that needs a parameter says which. */
void test_limits_every_block_type_from_defaults(void)
{
    int built = 0;
    for (int i = 0; bs_block_types[i]; i++) {
        const bs_block_type *t = bs_block_types[i];
        int required = 0;
        for (const bs_param_spec *p = t->params; p && p->name; p++)
            required |= p->required;
        bs_error err;
        bs_diagram *d = bs_diagram_new("defaults");
        CHECK(bs_diagram_add_block(d, "b", t->name, &err) == 0);
        bs_model *m = bs_model_build(d, NULL, 0, &err);
        if (!m && strstr(err.message, "is not connected")) {
            /* drive every input: constants of width 1 while one is missing */
            for (int k = 1; k <= 8 && !m && strstr(err.message, "is not connected"); k++) {
                char name[16], to[32];
                snprintf(name, sizeof name, "c%d", k);
                snprintf(to, sizeof to, "b.%d", k);
                bs_diagram_add_block(d, name, "constant", &err);
                bs_diagram_connect(d, name, to, &err);
                m = bs_model_build(d, NULL, 0, &err);
            }
        }
        if (required) {
            CHECK(m == NULL);
            if (!m && !strstr(err.message, "missing required parameter"))
                bs_test_fail(__FILE__, __LINE__, "%s: \"%s\"", t->name, err.message);
        } else if (!m && !strstr(err.message, "block 'b' (")) {
            /* a default that cannot work alone (a demux splitting one value in
               two) is refused, at the block, with its reason */
            bs_test_fail(__FILE__, __LINE__, "%s from its defaults: \"%s\"", t->name,
                         err.message);
        } else if (m) {
            built++;
        }
        CHECK(m != NULL || err.message[0] != 0);   /* never a failure without words */
        bs_model_free(m);
        bs_diagram_free(d);
    }
    CHECK(built >= 10);
}

/* A transfer function of order 20 000 (a 60 KB file) would need a 6 GB
   dense Jacobian: refused before anything is allocated, at the block,
   with the size, the limit and a way out; nothing is written. */
void test_limits_dense_jacobian(void)
{
    char path[1024], out[1100];
    snprintf(path, sizeof path, "%s/limits_tf.yaml", bs_test_tmpdir);
    snprintf(out, sizeof out, "%s/limits_tf", bs_test_tmpdir);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("blocks:\n  u: {type: step}\n  tf:\n    type: transfer_function\n    num: [1]\n"
          "    den: [1", f);
    for (int i = 0; i < 20000; i++)
        fputs(", 1", f);
    /* dense asked for: auto would take KLU for this arrow-shaped Jacobian */
    fputs("]\n  sc: {type: scope}\nconnections:\n  - {from: u, to: tf}\n"
          "  - {from: tf, to: sc}\nsimulation: {linear_solver: dense}\n", f);
    fclose(f);
    char args[2400];
    snprintf(args, sizeof args, "run '%s' --out '%s'", path, out);
    CHECK(bs_test_cli(args, "limits_tf") == 2);
    const char *err = bs_test_text("limits_tf", "err");
    /* 2 matrices x 20000^2 x 8 bytes = 5.96 GiB */
    CHECK(strstr(err, ":3:3: block 'tf' (transfer_function): the dense Jacobian of the "
                      "model's 20000 states") != NULL);
    CHECK(strstr(err, "would need 5.96 GiB") != NULL);
    CHECK(strstr(err, "simulation.memory_limit (4.00 GiB)") != NULL);
    CHECK(strstr(err, "simulation.method: adams") != NULL);
    struct stat st;
    char csv[1200];
    snprintf(csv, sizeof csv, "%s/sc.csv", out);
    CHECK(stat(csv, &st) != 0);
}

/* Within the budget but past what the process may map (ulimit -v 100 MB):
   the 137 MiB dense Jacobian of an order-3000 transfer function is an
   "out of memory" at the block with the solver that needs none of it,
   exit 1, nothing written -- SUNDIALS itself writes through the NULL of
   a failed allocation, so the run asks the C library first.  Not under
   AddressSanitizer, whose shadow memory needs terabytes of addresses. */
void test_limits_out_of_address_space(void)
{
    if (SANITIZED) {
        printf("    (not run: AddressSanitizer cannot run under ulimit -v)\n");
        return;
    }
    char path[1024], out[1100];
    snprintf(path, sizeof path, "%s/limits_as.yaml", bs_test_tmpdir);
    snprintf(out, sizeof out, "%s/limits_as", bs_test_tmpdir);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("simulation: {stop: 0.01, linear_solver: dense}\nblocks:\n  u: {type: step}\n"
          "  tf:\n    type: transfer_function\n    num: [1]\n    den: [1", f);
    for (int i = 0; i < 3000; i++)
        fputs(i == 2999 ? ", 1" : ", 0", f);
    fputs("]\n  sc: {type: scope}\nconnections:\n  - {from: u, to: tf}\n"
          "  - {from: tf, to: sc}\n", f);
    fclose(f);
    char cmd[4000];
    snprintf(cmd, sizeof cmd, "ulimit -v 100000 && '%s' run '%s' --out '%s' >/dev/null "
             "2>'%s/limits_as.err'", bs_test_blocksim, path, out, bs_test_tmpdir);
    int st = system(cmd);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 1);
    const char *err = bs_test_text("limits_as", "err");
    CHECK(strstr(err, ":4:3: block 'tf' (transfer_function): out of memory: the dense Jacobian "
                      "of the model's 3000 states (3000 of them its own) needs 137.33 MiB; set "
                      "simulation.linear_solver: klu (its Jacobian has 6000 nonzeros, not "
                      "9000000)") != NULL);
    DIR *d = opendir(out);                      /* no file in it */
    int files = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        files += e->d_name[0] != '.';
    if (d)
        closedir(d);
    CHECK(files == 0);
    /* and with KLU, as the message says, it runs in the same limit */
    snprintf(cmd, sizeof cmd, "sed -i 's/linear_solver: dense/linear_solver: klu/' '%s' && "
             "ulimit -v 100000 && '%s' run '%s' --out '%s' >/dev/null 2>&1", path,
             bs_test_blocksim, path, out);
    st = system(cmd);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
}

/* A model file over 1 GiB (a sparse file: no disk is used) is refused
   before a byte is read, for the model and for a subsystem's file, at
   the line that names it; exit 2. */
void test_limits_file_size(void)
{
    char big[1024], top[1100], args[2400];
    snprintf(big, sizeof big, "%s/limits_big.yaml", bs_test_tmpdir);
    FILE *f = fopen(big, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    CHECK(ftruncate(fileno(f), ((off_t)1 << 30) + 1) == 0);
    fclose(f);
    snprintf(args, sizeof args, "check '%s'", big);
    CHECK(bs_test_cli(args, "limits_big") == 2);
    CHECK(strstr(bs_test_text("limits_big", "err"),
                 "limits_big.yaml: is 1.0 GiB: model files are limited to 1 GiB") != NULL);
    snprintf(top, sizeof top, "%s/limits_big_top.yaml", bs_test_tmpdir);
    f = fopen(top, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("blocks:\n  c: {type: constant}\n  sub: {type: subsystem, file: limits_big.yaml}\n"
          "connections:\n  - {from: c, to: sub}\n", f);
    fclose(f);
    snprintf(args, sizeof args, "check '%s'", top);
    CHECK(bs_test_cli(args, "limits_big_sub") == 2);
    const char *err = bs_test_text("limits_big_sub", "err");
    CHECK(strstr(err, "limits_big_top.yaml:3:") != NULL);
    CHECK(strstr(err, "model files are limited to 1 GiB") != NULL);
    unlink(big);
}

/* A directory and a pipe are not model files: said so, exit 2. */
void test_limits_not_a_file(void)
{
    char args[2200], fifo[1024];
    snprintf(args, sizeof args, "check '%s'", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "limits_dir") == 2);
    CHECK(strstr(bs_test_text("limits_dir", "err"), "is a directory, not a model file") != NULL);
    snprintf(fifo, sizeof fifo, "%s/limits.fifo", bs_test_tmpdir);
    CHECK(mkfifo(fifo, 0600) == 0);
    snprintf(args, sizeof args, "check '%s'", fifo);
    CHECK(bs_test_cli(args, "limits_fifo") == 2);      /* and it does not block */
    CHECK(strstr(bs_test_text("limits_fifo", "err"), "is not a regular file (a pipe)") != NULL);
    unlink(fifo);
}
