/*
 * test_memory.c -- blocks filled at once (engine/base/memory.c): usable
 * to their last byte, aligned as promised, released by free(), and
 * resident before their first write (the reason they exist: the kernel
 * fills them in one call, 0.7 us a page here against 10 us a fault).
 * Where the kernel does not prefault (MADV_POPULATE_WRITE, Linux 5.14),
 * or under AddressSanitizer, residency is not checked, and the test says
 * so.  The page faults are printed, not checked: the kernel counts the
 * pages it prefaults as faults, so their number says only whether it
 * gave huge pages (12 for 24 MiB) or could not (6144).
 */
#define _DEFAULT_SOURCE        /* madvise, getrusage */

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include "test.h"
#include "base/memory.h"

static long minor_faults(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

/* Does this kernel prefault on request (and the allocator is the C
   library's: AddressSanitizer's maps memory its own way, and its shadow
   faults too)? */
static int kernel_populates(void)
{
    if (SANITIZED)
        return 0;
    void *p = mmap(NULL, 16 * 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED)
        return 0;
    int ok = madvise(p, 16 * 4096, 23 /* MADV_POPULATE_WRITE */) == 0;
    munmap(p, 16 * 4096);
    return ok;
}

void test_memory_filled(void)
{
    const size_t small = 100, medium = 300 * 1024, large = (size_t)24 << 20;
    char *a = bs_alloc_filled(small, small);
    char *b = bs_alloc_filled(medium, medium);
    CHECK(a && b);
    CHECK(b && (uintptr_t)b % 4096 == 0);
    if (a && b) {
        memset(a, 1, small);
        memset(b, 2, medium);
        CHECK(a[small - 1] == 1 && b[medium - 1] == 2);
    }
    free(a);
    free(b);

    long before = minor_faults();
    char *c = bs_alloc_filled(large, large);
    CHECK(c && (uintptr_t)c % ((size_t)2 << 20) == 0);
    size_t resident = 0;
    static unsigned char in_core[((size_t)24 << 20) / 4096];
    if (c && mincore(c, large, in_core) == 0)
        for (size_t i = 0; i < sizeof in_core; i++)
            resident += in_core[i] & 1;
    if (c) {
        for (size_t i = 0; i < large; i += 4096)
            c[i] = (char)i;
        CHECK(c[large - 4096] == (char)(large - 4096));
    }
    long faults = minor_faults() - before;
    free(c);
    /* 6144 pages, every one resident before it is written */
    if (kernel_populates())
        CHECK(resident == 6144);
    else
        printf("    (residency not checked: %s)\n",
               SANITIZED ? "AddressSanitizer's allocator" : "this kernel does not prefault");
    printf("    24 MiB: %zu of 6144 pages resident before the first write, %ld page faults\n",
           resident, faults);
}
