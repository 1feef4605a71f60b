/* rng: PCG32 (O'Neill 2014, XSH-RR output on a 64-bit LCG) and the uniform
 * and normal transforms used for the sea. Written here, not taken from the C
 * library, so that one seed gives the same sea with every compiler and libc. */
#ifndef GS_RNG_H
#define GS_RNG_H

#include <stdint.h>

typedef struct gs_rng {
    uint64_t state;
    uint64_t inc;
} gs_rng;

/* stream selects an independent sequence for the same seed. */
void gs_rng_seed(gs_rng *rng, uint64_t seed, uint64_t stream);
uint32_t gs_rng_u32(gs_rng *rng);
/* Uniform on [0, 1) with 53 random bits. */
double gs_rng_uniform(gs_rng *rng);
/* Standard normal (Marsaglia polar method on gs_log). */
double gs_rng_normal(gs_rng *rng);

#endif
