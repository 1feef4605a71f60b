/* fuzz_util: what the fuzz harnesses share. Most readers take a path, so
 * the input is written to a per-process temporary file first; the others
 * take a NUL-terminated copy. Each harness defines LLVMFuzzerTestOneInput;
 * linked with -fsanitize=fuzzer it is a libFuzzer target, otherwise
 * fuzz_main.c runs it once per file given (the regression inputs in
 * tests/fuzz/, replayed by every build). */
#ifndef GS_FUZZ_UTIL_H
#define GS_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Writes data to $TMPDIR/glidesim-fuzz-<pid><suffix>; returns the path
 * (static buffer), or NULL if it cannot. */
const char *fuzz_write_temp(const uint8_t *data, size_t size, const char *suffix);

/* A NUL-terminated copy (free it). */
char *fuzz_cstr(const uint8_t *data, size_t size);

#endif
