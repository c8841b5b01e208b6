/*
 * library.h -- libraries opened when first needed: for the engine, for
 * blocks and for the tools built on the library.
 *
 * LAPACKE (the analyses), FFTW (the psd block), libmatio (.mat files) and
 * libmicrohttpd (the lab) are not linked: each drags in libraries of its own -- LAPACK, BLAS,
 * libgfortran and libquadmath; HDF5 and some thirty more -- that a run,
 * a check or `blocksim --version` would load for nothing.  The file that
 * calls one declares a bs_dl_library: the soname the linker would have
 * recorded (meson.build reads it from the library pkg-config finds), the
 * Debian package that ships it, what it is for, and a table of the
 * symbols it calls, each with the function pointer to fill:
 *
 *   static struct { __typeof__(fftw_execute) *execute; } fftw;
 *   static const bs_dl_symbol fftw_symbols[] = {
 *       {"fftw_execute", &fftw.execute}, {NULL, NULL}};
 *   static bs_dl_library fftw_library = {BS_FFTW_SONAME, BS_FFTW_PACKAGE,
 *       "the psd block's transforms", fftw_symbols};
 *
 * (the library's own header gives the types, at compile time only).
 * bs_dl_open opens the library and fills every pointer the first time any
 * thread asks, under one lock; a later call only says how that went, so a
 * caller opens before its work (a block in init, an analysis on entry)
 * and then calls through the pointers: nothing is looked up per step.  A
 * library stays open for the life of the process.
 */
#ifndef BS_LIBRARY_H
#define BS_LIBRARY_H

#include "error.h"

typedef struct {
    const char *name;          /* the symbol, as the library exports it      */
    void *pointer;             /* the function pointer to fill (&api.call)   */
} bs_dl_symbol;

typedef struct {
    const char *soname;        /* what dlopen is given: "liblapacke.so.3"    */
    const char *package;       /* Debian's package of it: "liblapacke"       */
    const char *purpose;       /* what it is for, in messages                */
    const bs_dl_symbol *symbols; /* what to bind, ending with {NULL, NULL}   */
    int state;                 /* bs_dl_open's: 0 untried, 1 open, -1 failed */
    char why[480];             /* bs_dl_open's: the message when it failed   */
} bs_dl_library;

/* Open lib and fill its symbols' pointers, the first time (from any
   thread).  Returns 0, or BS_E_IO with *err (no file, no position) saying
   which library is missing or lacks what, and which package to install;
   the same answer every time after the first. */
BS_API int bs_dl_open(bs_dl_library *lib, bs_error *err);

/* One process-wide lock around the calls a library says are not
   thread-safe, whoever makes them: FFTW's planner (every plan made or
   destroyed, by the psd block, the ISO 8608 road or anything else). */
BS_API void bs_dl_serial_begin(void);
BS_API void bs_dl_serial_end(void);

#endif
