/*
 * test_docs.c -- the docs show what the program really prints.
 *
 * The docs (every docs/NAME.md, and README.md) paste the output of
 * `$ blocksim ...` commands into indented blocks.  tools/doc_outputs.py
 * runs each of them with the blocksim under test (in a scratch copy of
 * models/, tests/ ..., so nothing lands in the tree) and compares; a block
 * whose output moved on is a failure that names the file, the line and
 * the first differing line.  Every block is run, not a subset: the whole
 * check is about 10 s of CPU, 14-25 s on the study's 2-core machine with
 * other builds running (30 commands in docs/suspension.md and
 * docs/quarter_car.md; the random road's, the plots' and the sweeps' are
 * most of it; 28 s in the AddressSanitizer build).
 * `python3 tools/doc_outputs.py --update FILE...` refreshes the docs.  A
 * second test holds the checker itself to its rules on a small document
 * of its own: a stale line fails at its line, `...` elides, `blocksim
 * lab` is not run, --update repairs.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "test.h"
#include "util.h"

/* Run tools/doc_outputs.py ARGS from the source tree with the blocksim
   under test; its stdout and stderr go to tmpdir/TAG.out.  Returns its
   exit status (-1 if it did not exit). */
static int doc_outputs(const char *args, const char *tag)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "cd '%s' && python3 tools/doc_outputs.py --blocksim '%s' %s >'%s/%s.out' 2>&1",
             bs_test_srcdir, bs_test_blocksim, args, bs_test_tmpdir, tag);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The last line of a text (its summary line), in a static buffer. */
static const char *last_line(const char *text)
{
    static char line[512];
    size_t n = strlen(text);
    while (n > 0 && text[n - 1] == '\n')
        n--;
    size_t start = n;
    while (start > 0 && text[start - 1] != '\n')
        start--;
    snprintf(line, sizeof line, "%.*s", (int)(n - start), text + start);
    return line;
}

void test_docs_outputs(void)
{
    /* docs/NAME.md by the shell's pattern: a doc added later is checked too */
    int rc = doc_outputs("docs/*.md README.md", "docs_outputs");
    const char *text = bs_test_text("docs_outputs", "out");
    if (rc != 0)
        bs_test_fail(__FILE__, __LINE__,
                     "docs show stale output (refresh: python3 tools/doc_outputs.py --update "
                     "docs/*.md README.md, then read the git diff):\n%s", text);
    printf("    %s\n", last_line(text));
    CHECK(strstr(text, " 0 stale") != NULL);
}

/* A document of the test's own: models/example.yaml's check, once as it
   prints (one line kept, the rest elided), once with a stale line. */
static void write_doc(const char *path, const char *schedule_line)
{
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f, "# a doc\n\nProse.\n\n"
               "    $ blocksim check models/example.yaml\n"
               "    models/example.yaml: ok\n"
               "    ...\n\n"
               "More prose.\n\n"
               "    $ blocksim check \\\n"
               "          models/example.yaml\n"
               "    models/example.yaml: ok\n"
               "    7 blocks, 2 continuous states, 5 signal values\n"
               "    %s\n"
               "    ...\n\n"
               "    $ blocksim lab models/example.yaml\n"
               "    (never run)\n",
            schedule_line);
    fclose(f);
}

void test_docs_checker(void)
{
    char doc[1024], args[1200];
    snprintf(doc, sizeof doc, "%s/docs_checker.md", bs_test_tmpdir);
    snprintf(args, sizeof args, "'%s'", doc);
    const char *right = "  1  v                    integrator         in: in<-accel.out[1] "
                        "(no feedthrough)  states: 1";
    write_doc(doc, right);
    CHECK(doc_outputs(args, "docs_right") == 0);
    CHECK(strstr(bs_test_text("docs_right", "out"), "2 commands run, 1 skipped, 0 stale") != NULL);

    /* a stale line fails at its own line, with both texts */
    write_doc(doc, "  1  v                    integrator");
    CHECK(doc_outputs(args, "docs_stale") == 1);
    const char *text = bs_test_text("docs_stale", "out");
    CHECK(strstr(text, "docs_checker.md:11: blocksim check models/example.yaml\n") != NULL);
    CHECK(strstr(text, "at line 15: doc: '  1  v                    integrator'\n") != NULL);
    CHECK(strstr(text, "run: '  1  v                    integrator         in: ") != NULL);
    CHECK(strstr(text, "2 commands run, 1 skipped, 1 stale") != NULL);

    /* --update puts the real line back and keeps the elision */
    snprintf(args, sizeof args, "--update '%s'", doc);
    CHECK(doc_outputs(args, "docs_update") == 0);
    snprintf(args, sizeof args, "'%s'", doc);
    CHECK(doc_outputs(args, "docs_updated") == 0);
    FILE *f = fopen(doc, "r");
    char body[4096] = "";
    if (f) {
        body[fread(body, 1, sizeof body - 1, f)] = 0;
        fclose(f);
    }
    char want[512];
    snprintf(want, sizeof want, "    %s\n    ...\n", right);
    CHECK(strstr(body, want) != NULL);
}
