/* yaml_bounds: limits a YAML text must keep before libyaml sees it. libyaml
 * spends time quadratic in the nesting depth (its simple-key bookkeeping)
 * and about 70 bytes of memory per byte of a long list before the tree's
 * own depth and node limits can act, so a hostile 200 KB file took a
 * minute and a large one exhausted memory. A cheap scan of the raw bytes
 * refuses such texts first: NUL bytes (with their line), nesting deeper
 * than GS_YAML_MAX_DEPTH, more than GS_YAML_MAX_ITEMS entries. */
#ifndef GS_YAML_BOUNDS_H
#define GS_YAML_BOUNDS_H

#include <stddef.h>

#include "../sim/error.h"

#define GS_YAML_MAX_BYTES (1L << 20) /* a scene or vehicle file; shipped ones are < 4 KB */
/* Nesting as the scan measures it (block indentation levels + "- " on one
 * line + open brackets). It can count a wrapped scalar's continuation as a
 * level, so it is twice the tree's limit of 32. */
#define GS_YAML_MAX_DEPTH 64
#define GS_YAML_MAX_ITEMS 100000 /* lines + flow commas: an upper bound of the entries */

/* 0 if text[0..len) is within the limits, else -1 with err (GS_ERR_INPUT)
 * naming origin and the line (0 when from_set). */
int gs_yaml_bounds_check(const char *text, size_t len, const char *origin, int from_set, gs_error *err);

/* 1-based line of byte offset in text (for libyaml's reader errors, which
 * give an offset and no line). */
int gs_yaml_line_of(const char *text, size_t len, size_t offset);

#endif
