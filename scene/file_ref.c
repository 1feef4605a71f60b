/* file_ref: see file_ref.h. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "file_ref.h"

#include "../sim/data_file.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

void gs_file_ref_set(gs_file_ref *ref, const gs_ynode *n, const char *key, const char *path)
{
    memset(ref, 0, sizeof *ref);
    snprintf(ref->origin, sizeof ref->origin, "%s", n->origin);
    ref->line = n->line;
    snprintf(ref->key, sizeof ref->key, "%s", key);
    snprintf(ref->given, sizeof ref->given, "%s", n->text ? n->text : "");
    snprintf(ref->path, sizeof ref->path, "%s", path);
}

/* Drops "." and "dir/.." components of an absolute path, in place. */
static void collapse_dots(char *p)
{
    char *out = p; /* p[0] == '/' */
    const char *in = p;
    while (*in) {
        while (*in == '/') in++;
        if (!*in) break;
        size_t len = strcspn(in, "/");
        if (len == 1 && in[0] == '.') {
            /* skip */
        } else if (len == 2 && in[0] == '.' && in[1] == '.') {
            while (out > p && *--out != '/') {}
        } else {
            *out++ = '/';
            memmove(out, in, len);
            out += len;
        }
        in += len;
    }
    if (out == p) *out++ = '/';
    *out = '\0';
}

/* The absolute form of path for messages: its folder through realpath()
 * when that folder exists, else the working directory in front with "."
 * and ".." taken out by hand. The file itself need not exist. */
static void absolute_path(const char *path, char *out, size_t size)
{
    char dir[PATH_MAX], real[PATH_MAX];
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    if (slash == path)
        snprintf(dir, sizeof dir, "/");
    else if (slash)
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    else
        snprintf(dir, sizeof dir, ".");
    if (realpath(dir, real)) {
        snprintf(out, size, "%s%s%s", real, strcmp(real, "/") ? "/" : "", base);
        return;
    }
    char cwd[PATH_MAX];
    if (path[0] == '/')
        snprintf(out, size, "%s", path);
    else if (getcwd(cwd, sizeof cwd))
        snprintf(out, size, "%s/%s", cwd, path);
    else {
        snprintf(out, size, "%s", path);
        return;
    }
    collapse_dots(out);
}

int gs_file_ref_check_readable(const gs_file_ref *ref, const char *what, gs_error *err)
{
    struct stat st;
    const char *reason = NULL;
    char kind[80];
    if (stat(ref->path, &st) == 0 && S_ISDIR(st.st_mode)) {
        reason = "it is a folder, not a file";
    } else if ((reason = gs_data_file_not_regular(ref->path)) != NULL) {
        /* a FIFO would block fopen below, /dev/zero never ends (issue 12) */
        snprintf(kind, sizeof kind, "it is %s, not a regular file", reason);
        reason = kind;
    } else {
        FILE *f = fopen(ref->path, "rb");
        if (f) {
            fclose(f);
            return 0;
        }
        reason = strerror(errno);
    }
    char abs[2 * PATH_MAX], resolved[2 * PATH_MAX + 32] = "";
    absolute_path(ref->path, abs, sizeof abs);
    if (strcmp(abs, ref->given)) snprintf(resolved, sizeof resolved, " (resolved to %s)", abs);
    if (!ref->origin[0]) return gs_error_set(err, GS_ERR_INPUT, ref->path, 0, NULL, "cannot open %s: %s", what, reason);
    return gs_error_set(err, GS_ERR_INPUT, ref->origin, ref->line, ref->key, "cannot open %s '%s'%s: %s", what,
                        ref->given, resolved, reason);
}

void gs_file_ref_annotate(const gs_file_ref *ref, gs_error *err)
{
    if (!err || !ref->origin[0]) return;
    if (!err->file[0]) snprintf(err->file, sizeof err->file, "%s", ref->path);
    char where[600];
    if (ref->line > 0)
        snprintf(where, sizeof where, "%s:%d", ref->origin, ref->line);
    else
        snprintf(where, sizeof where, "%s", ref->origin);
    char note[1400];
    snprintf(note, sizeof note, "'%s' named by %s at %s", ref->given, ref->key, where);
    size_t len = strlen(err->message);
    /* An earlier note from a nested file: extend it rather than open another. */
    if (len > 0 && err->message[len - 1] == ')' && strstr(err->message, "' named by ")) {
        err->message[len - 1] = '\0';
        len--;
        snprintf(err->message + len, sizeof err->message - len, "; %s)", note);
    } else {
        snprintf(err->message + len, sizeof err->message - len, " (%s)", note);
    }
}
