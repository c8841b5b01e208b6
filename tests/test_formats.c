/*
 * test_formats.c -- tables written as numpy .npy and MATLAB .mat files,
 * read back by the tools their users have: the .npy by numpy itself
 * (python3-numpy; skipped with a message where it is not installed), the
 * .mat by libmatio's reader (the other half of the library that wrote it)
 * and by tests/tools/mat5_read.py, which shares no code with libmatio.
 * Both must hold exactly the numbers of the table in memory -- the same
 * doubles, bit for bit -- under the column names the README promises.
 */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <matio.h>

#include "test.h"
#include "util.h"

/* Row r of t (its data is rows x columns, row-major). */
static const double *row_of(const bs_table *t, long r)
{
    return bs_table_data(t) + (size_t)r * (size_t)bs_table_columns(t);
}

/* The table of `block` after running the formats model with `formats`
   into tmpdir/tag; the caller frees *r. */
static const bs_table *run_formats(const char *tag, unsigned formats, bs_results **r)
{
    bs_model *m = bs_test_load("tests/models/formats_scopes.yaml", NULL);
    *r = NULL;
    if (!m)
        return NULL;
    bs_run_options opt = bs_test_options(tag);
    opt.formats = formats;
    bs_error err;
    CHECK(bs_model_run(m, &opt, r, &err) == 0);
    bs_model_free(m);
    return *r ? bs_results_find_table(*r, "both") : NULL;
}

/* Debian's python3 (with python3-numpy), else whatever python3 is first
   on the path; NULL when neither imports numpy. */
static const char *python_with_numpy(void)
{
    static const char *const candidates[] = {"/usr/bin/python3", "python3"};
    for (int i = 0; i < 2; i++) {
        char cmd[256];
        snprintf(cmd, sizeof cmd, "%s -c 'import numpy' >/dev/null 2>&1", candidates[i]);
        if (system(cmd) == 0)
            return candidates[i];
    }
    return NULL;
}

void test_formats_npy(void)
{
    bs_results *r = NULL;
    const bs_table *t = run_formats("formats_npy", 0, &r);
    CHECK(t != NULL);
    CHECK(access(bs_test_out("formats_npy", "both.npy"), R_OK) == 0);
    CHECK(access(bs_test_out("formats_npy", "both.csv"), R_OK) != 0); /* it chose npy, mat */
    CHECK(access(bs_test_out("formats_npy", "plain.csv"), R_OK) == 0);
    const char *python = python_with_numpy();
    if (!python) {
        printf("     skipped: the .npy read-back needs python3-numpy (apt-get install "
               "python3-numpy)\n");
        bs_results_free(r);
        return;
    }
    /* numpy reads the file; the table's numbers go to it as exact hex
       floats, and it must find the same doubles under the same names;
       each file's header is padded to a multiple of 64 bytes and ends in
       a newline (the format's rule), and quoted.npy's labels, a quote and
       a backslash, come back as written */
    char script[1024], hex[64];
    snprintf(script, sizeof script, "%s/formats_check.py", bs_test_tmpdir);
    FILE *f = fopen(script, "w");
    CHECK(f != NULL);
    if (!f || !t) {
        if (f)
            fclose(f);
        bs_results_free(r);
        return;
    }
    fprintf(f, "import sys, numpy\nd = numpy.load(sys.argv[1])\nwant = [");
    for (long row = 0; row < bs_table_rows(t); row++) {
        fprintf(f, "%s[", row ? ",\n" : "");
        for (int c = 0; c < bs_table_columns(t); c++) {
            snprintf(hex, sizeof hex, "%a", row_of(t, row)[c]);
            fprintf(f, "%sfloat.fromhex('%s')", c ? ", " : "", hex);
        }
        fprintf(f, "]");
    }
    fprintf(f, "]\nnames = list(d.dtype.names)\n"
               "assert names == ['t', 'x [mm]', 'v [mm]'], names\n"
               "assert d.shape == (len(want),), d.shape\n"
               "for i, row in enumerate(want):\n"
               "    for c, name in enumerate(names):\n"
               "        assert d[name][i] == row[c], (i, name, d[name][i], row[c])\n"
               "for path in sys.argv[1:]:\n"
               "    raw = open(path, 'rb').read()\n"
               "    n = raw[8] | raw[9] << 8\n"
               "    assert raw[:8] == b'\\x93NUMPY\\x01\\x00', raw[:8]\n"
               "    assert (10 + n) %% 64 == 0 and raw[9 + n] == 10, n\n"
               "q = numpy.load(sys.argv[2])\n"
               "assert list(q.dtype.names) == ['t', \"'\", '\\\\'], q.dtype.names\n"
               "assert q.shape == d.shape and list(q['t']) == list(d['t']), q.shape\n"
               "print('npy ok', len(want))\n");
    fclose(f);
    char cmd[4096];
    char quoted[1100];
    snprintf(quoted, sizeof quoted, "%s", bs_test_out("formats_npy", "quoted.npy"));
    snprintf(cmd, sizeof cmd, "%s '%s' '%s' '%s' >'%s/formats_py.out' 2>&1", python, script,
             bs_test_out("formats_npy", "both.npy"), quoted, bs_test_tmpdir);
    int rc = system(cmd);
    if (rc != 0)
        bs_test_fail(__FILE__, __LINE__, "numpy's read-back failed: %s",
                     bs_test_text("formats_py", "out"));
    CHECK(strstr(bs_test_text("formats_py", "out"), "npy ok 201") != NULL);
    bs_results_free(r);
}

/* A variable of the .mat file: rows x cols doubles, column-major. */
static void check_mat_variable(mat_t *mat, const char *name, const bs_table *t, int col)
{
    matvar_t *v = Mat_VarRead(mat, name);
    if (!v) {
        bs_test_fail(__FILE__, __LINE__, ".mat has no variable '%s'", name);
        return;
    }
    long rows = bs_table_rows(t);
    int cols = col < 0 ? bs_table_columns(t) : 1;
    CHECK(v->class_type == MAT_C_DOUBLE && v->rank == 2);
    CHECK(v->dims[0] == (size_t)rows && v->dims[1] == (size_t)cols);
    if (v->class_type == MAT_C_DOUBLE && v->dims[0] == (size_t)rows &&
        v->dims[1] == (size_t)cols) {
        const double *d = v->data;
        long wrong = 0;
        for (long r = 0; r < rows; r++)
            for (int c = 0; c < cols; c++)
                wrong += d[(size_t)c * (size_t)rows + (size_t)r] !=
                         row_of(t, r)[col < 0 ? c : col];
        if (wrong)
            bs_test_fail(__FILE__, __LINE__, ".mat '%s': %ld numbers differ", name, wrong);
    }
    Mat_VarFree(v);
}

void test_formats_mat(void)
{
    bs_results *r = NULL;
    const bs_table *t = run_formats("formats_mat", BS_TABLE_MAT, &r);
    CHECK(t != NULL);
    /* --format mat: `plain` follows the run, `both` keeps its own choice */
    CHECK(access(bs_test_out("formats_mat", "plain.mat"), R_OK) == 0);
    CHECK(access(bs_test_out("formats_mat", "plain.csv"), R_OK) != 0);
    mat_t *mat = Mat_Open(bs_test_out("formats_mat", "both.mat"), MAT_ACC_RDONLY);
    CHECK(mat != NULL);
    if (mat && t) {
        check_mat_variable(mat, "data", t, -1);
        check_mat_variable(mat, "t", t, 0);
        check_mat_variable(mat, "x_mm", t, 1);
        check_mat_variable(mat, "v_mm", t, 2);
    }
    if (mat)
        Mat_Close(mat);
    bs_results_free(r);
}

/* --format on the command line: a list, and a bad one (exit 2). */
void test_formats_cli(void)
{
    char args[1200];
    snprintf(args, sizeof args, "run tests/models/formats_scopes.yaml --format npy,csv "
             "--out '%s/formats_cli' --json", bs_test_tmpdir);
    CHECK(bs_test_cli(args, "formats_cli") == 0);
    const char *out = bs_test_text("formats_cli", "out");
    CHECK(strstr(out, "formats_cli/plain.npy\"") != NULL);
    CHECK(strstr(out, "formats_cli/plain.csv\"") != NULL);
    CHECK(strstr(out, "formats_cli/both.mat\"") != NULL);
    CHECK(bs_test_cli("run tests/models/formats_scopes.yaml --format xls", "formats_bad") == 2);
    CHECK(strstr(bs_test_text("formats_bad", "err"),
                 "--format xls: not csv, npy, mat or a list of them") != NULL);
}

/* The .mat file read by a second reader that shares nothing with
   libmatio (tests/tools/mat5_read.py: the Level 5 format read with
   Python's standard library from its published description): the
   variables data, t, x_mm and v_mm, their shapes, and every number bit
   for bit (hex floats) against the table in memory. */
void test_formats_mat_second_reader(void)
{
    bs_results *r = NULL;
    const bs_table *t = run_formats("formats_mat5", 0, &r);
    CHECK(t != NULL);
    char cmd[2048], path[1100];
    snprintf(path, sizeof path, "%s/mat5.out", bs_test_tmpdir);
    snprintf(cmd, sizeof cmd, "python3 '%s/tests/tools/mat5_read.py' '%s' >'%s' 2>&1",
             bs_test_srcdir, bs_test_out("formats_mat5", "both.mat"), path);
    CHECK(system(cmd) == 0);
    FILE *f = fopen(path, "r");
    CHECK(f != NULL);
    static const char *const names[] = {"data", "t", "x_mm", "v_mm"};
    int seen = 0;
    char name[64];
    long rows;
    int cols;
    while (f && t && fscanf(f, "%63s %ld %d", name, &rows, &cols) == 3) {
        int col = -2;            /* data: every column; otherwise one */
        for (int k = 0; k < 4; k++)
            if (strcmp(name, names[k]) == 0)
                col = k - 1;
        CHECK(col > -2);
        CHECK(rows == bs_table_rows(t) && cols == (col < 0 ? bs_table_columns(t) : 1));
        long wrong = 0, n = 0;
        char v[64];
        for (int c = 0; c < cols; c++)
            for (long i = 0; i < rows && fscanf(f, "%63s", v) == 1; i++, n++)
                wrong += strtod(v, NULL) != row_of(t, i)[col < 0 ? c : col];
        CHECK(n == rows * cols);
        if (wrong)
            bs_test_fail(__FILE__, __LINE__, ".mat '%s' by the second reader: %ld numbers "
                         "differ", name, wrong);
        seen++;
    }
    CHECK(seen == 4);
    if (f)
        fclose(f);
    bs_results_free(r);
}
