/*
 * json_read.h -- a strict JSON reader for the tests: what blocksim prints
 * with --json is parsed whole (RFC 8259: one value, nothing after it, no
 * duplicate keys, numbers by the grammar), so a test reads fields by name
 * instead of looking for substrings.
 */
#ifndef BS_TEST_JSON_READ_H
#define BS_TEST_JSON_READ_H

#include <stddef.h>

typedef enum { JV_NULL, JV_BOOL, JV_NUMBER, JV_STRING, JV_ARRAY, JV_OBJECT } jv_kind;

typedef struct jv jv;
struct jv {
    jv_kind kind;
    double number;             /* JV_NUMBER                                  */
    int boolean;               /* JV_BOOL                                    */
    char *string;              /* JV_STRING (UTF-8, NUL-terminated)          */
    int n;                     /* JV_ARRAY, JV_OBJECT: how many items        */
    char **keys;               /* JV_OBJECT: keys, in order                  */
    jv **items;                /* the values                                 */
};

/* The value of the whole text, or NULL with a message (and the byte
   offset) in err.  Free with jv_free. */
jv *jv_parse(const char *text, char *err, size_t err_size);
void jv_free(jv *v);

/* An object's member (NULL if v is not an object or has no such key), an
   array's element (NULL if out of range or not an array). */
const jv *jv_get(const jv *v, const char *key);
const jv *jv_at(const jv *v, int index);

/* Follow keys (NULL-terminated) from v; NULL if any step is missing. */
const jv *jv_find(const jv *v, ...);

/* Test helpers: the number / string / array found by following keys
   (NULL-terminated); a test failure at the caller's line, and NAN / ""
   / NULL, when it is missing or of another kind. */
double jv_number_at(const jv *v, const char *file, int line, ...);
const char *jv_string_at(const jv *v, const char *file, int line, ...);
const jv *jv_kind_at(const jv *v, jv_kind kind, const char *file, int line, ...);
#define JNUM(v, ...) jv_number_at(v, __FILE__, __LINE__, __VA_ARGS__, (const char *)NULL)
#define JSTR(v, ...) jv_string_at(v, __FILE__, __LINE__, __VA_ARGS__, (const char *)NULL)
#define JKIND(v, kind, ...) jv_kind_at(v, kind, __FILE__, __LINE__, __VA_ARGS__, (const char *)NULL)

/* Parse, failing the test at the caller's line (with the text) if it is
   not one JSON value. */
jv *jv_parse_or_fail(const char *text, const char *file, int line);
#define JPARSE(text) jv_parse_or_fail(text, __FILE__, __LINE__)

#endif
