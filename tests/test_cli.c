/*
 * test_cli.c -- the blocksim program itself: exit statuses, messages on
 * stderr, --help/--version, `blocks` (--json: test_cli_run.c; Ctrl-C:
 * test_cli_signals.c).
 */
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "blocksim/block.h"
#include "test.h"
#include "util.h"

/* First line of tmpdir/tag.ext, or "" */
static const char *first_line(const char *tag, const char *ext)
{
    static char line[4096];
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.%s", bs_test_tmpdir, tag, ext);
    line[0] = 0;
    FILE *f = fopen(path, "r");
    if (f) {
        if (!fgets(line, sizeof line, f))
            line[0] = 0;
        fclose(f);
    }
    line[strcspn(line, "\n")] = 0;
    return line;
}

static int file_contains(const char *path, const char *needle)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = 0;
    fclose(f);
    return strstr(buf, needle) != NULL;
}

void test_cli_exit_codes(void)
{
    CHECK(bs_test_cli("--version", "version") == 0);
    CHECK_STR(first_line("version", "out"), "blocksim " BS_VERSION);
    CHECK(bs_test_cli("--help", "help") == 0);
    CHECK(bs_test_cli("", "noargs") == 2);
    CHECK(bs_test_cli("frobnicate", "unknown") == 2);
    CHECK(bs_test_cli("run", "nomodel") == 2);
    CHECK(bs_test_cli("run models/example.yaml --bogus", "bogus") == 2);
    CHECK(bs_test_cli("run models/example.yaml -p k", "badp") == 2);
    CHECK(bs_test_cli("run tests/bad/unknown_param.yaml", "badmodel") == 2);
    CHECK_STR(first_line("badmodel", "err"),
              "tests/bad/unknown_param.yaml:5:5: block 'road' (sine): unknown key 'amplitde' "
              "(did you mean 'amplitude'?)");
    CHECK(bs_test_cli("run no/such/model.yaml", "missing") == 2);
    CHECK_STR(first_line("missing", "err"), "no/such/model.yaml: cannot open: No such file or directory");
    CHECK(bs_test_cli("check models/example.yaml", "check") == 0);
    CHECK_STR(first_line("check", "out"), "models/example.yaml: ok");
}

/* The first word of every line of tmpdir/tag.out: the names `blocks`
   lists (at most 64, in a static table). */
static int listed_names(const char *tag, char names[64][64])
{
    char path[1024], line[1024];
    snprintf(path, sizeof path, "%s/%s.out", bs_test_tmpdir, tag);
    FILE *f = fopen(path, "r");
    int n = 0;
    while (f && n < 64 && fgets(line, sizeof line, f))
        if (strncmp(line, "    ", 4) != 0 &&        /* not a description's second line */
            sscanf(line, "%63s", names[n]) == 1)
            n++;
    if (f)
        fclose(f);
    return n;
}

/* `blocks` lists every registered type once, by its exact name (a
   substring would let "demux" stand for "mux"), and every type the
   README's table names is there; `blocks TYPE` lists the type's
   parameters, each by name, in the schema's order. */
void test_cli_blocks(void)
{
    CHECK(bs_test_cli("blocks", "blocks") == 0);
    char names[64][64];
    int n = listed_names("blocks", names), registered = 0;
    while (bs_block_types[registered])
        registered++;
    /* the registry, then the diagram's own structure: subsystem, inport, outport */
    static const char *const structure[] = {"diagram", "subsystem", "inport", "outport"};
    CHECK(n == registered + 4);
    for (int i = 0; i < n; i++) {
        if (i < registered)
            CHECK(bs_find_block_type(names[i]) != NULL);
        else
            CHECK_STR(names[i], structure[i - registered]);   /* "diagram structure (...)" */
        for (int j = 0; j < i; j++)
            CHECK(strcmp(names[i], names[j]) != 0);
    }
    const char *types[] = {"constant", "step", "sine", "clock", "gain", "sum", "product",
                           "integrator", "transfer_function", "state_space", "mux", "demux",
                           "scope", "psd"};
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
        int found = 0;
        for (int i = 0; i < n; i++)
            found += strcmp(names[i], types[t]) == 0;
        if (found != 1)
            bs_test_fail(__FILE__, __LINE__, "'%s' is listed %d times", types[t], found);
    }
    static const char *const described[] = {"sine", "transfer_function", "psd"};
    for (size_t d = 0; d < sizeof described / sizeof described[0]; d++) {
        char args[64];
        snprintf(args, sizeof args, "blocks %s", described[d]);
        CHECK(bs_test_cli(args, "blocks_type") == 0);
        const bs_block_type *type = bs_find_block_type(described[d]);
        int k = listed_names("blocks_type", names), p = 0;
        /* "TYPE: summary", "parameters:", then one line per parameter */
        CHECK(k >= 2 && strcmp(names[1], "parameters:") == 0);
        for (; type && type->params[p].name; p++)
            CHECK_STR(p + 2 < k ? names[p + 2] : NULL, type->params[p].name);
        CHECK(k == p + 2);
    }
    /* a parameter with a fixed set of values lists them */
    CHECK(bs_test_cli("blocks psd", "blocks_psd") == 0);
    CHECK(strstr(bs_test_text("blocks_psd", "out"),
                 "\n  window           text       rectangular    rectangular, hann, hamming or "
                 "blackman\n                                             one of: "
                 "rectangular|hann|hamming|blackman\n") != NULL);
    CHECK(bs_test_cli("blocks sine", "sine") == 0);
    CHECK(strstr(bs_test_text("sine", "out"), "\n  amplitude        number     1  ") != NULL);
    CHECK(bs_test_cli("blocks sinus", "sinus") == 2);
    CHECK_STR(first_line("sinus", "err"), "blocksim: blocks: unknown block type 'sinus' (did you "
              "mean 'sine'?)");
    /* the diagram's own types, described though not in the registry */
    CHECK(bs_test_cli("blocks subsystem", "subsystem") == 0);
    char path[1024];
    snprintf(path, sizeof path, "%s/subsystem.out", bs_test_tmpdir);
    CHECK(file_contains(path, "file") && file_contains(path, "parameters"));
}

void test_cli_solver_failure(void)
{
    char args[2048];
    snprintf(args, sizeof args, "run tests/models/engine_blowup.yaml --out '%s/cli-blowup'",
             bs_test_tmpdir);
    CHECK(bs_test_cli(args, "blowup") == 1);
    CHECK(strncmp(first_line("blowup", "err"), "the solver failed at t = 0.9", 28) == 0);
    char path[1024];
    snprintf(path, sizeof path, "%s/blowup.out", bs_test_tmpdir);
    CHECK(file_contains(path, "PARTIAL"));
}
