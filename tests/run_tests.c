/*
 * run_tests.c -- the test runner: every test in test_list.h, each in its
 * own child process (a crash fails that test, not the run), then the line
 * "N passed, N failed".
 *
 * usage: run_tests --blocksim PATH --srcdir DIR [NAME-SUBSTRING...]
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "test.h"

int bs_test_failed;
const char *bs_test_blocksim = "blocksim";
const char *bs_test_srcdir = ".";
const char *bs_test_tmpdir = "/tmp";

void bs_test_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "    %s:%d: ", file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    bs_test_failed = 1;
}

typedef struct {
    const char *name;
    void (*fn)(void);
} test_entry;

static const test_entry tests[] = {
#define X(name) {#name, name},
#include "test_list.h"
#undef X
    {NULL, NULL}
};

static int selected(const char *name, int argc, char **argv, int first)
{
    if (first >= argc)
        return 1;
    for (int i = first; i < argc; i++)
        if (strstr(name, argv[i]))
            return 1;
    return 0;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int first = 1;
    while (first + 1 < argc && argv[first][0] == '-' && argv[first][1] == '-') {
        if (strcmp(argv[first], "--blocksim") == 0)
            bs_test_blocksim = argv[first + 1];
        else if (strcmp(argv[first], "--srcdir") == 0)
            bs_test_srcdir = argv[first + 1];
        else
            break;
        first += 2;
    }
    char tmpl[] = "/tmp/blocksim-tests-XXXXXX";
    if (!mkdtemp(tmpl)) {
        perror("mkdtemp");
        return 2;
    }
    bs_test_tmpdir = tmpl;
    int passed = 0, failed = 0;
    for (const test_entry *t = tests; t->name; t++) {
        if (!selected(t->name, argc, argv, first))
            continue;
        fflush(stdout);
        fflush(stderr);
        double t0 = now();
        pid_t pid = fork();
        if (pid == 0) {
            bs_test_failed = 0;
            t->fn();
            fflush(stdout);
            exit(bs_test_failed ? 1 : 0);
        }
        int status = 0;
        if (pid < 0 || waitpid(pid, &status, 0) < 0) {
            perror("fork");
            return 2;
        }
        int ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (WIFSIGNALED(status))
            fprintf(stderr, "    crashed: signal %d\n", WTERMSIG(status));
        printf("%s %s (%.2f s)\n", ok ? "ok  " : "FAIL", t->name, now() - t0);
        ok ? passed++ : failed++;
    }
    char cmd[sizeof tmpl + 16];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpl);
    if (failed == 0 && system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmpl);
    if (failed)
        printf("scratch files kept in %s\n", tmpl);
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
