/*
 * registry.c -- the table of block types.  A new block type is one new
 * file in blocks/ plus one line here (and one in meson.build).
 */
#include <string.h>

#include "blocksim/block.h"

extern const bs_block_type bs_constant_block, bs_step_block, bs_sine_block,
    bs_clock_block, bs_gain_block, bs_sum_block, bs_product_block,
    bs_integrator_block, bs_transfer_function_block, bs_state_space_block,
    bs_mux_block, bs_demux_block, bs_scope_block, bs_psd_block,
    bs_saturation_block, bs_dead_zone_block, bs_relay_block, bs_abs_block, bs_sign_block,
    bs_zero_order_hold_block, bs_unit_delay_block, bs_discrete_integrator_block,
    bs_discrete_transfer_function_block, bs_discrete_state_space_block,
    bs_transport_delay_block, bs_min_max_block, bs_switch_block, bs_coulomb_friction_block,
    bs_derivative_block, bs_pid_block, bs_discrete_pid_block, bs_stop_block, bs_fcn_block,
    bs_ramp_block, bs_pulse_block, bs_chirp_block, bs_lookup_table_block, bs_from_csv_block,
    bs_white_noise_block, bs_road_bump_block, bs_road_iso8608_block;

const bs_block_type *const bs_block_types[] = {
    /* sources */
    &bs_constant_block,
    &bs_step_block,
    &bs_sine_block,
    &bs_clock_block,
    &bs_ramp_block,
    &bs_pulse_block,
    &bs_chirp_block,
    &bs_from_csv_block,
    &bs_white_noise_block,
    &bs_road_bump_block,
    &bs_road_iso8608_block,
    /* math */
    &bs_gain_block,
    &bs_sum_block,
    &bs_product_block,
    &bs_fcn_block,
    /* lookup tables */
    &bs_lookup_table_block,
    /* discontinuities (zero crossings) */
    &bs_saturation_block,
    &bs_dead_zone_block,
    &bs_relay_block,
    &bs_abs_block,
    &bs_sign_block,
    &bs_min_max_block,
    &bs_switch_block,
    &bs_coulomb_friction_block,
    /* continuous */
    &bs_integrator_block,
    &bs_transfer_function_block,
    &bs_state_space_block,
    &bs_transport_delay_block,
    &bs_derivative_block,
    &bs_pid_block,
    /* discrete */
    &bs_zero_order_hold_block,
    &bs_unit_delay_block,
    &bs_discrete_integrator_block,
    &bs_discrete_transfer_function_block,
    &bs_discrete_state_space_block,
    &bs_discrete_pid_block,
    /* routing */
    &bs_mux_block,
    &bs_demux_block,
    /* sinks */
    &bs_scope_block,
    &bs_psd_block,
    &bs_stop_block,
    NULL
};

/* Names a student may reach for that are another block's: the loader's
   "did you mean" answers with the block that does it.  An entry whose
   block is not registered is skipped. */
static const struct {
    const char *alias, *type;
} aliases[] = {
    {"max", "min_max"}, {"min", "min_max"}, {"maximum", "min_max"}, {"minimum", "min_max"},
    {"limiter", "saturation"}, {"saturate", "saturation"}, {"limit", "saturation"},
    {"clip", "saturation"}, {"deadband", "dead_zone"}, {"deadzone", "dead_zone"},
    {"hysteresis", "relay"}, {"absolute", "abs"}, {"signum", "sign"}, {"sgn", "sign"},
    {"pid_controller", "pid"}, {"controller", "pid"}, {"delay", "transport_delay"},
    {"time_delay", "transport_delay"}, {"zoh", "zero_order_hold"}, {"sample_hold",
    "zero_order_hold"}, {"z1", "unit_delay"}, {"memory", "unit_delay"},
    {"tf", "transfer_function"}, {"ss", "state_space"}, {"dtf", "discrete_transfer_function"},
    {"noise", "white_noise"}, {"random", "white_noise"}, {"lookup", "lookup_table"},
    {"table", "lookup_table"}, {"interpolate", "lookup_table"}, {"square", "pulse"},
    {"square_wave", "pulse"}, {"sweep", "chirp"}, {"csv", "from_csv"}, {"file", "from_csv"},
    {"bump", "road_bump"}, {"road", "road_iso8608"}, {"expression", "fcn"},
    {"function", "fcn"}, {"math", "fcn"}, {"multiply", "product"}, {"divide", "product"},
    {"add", "sum"}, {"subtract", "sum"}, {"plus", "sum"}, {"scale", "gain"},
    {"amplifier", "gain"}, {"integrate", "integrator"}, {"differentiator", "derivative"},
    {"time", "clock"}, {"source", "constant"}, {"oscilloscope", "scope"},
    {"spectrum", "psd"}, {"fft", "psd"}, {"concat", "mux"}, {"split", "demux"},
    {"end", "stop"}, {"terminate", "stop"},
};

const char *bs_block_type_alias(const char *name)
{
    for (size_t i = 0; i < sizeof aliases / sizeof aliases[0]; i++)
        if (strcmp(aliases[i].alias, name) == 0 && bs_find_block_type(aliases[i].type))
            return aliases[i].type;
    return NULL;
}

const bs_block_type *bs_find_block_type(const char *name)
{
    for (int i = 0; bs_block_types[i]; i++)
        if (strcmp(bs_block_types[i]->name, name) == 0)
            return bs_block_types[i];
    return NULL;
}
