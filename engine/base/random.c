/*
 * random.c -- counter-based random numbers for sources (block.h).
 *
 * The k-th number of a seed is a pure function of (seed, k): splitmix64's
 * finaliser (Steele, Lea and Flood, "Fast splittable pseudorandom number
 * generators", OOPSLA 2014: the 64-bit mix of Stafford's variant 13)
 * applied to the seed, and again to that plus k times the golden-ratio
 * increment.  Each application is a bijection of 64-bit words that passes
 * BigCrush as a generator on a counter, so distinct k give independent-
 * looking words, and a source may draw number k at its k-th hit without
 * keeping any state: the same seed gives the same run bit for bit, its
 * output() stays pure (it may be called twice at one time), and a run
 * that starts later sees the same numbers at the same times.
 *
 * Uniforms take the top 53 bits, shifted into (0, 1) by half a unit (so
 * log() of one is finite); normals are Box-Muller on uniforms 2k and
 * 2k + 1, the cosine branch (the sine branch's twin is not used, so that
 * normal k needs no neighbour).
 */
#include <math.h>
#include <stdint.h>

#include "blocksim/block.h"

static uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
    return z ^ (z >> 31);
}

static uint64_t word(uint64_t seed, uint64_t k)
{
    const uint64_t golden = UINT64_C(0x9e3779b97f4a7c15);
    return mix(mix(seed + golden) + (k + 1) * golden);
}

double bs_random_uniform(unsigned long long seed, unsigned long long k)
{
    return ((double)(word(seed, k) >> 11) + 0.5) * 0x1p-53;
}

double bs_random_normal(unsigned long long seed, unsigned long long k)
{
    static const double two_pi = 6.283185307179586476925286766559;
    double u1 = bs_random_uniform(seed, 2 * k), u2 = bs_random_uniform(seed, 2 * k + 1);
    return sqrt(-2.0 * log(u1)) * cos(two_pi * u2);
}
