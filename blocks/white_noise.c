/*
 * white_noise.c -- band-limited white noise: a new Gaussian value every
 * sample_time, held in between (as Simulink's Band-Limited White Noise).
 *
 * The parameter `psd` is the height of the power spectral density of
 * the white noise the block stands for (two-sided, in unit^2/Hz: a
 * continuous white noise of intensity psd has autocorrelation
 * psd delta(tau)).  Held for T = sample_time, its samples must then have
 *     variance = psd / T,
 * so that the held signal's PSD, psd sinc^2(f T) (two-sided), is psd at
 * frequencies well below 1/T; sampled at exactly 1/T (a psd block with
 * sample_rate = 1/T) the samples are white with one-sided density
 * 2 psd at every frequency up to 1/(2T).  Choose T well below the
 * fastest time constant the noise drives, as for Simulink's block.
 *
 * The block is discrete (hits at offset + k T): its value at hit k is
 * sqrt(psd / T) times bs_random_normal(seed, k), a pure function of the
 * seed and k, so the same seed gives the same run bit for bit (and a
 * later start time the same values at the same times).  Between hits the
 * engine holds the output.
 */
#include <math.h>

#include "blocksim/block.h"

enum { P_PSD, P_SAMPLE_TIME, P_SEED, P_MEAN, P_OFFSET };

static const bs_param_spec params[] = {
    {"psd", BS_P_NUMBER, "1", 0, "noise power: two-sided PSD height (unit^2/Hz); variance = "
     "psd / sample_time"},
    {"sample_time", BS_P_NUMBER, "0.01", 0, "how long each value is held (s, > 0)"},
    {"seed", BS_P_NUMBER, "0", 0, "which sequence: a whole number from 0 to 2^53"},
    {"mean", BS_P_NUMBER, "0", 0, "added to every value"},
    {"offset", BS_P_NUMBER, "0", 0, "time of the first hit, in [0, sample_time) (s)"},
    {0}
};

static int setup(bs_setup *s)
{
    const bs_value *psd = bs_setup_param(s, P_PSD), *seed = bs_setup_param(s, P_SEED);
    if (!(psd->num >= 0 && isfinite(psd->num)))
        return bs_setup_error(s, psd, "psd must be a finite number >= 0, not %g", psd->num);
    if (!(seed->num >= 0 && seed->num <= 0x1p53 && seed->num == floor(seed->num)))
        return bs_setup_error(s, seed, "seed must be a whole number from 0 to 2^53, not %g",
                              seed->num);
    if (bs_setup_ports(s, 0, 1) < 0)
        return -1;
    return bs_setup_sample_params(s, bs_setup_param(s, P_SAMPLE_TIME),
                                  bs_setup_param(s, P_OFFSET));
}

/* At hit k = (t - offset) / T, a whole number up to rounding (numbered
   0, 1, 2, ... from t = offset, and -1, -2, ... before it as the odd
   numbers 1, 3, ..., so that every hit of any run has its own). */
static void output(bs_ctx *c)
{
    const bs_value *p = c->p;
    double T = p[P_SAMPLE_TIME].num;
    double k = nearbyint((c->t - p[P_OFFSET].num) / T);
    unsigned long long hit = k >= 0 ? 2 * (unsigned long long)k
                                    : 2 * (unsigned long long)(-k) - 1;
    double sigma = sqrt(p[P_PSD].num / T);
    c->y[0][0] = p[P_MEAN].num +
                 sigma * bs_random_normal((unsigned long long)p[P_SEED].num, hit);
}

const bs_block_type bs_white_noise_block = {
    .name = "white_noise",
    .summary = "band-limited white noise: a Gaussian value every sample_time, held; variance "
               "psd / sample_time; seeded",
    .params = params,
    .setup = setup,
    .widths = bs_widths_scalar,
    .output = output,
};
