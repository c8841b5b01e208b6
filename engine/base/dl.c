/*
 * dl.c -- libraries opened when first needed: one lock, dlopen by soname,
 * every symbol of the table bound, or a message that names the library
 * and the package to install (see blocksim/library.h).
 *
 * One mutex serves every library: opening happens a handful of times in
 * a process (pthread_once would need a function per library, since its
 * routine takes no argument).  The lock also orders the pointers' writes
 * before any other thread's calls through them, since every user passes
 * through bs_dl_open first.  RTLD_LOCAL keeps the library's symbols out
 * of the global namespace: only the bound pointers reach them.
 */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "blocksim/library.h"

/* dlsym gives a void *, and POSIX guarantees it converts to a function
   pointer; its bytes are copied into the pointer, which ISO C allows
   where a cast from void * would not be. */
_Static_assert(sizeof(void *) == sizeof(void (*)(void)),
               "a function pointer is the size of a void *");

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
/* bs_dl_serial_begin's: apart from `lock`, so that a caller holding it
   may still open a library */
static pthread_mutex_t serial = PTHREAD_MUTEX_INITIALIZER;

static void load(bs_dl_library *lib)
{
    void *handle = dlopen(lib->soname, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char *why = dlerror();
        snprintf(lib->why, sizeof lib->why, "cannot open %s, needed for %s: %s "
                 "(install the Debian package %s)", lib->soname, lib->purpose,
                 why ? why : "no reason given", lib->package);
        lib->state = -1;
        return;
    }
    for (const bs_dl_symbol *s = lib->symbols; s->name; s++) /* all there, or none bound */
        if (!dlsym(handle, s->name)) {
            snprintf(lib->why, sizeof lib->why, "%s lacks %s, needed for %s (install the "
                     "Debian package %s that blocksim was built with)", lib->soname,
                     s->name, lib->purpose, lib->package);
            dlclose(handle);
            lib->state = -1;
            return;
        }
    for (const bs_dl_symbol *s = lib->symbols; s->name; s++) {
        void *address = dlsym(handle, s->name);
        memcpy(s->pointer, &address, sizeof address);
    }
    lib->state = 1;                /* the handle is kept: open for good */
}

int bs_dl_open(bs_dl_library *lib, bs_error *err)
{
    pthread_mutex_lock(&lock);
    if (lib->state == 0)
        load(lib);
    int open = lib->state > 0;
    pthread_mutex_unlock(&lock);
    if (open)
        return 0;
    return bs_error_set(err, BS_E_IO, "", 0, 0, "%s", lib->why);
}

void bs_dl_serial_begin(void)
{
    pthread_mutex_lock(&serial);
}

void bs_dl_serial_end(void)
{
    pthread_mutex_unlock(&serial);
}
