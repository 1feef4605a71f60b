/* yaml_bounds: see yaml_bounds.h. */
#include "yaml_bounds.h"

#include <string.h>

int gs_yaml_line_of(const char *text, size_t len, size_t offset)
{
    int line = 1;
    for (size_t i = 0; i < offset && i < len; i++)
        if (text[i] == '\n') line++;
    return line;
}

/* Skips a quoted scalar starting at text[i] (the quote); returns the index
 * after it, counting the newlines it spans. */
static size_t skip_quoted(const char *text, size_t len, size_t i, int *line)
{
    char q = text[i++];
    while (i < len) {
        if (text[i] == '\n') (*line)++;
        if (q == '"' && text[i] == '\\' && i + 1 < len) {
            i += 2;
            continue;
        }
        if (text[i] == q) {
            if (q == '\'' && i + 1 < len && text[i + 1] == '\'') {
                i += 2;
                continue;
            }
            return i + 1;
        }
        i++;
    }
    return i;
}

int gs_yaml_bounds_check(const char *text, size_t len, const char *origin, int from_set, gs_error *err)
{
    const char *nul = memchr(text, '\0', len);
    if (nul) {
        int line = from_set ? 0 : gs_yaml_line_of(text, len, (size_t)(nul - text));
        return gs_error_set(err, GS_ERR_INPUT, origin, line, NULL, "NUL byte in the file (is it a text file?)");
    }
    int indents[GS_YAML_MAX_DEPTH + 2];
    int nindent = 0, flow = 0, line = 1, depth = 0; /* depth: of the last block line */
    long items = 0;
    size_t i = 0;
    while (i < len) {
        /* Start of a line: its indentation, outside brackets. */
        size_t ls = i;
        while (i < len && text[i] == ' ') i++;
        int indent = (int)(i - ls);
        int blank = i >= len || text[i] == '\n' || text[i] == '\r' || text[i] == '#';
        if (!blank) {
            items++;
            if (flow == 0) {
                while (nindent > 0 && indents[nindent - 1] > indent) nindent--;
                if ((nindent == 0 || indents[nindent - 1] < indent) && nindent <= GS_YAML_MAX_DEPTH)
                    indents[nindent++] = indent;
                /* "- - - x": each dash opens a sequence on this line. */
                int dashes = 0;
                while (i + 1 < len && (text[i] == '-' || text[i] == '?') &&
                       (text[i + 1] == ' ' || text[i + 1] == '\n')) {
                    dashes++;
                    i += 2;
                    while (i < len && text[i] == ' ') i++;
                }
                depth = nindent + dashes;
            }
        }
        /* The rest of the line: brackets, quotes, comments. */
        int at_token = 1; /* a quote here starts a quoted scalar */
        while (i < len && text[i] != '\n') {
            char c = text[i];
            if (at_token && (c == '"' || c == '\'')) {
                i = skip_quoted(text, len, i, &line);
                at_token = 0;
                continue;
            }
            if (c == '#' && (i == ls || text[i - 1] == ' ' || text[i - 1] == '\t')) {
                while (i < len && text[i] != '\n') i++;
                break;
            }
            if (c == '[' || c == '{') {
                flow++;
            } else if ((c == ']' || c == '}') && flow > 0) {
                flow--;
            } else if (c == ',' && flow > 0) {
                items++;
            }
            if (depth + flow > GS_YAML_MAX_DEPTH || nindent > GS_YAML_MAX_DEPTH)
                return gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL,
                                    "YAML nested more than %d levels deep", GS_YAML_MAX_DEPTH);
            at_token = c == ' ' || c == '[' || c == '{' || c == ',' || c == ':' || c == '-' || c == '?';
            i++;
        }
        if (depth + flow > GS_YAML_MAX_DEPTH || nindent > GS_YAML_MAX_DEPTH)
            return gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL,
                                "YAML nested more than %d levels deep", GS_YAML_MAX_DEPTH);
        if (items > GS_YAML_MAX_ITEMS)
            return gs_error_set(err, GS_ERR_INPUT, origin, from_set ? 0 : line, NULL,
                                "more than %d YAML entries (lines and list items); a scene needs a few hundred",
                                GS_YAML_MAX_ITEMS);
        if (i < len) {
            i++;
            line++;
        }
    }
    return 0;
}
