/*
 * test.h -- the test harness: one registry (test_list.h), plain asserts
 * that report file:line and the numbers compared, and a runner that ends
 * with the line "N passed, N failed".
 *
 * A test is `void test_name(void)`; it fails if any CHECK in it fails.
 * CHECK_CLOSE(got, want, rtol, atol) passes when
 * |got - want| <= atol + rtol * |want|: state both tolerances explicitly.
 */
#ifndef BS_TEST_H
#define BS_TEST_H

#include <math.h>
#include <stdio.h>

/* SANITIZED: 1 in a build with AddressSanitizer (gcc or clang), whose
   allocator and shadow memory some tests cannot look through. */
#if defined(__SANITIZE_ADDRESS__)
#define SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SANITIZED 1
#endif
#endif
#ifndef SANITIZED
#define SANITIZED 0
#endif

extern int bs_test_failed;          /* set by a failing check in the current test */
extern const char *bs_test_blocksim; /* path of the blocksim executable */
extern const char *bs_test_srcdir;   /* the source tree's root */
extern const char *bs_test_tmpdir;   /* a scratch directory for this run */

void bs_test_fail(const char *file, int line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#define CHECK(cond) \
    do { if (!(cond)) bs_test_fail(__FILE__, __LINE__, "check failed: %s", #cond); } while (0)

#define CHECK_CLOSE(got, want, rtol, atol) \
    do { double g_ = (got), w_ = (want); \
         if (!(fabs(g_ - w_) <= (atol) + (rtol) * fabs(w_))) \
             bs_test_fail(__FILE__, __LINE__, "%s = %.12g, want %.12g (rtol %g, atol %g)", \
                          #got, g_, w_, (double)(rtol), (double)(atol)); } while (0)

#define CHECK_STR(got, want) \
    do { const char *g_ = (got), *w_ = (want); \
         if (!g_ || strcmp(g_, w_) != 0) \
             bs_test_fail(__FILE__, __LINE__, "%s = \"%s\", want \"%s\"", #got, g_ ? g_ : "(null)", w_); } while (0)

/* The registry: each test_*.c file declares its tests here. */
#define X(name) void name(void);
#include "test_list.h"
#undef X

#endif
