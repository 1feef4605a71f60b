/* error: filling and printing gs_error; see error.h. */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int gs_error_set(gs_error *err, gs_error_kind kind, const char *file, int line, const char *key, const char *fmt, ...)
{
    if (!err) return -1;
    err->kind = kind;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    snprintf(err->key, sizeof err->key, "%s", key ? key : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return -1;
}

void gs_error_format(const gs_error *err, char *buf, int size)
{
    int n = 0;
    buf[0] = '\0';
    if (err->file[0]) {
        if (err->line > 0)
            n += snprintf(buf + n, (size_t)(size - n), "%s:%d: ", err->file, err->line);
        else
            n += snprintf(buf + n, (size_t)(size - n), "%s: ", err->file);
    }
    if (n < size && err->key[0]) n += snprintf(buf + n, (size_t)(size - n), "%s: ", err->key);
    if (n < size) snprintf(buf + n, (size_t)(size - n), "%s", err->message);
}
