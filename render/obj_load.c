/* obj_load: OBJ text -> triangle soup. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "obj_load.h"

typedef struct fvec {
    float *a;
    int n, cap; /* in floats */
} fvec;

static int fvec_push(fvec *v, const float *x, int k)
{
    if (v->n + k > v->cap) {
        int cap = v->cap ? v->cap * 2 : 1024;
        while (cap < v->n + k) cap *= 2;
        float *a = realloc(v->a, sizeof(float) * (size_t)cap);
        if (!a) return -1;
        v->a = a;
        v->cap = cap;
    }
    memcpy(v->a + v->n, x, sizeof(float) * (size_t)k);
    v->n += k;
    return 0;
}

/* One index: 1-based, at most OBJ_INDEX_MAX (a huge one would overflow the
 * int it goes into and the index arithmetic); -1 if not one. */
#define OBJ_INDEX_MAX 100000000L
static int parse_index(const char *s, char **end, int *out)
{
    long v = strtol(s, end, 10);
    if (*end == s) return -1;
    if (v < 0 || v > OBJ_INDEX_MAX) v = -1; /* negative (relative) indices are not in the subset */
    *out = (int)v;
    return 0;
}

/* "12//7", "12/3/7" or "12": position and normal indices (1-based, 0 = none;
 * -1 = out of range, refused by emit). */
static int parse_corner(const char *tok, int *vi, int *ni)
{
    char *end;
    *ni = 0;
    if (parse_index(tok, &end, vi)) return -1;
    if (*end == '/') {
        end++;
        if (*end != '/') strtol(end, &end, 10);
        if (*end == '/' && parse_index(end + 1, &end, ni)) *ni = -1;
    }
    return 0;
}

static int emit(fvec *out, const fvec *pos, const fvec *nrm, int vi, int ni)
{
    float v[6] = {0, 0, 0, 0, 0, 1};
    if (vi < 1 || (long long)vi * 3 > (long long)pos->n || ni < 0 || (long long)ni * 3 > (long long)nrm->n) return -1;
    memcpy(v, pos->a + (size_t)(vi - 1) * 3, sizeof(float) * 3);
    if (ni > 0) memcpy(v + 3, nrm->a + (size_t)(ni - 1) * 3, sizeof(float) * 3);
    return fvec_push(out, v, 6);
}

int gs_obj_parse(const char *text, const char *name, gs_mesh_data *out, gs_error *err)
{
    fvec pos = {0}, nrm = {0}, tri = {0};
    int line = 0, rc = 0;
    const char *p = text;
    while (*p && rc == 0) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        char buf[512];
        line++;
        if (len >= sizeof buf) len = sizeof buf - 1;
        memcpy(buf, p, len);
        buf[len] = 0;
        p = eol ? eol + 1 : p + len;
        float x[3];
        if (!strncmp(buf, "v ", 2) || !strncmp(buf, "vn ", 3)) {
            int isn = buf[1] == 'n';
            if (sscanf(buf + (isn ? 3 : 2), "%f %f %f", &x[0], &x[1], &x[2]) != 3)
                rc = gs_error_set(err, GS_ERR_INPUT, name, line, "", "bad vertex line");
            else
                rc = fvec_push(isn ? &nrm : &pos, x, 3);
        } else if (!strncmp(buf, "f ", 2)) {
            int vi[32], ni[32], k = 0;
            for (char *tok = strtok(buf + 2, " \t\r"); tok && k < 32; tok = strtok(NULL, " \t\r"))
                if (parse_corner(tok, &vi[k], &ni[k]) == 0) k++;
            if (k < 3) rc = gs_error_set(err, GS_ERR_INPUT, name, line, "", "face with fewer than 3 corners");
            for (int j = 1; j + 1 < k && rc == 0; j++)
                if (emit(&tri, &pos, &nrm, vi[0], ni[0]) || emit(&tri, &pos, &nrm, vi[j], ni[j]) ||
                    emit(&tri, &pos, &nrm, vi[j + 1], ni[j + 1]))
                    rc = gs_error_set(err, GS_ERR_INPUT, name, line, "", "face index out of range");
        }
    }
    free(pos.a);
    free(nrm.a);
    if (rc != 0 || tri.n == 0) {
        free(tri.a);
        if (rc == 0) rc = gs_error_set(err, GS_ERR_INPUT, name, 0, "", "no triangles");
        return rc;
    }
    out->vertices = tri.a;
    out->count = tri.n / 6;
    return 0;
}

void gs_mesh_data_free(gs_mesh_data *m)
{
    free(m->vertices);
    m->vertices = NULL;
    m->count = 0;
}
