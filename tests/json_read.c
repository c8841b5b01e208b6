/*
 * json_read.c -- a strict recursive-descent JSON reader (json_read.h).
 *
 * Written for the tests, independently of tools/json.c (the writer): it
 * follows RFC 8259's grammar, so output that a real consumer would refuse
 * -- a trailing comma, a bare NaN, a duplicate key, text after the value
 * -- fails the test that reads it.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json_read.h"
#include "test.h"

typedef struct {
    const char *text, *p;
    char *err;
    size_t err_size;
    int depth;
} reader;

static jv *fail(reader *r, const char *what)
{
    if (r->err && r->err[0] == 0)
        snprintf(r->err, r->err_size, "%s at byte %ld", what, (long)(r->p - r->text));
    return NULL;
}

static void skip_space(reader *r)
{
    while (*r->p == ' ' || *r->p == '\t' || *r->p == '\n' || *r->p == '\r')
        r->p++;
}

void jv_free(jv *v)
{
    if (!v)
        return;
    for (int i = 0; i < v->n; i++) {
        if (v->keys)
            free(v->keys[i]);
        jv_free(v->items[i]);
    }
    free(v->keys);
    free(v->items);
    free(v->string);
    free(v);
}

static jv *new_value(jv_kind kind)
{
    jv *v = calloc(1, sizeof *v);
    if (v)
        v->kind = kind;
    return v;
}

/* Append a code point as UTF-8. */
static void put_utf8(char *out, size_t *n, unsigned cp)
{
    if (cp < 0x80) {
        out[(*n)++] = (char)cp;
    } else if (cp < 0x800) {
        out[(*n)++] = (char)(0xc0 | cp >> 6);
        out[(*n)++] = (char)(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
        out[(*n)++] = (char)(0xe0 | cp >> 12);
        out[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3f));
        out[(*n)++] = (char)(0x80 | (cp & 0x3f));
    } else {
        out[(*n)++] = (char)(0xf0 | cp >> 18);
        out[(*n)++] = (char)(0x80 | ((cp >> 12) & 0x3f));
        out[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3f));
        out[(*n)++] = (char)(0x80 | (cp & 0x3f));
    }
}

static int hex4(const char *s, unsigned *cp)
{
    *cp = 0;
    for (int i = 0; i < 4; i++) {
        char c = s[i];
        int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
              : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
        if (d < 0)
            return -1;
        *cp = *cp * 16 + (unsigned)d;
    }
    return 0;
}

/* A string at r->p (the opening quote); malloc'd UTF-8, or NULL. */
static char *read_string(reader *r)
{
    if (*r->p != '"')
        return (char *)fail(r, "expected a string");
    r->p++;
    size_t cap = strlen(r->p) + 1, n = 0;
    char *out = malloc(cap);
    if (!out)
        return (char *)fail(r, "out of memory");
    for (;;) {
        unsigned char c = (unsigned char)*r->p;
        if (c == 0 || c < 0x20) {
            free(out);
            return (char *)fail(r, c ? "a control character in a string" : "an unclosed string");
        }
        r->p++;
        if (c == '"')
            break;
        if (c != '\\') {
            out[n++] = (char)c;
            continue;
        }
        char e = *r->p++;
        unsigned cp;
        switch (e) {
        case '"': out[n++] = '"'; break;
        case '\\': out[n++] = '\\'; break;
        case '/': out[n++] = '/'; break;
        case 'b': out[n++] = '\b'; break;
        case 'f': out[n++] = '\f'; break;
        case 'n': out[n++] = '\n'; break;
        case 'r': out[n++] = '\r'; break;
        case 't': out[n++] = '\t'; break;
        case 'u':
            if (hex4(r->p, &cp)) {
                free(out);
                return (char *)fail(r, "a bad \\u escape");
            }
            r->p += 4;
            if (cp >= 0xd800 && cp < 0xdc00) {      /* a surrogate pair */
                unsigned lo;
                if (r->p[0] != '\\' || r->p[1] != 'u' || hex4(r->p + 2, &lo) || lo < 0xdc00 ||
                    lo > 0xdfff) {
                    free(out);
                    return (char *)fail(r, "a lone surrogate");
                }
                r->p += 6;
                cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
            }
            put_utf8(out, &n, cp);
            break;
        default:
            free(out);
            return (char *)fail(r, "a bad escape");
        }
    }
    out[n] = 0;
    return out;
}

/* A number by RFC 8259's grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)? */
static jv *read_number(reader *r)
{
    const char *s = r->p, *q = s;
    if (*q == '-')
        q++;
    if (*q == '0')
        q++;
    else if (*q >= '1' && *q <= '9')
        while (*q >= '0' && *q <= '9')
            q++;
    else
        return fail(r, "expected a value");
    if (*q == '.') {
        q++;
        if (!(*q >= '0' && *q <= '9'))
            return fail(r, "a digit must follow '.'");
        while (*q >= '0' && *q <= '9')
            q++;
    }
    if (*q == 'e' || *q == 'E') {
        q++;
        if (*q == '+' || *q == '-')
            q++;
        if (!(*q >= '0' && *q <= '9'))
            return fail(r, "a digit must follow the exponent");
        while (*q >= '0' && *q <= '9')
            q++;
    }
    jv *v = new_value(JV_NUMBER);
    if (!v)
        return fail(r, "out of memory");
    v->number = strtod(s, NULL);
    r->p = q;
    return v;
}

static jv *read_value(reader *r);

static int append(jv *v, char *key, jv *item)
{
    jv **items = realloc(v->items, ((size_t)v->n + 1) * sizeof *items);
    if (!items)
        return -1;
    v->items = items;
    if (v->kind == JV_OBJECT) {
        char **keys = realloc(v->keys, ((size_t)v->n + 1) * sizeof *keys);
        if (!keys)
            return -1;
        v->keys = keys;
        v->keys[v->n] = key;
    }
    v->items[v->n++] = item;
    return 0;
}

static jv *read_container(reader *r, jv_kind kind)
{
    char close = kind == JV_OBJECT ? '}' : ']';
    if (++r->depth > 200)
        return fail(r, "nested too deep");
    r->p++;
    jv *v = new_value(kind);
    if (!v)
        return fail(r, "out of memory");
    skip_space(r);
    if (*r->p == close) {
        r->p++;
        r->depth--;
        return v;
    }
    for (;;) {
        char *key = NULL;
        skip_space(r);
        if (kind == JV_OBJECT) {
            if (!(key = read_string(r))) {
                jv_free(v);
                return NULL;
            }
            for (int i = 0; i < v->n; i++)
                if (strcmp(v->keys[i], key) == 0) {
                    free(key);
                    jv_free(v);
                    return fail(r, "a duplicate key");
                }
            skip_space(r);
            if (*r->p != ':') {
                free(key);
                jv_free(v);
                return fail(r, "expected ':'");
            }
            r->p++;
        }
        jv *item = read_value(r);
        if (!item || append(v, key, item)) {
            free(key);
            jv_free(item);
            jv_free(v);
            return item ? fail(r, "out of memory") : NULL;
        }
        skip_space(r);
        if (*r->p == ',') {
            r->p++;
            continue;
        }
        if (*r->p == close) {
            r->p++;
            r->depth--;
            return v;
        }
        jv_free(v);
        return fail(r, kind == JV_OBJECT ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static jv *read_value(reader *r)
{
    skip_space(r);
    jv *v;
    switch (*r->p) {
    case '{': return read_container(r, JV_OBJECT);
    case '[': return read_container(r, JV_ARRAY);
    case '"': {
        char *s = read_string(r);
        if (!s)
            return NULL;
        if (!(v = new_value(JV_STRING))) {
            free(s);
            return fail(r, "out of memory");
        }
        v->string = s;
        return v;
    }
    case 't': case 'f': case 'n': {
        static const char *const words[] = {"true", "false", "null"};
        for (int i = 0; i < 3; i++)
            if (strncmp(r->p, words[i], strlen(words[i])) == 0) {
                r->p += strlen(words[i]);
                if (!(v = new_value(i == 2 ? JV_NULL : JV_BOOL)))
                    return fail(r, "out of memory");
                v->boolean = i == 0;
                return v;
            }
        return fail(r, "expected a value");
    }
    default:
        return read_number(r);
    }
}

jv *jv_parse(const char *text, char *err, size_t err_size)
{
    reader r = {text, text, err, err_size, 0};
    if (err && err_size)
        err[0] = 0;
    if (!text)
        return fail(&r, "no text");
    jv *v = read_value(&r);
    if (!v)
        return NULL;
    skip_space(&r);
    if (*r.p) {
        jv_free(v);
        return fail(&r, "text after the value");
    }
    return v;
}

const jv *jv_get(const jv *v, const char *key)
{
    for (int i = 0; v && v->kind == JV_OBJECT && i < v->n; i++)
        if (strcmp(v->keys[i], key) == 0)
            return v->items[i];
    return NULL;
}

const jv *jv_at(const jv *v, int index)
{
    return v && v->kind == JV_ARRAY && index >= 0 && index < v->n ? v->items[index] : NULL;
}

static const jv *follow(const jv *v, va_list ap, char *path, size_t size)
{
    size_t used = 0;
    path[0] = 0;
    for (const char *key = va_arg(ap, const char *); key; key = va_arg(ap, const char *)) {
        used += (size_t)snprintf(path + used, used < size ? size - used : 0, "/%s", key);
        v = jv_get(v, key);
    }
    return v;
}

const jv *jv_find(const jv *v, ...)
{
    char path[1024];
    va_list ap;
    va_start(ap, v);
    v = follow(v, ap, path, sizeof path);
    va_end(ap);
    return v;
}

static const char *const kind_names[] = {"null", "a boolean", "a number", "a string",
                                         "an array", "an object"};

double jv_number_at(const jv *v, const char *file, int line, ...)
{
    char path[1024];
    va_list ap;
    va_start(ap, line);
    v = follow(v, ap, path, sizeof path);
    va_end(ap);
    if (!v || v->kind != JV_NUMBER) {
        bs_test_fail(file, line, "JSON %s: %s, not a number", path,
                     v ? kind_names[v->kind] : "missing");
        return NAN;
    }
    return v->number;
}

const char *jv_string_at(const jv *v, const char *file, int line, ...)
{
    char path[1024];
    va_list ap;
    va_start(ap, line);
    v = follow(v, ap, path, sizeof path);
    va_end(ap);
    if (!v || v->kind != JV_STRING) {
        bs_test_fail(file, line, "JSON %s: %s, not a string", path,
                     v ? kind_names[v->kind] : "missing");
        return "";
    }
    return v->string;
}

const jv *jv_kind_at(const jv *v, jv_kind kind, const char *file, int line, ...)
{
    char path[1024];
    va_list ap;
    va_start(ap, line);
    v = follow(v, ap, path, sizeof path);
    va_end(ap);
    if (!v || v->kind != kind) {
        bs_test_fail(file, line, "JSON %s: %s, not %s", path, v ? kind_names[v->kind] : "missing",
                     kind_names[kind]);
        return NULL;
    }
    return v;
}

jv *jv_parse_or_fail(const char *text, const char *file, int line)
{
    char err[256];
    jv *v = jv_parse(text, err, sizeof err);
    if (!v)
        bs_test_fail(file, line, "not one JSON value (%s): %.2000s", err, text ? text : "(null)");
    return v;
}
