/* rng: PCG32 and its transforms; see rng.h. */
#include "rng.h"

#include "detmath.h"

#include <math.h>

static const uint64_t PCG_MULT = 6364136223846793005ull;

uint32_t gs_rng_u32(gs_rng *rng)
{
    uint64_t old = rng->state;
    rng->state = old * PCG_MULT + rng->inc;
    uint32_t xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
}

void gs_rng_seed(gs_rng *rng, uint64_t seed, uint64_t stream)
{
    rng->state = 0u;
    rng->inc = (stream << 1u) | 1u;
    gs_rng_u32(rng);
    rng->state += seed;
    gs_rng_u32(rng);
}

double gs_rng_uniform(gs_rng *rng)
{
    uint64_t hi = gs_rng_u32(rng) >> 5; /* 27 bits */
    uint64_t lo = gs_rng_u32(rng) >> 6; /* 26 bits */
    return (double)((hi << 26) | lo) * 0x1p-53;
}

double gs_rng_normal(gs_rng *rng)
{
    for (;;) {
        double x = 2.0 * gs_rng_uniform(rng) - 1.0;
        double y = 2.0 * gs_rng_uniform(rng) - 1.0;
        double s = x * x + y * y;
        if (s > 0.0 && s < 1.0) return x * sqrt(-2.0 * gs_log(s) / s); /* sqrt is exactly rounded */
    }
}
