/* test_list.h -- every test, once.  X(name) for void name(void). */

/* expressions and polynomials: test_expr.c */
X(test_expr_numbers)
X(test_expr_precedence)
X(test_expr_functions)
X(test_expr_constants)
X(test_expr_variables)
X(test_expr_syntax_errors)
X(test_expr_name_errors)
X(test_expr_math_errors)
X(test_expr_logic)
X(test_expr_closest_name)
X(test_expr_programs)
X(test_expr_program_errors)
X(test_expr_poly_expand)
X(test_expr_poly_suspension)
X(test_expr_poly_errors)

/* shortest round-trip number text (engine/base/numfmt.c): test_numfmt.c */
X(test_numfmt_edge_cases)
X(test_numfmt_powers_of_two)
X(test_numfmt_random_bits)
X(test_numfmt_random_short)

/* blocks, one model each: test_blocks.c */
X(test_blocks_integrate)
X(test_blocks_step_corner)
X(test_blocks_lag)
X(test_blocks_override)
X(test_blocks_proper_tf)
X(test_blocks_tf_nonmonic)
X(test_blocks_mass_spring)
X(test_blocks_mass_spring_tf)
X(test_blocks_mass_spring_ss)
X(test_blocks_vector_integrator)
X(test_blocks_sum_product)
X(test_blocks_mux_demux)
X(test_blocks_bad_params)

/* zero crossings and modes: test_hybrid.c */
X(test_hybrid_bouncing_ball)
X(test_hybrid_relay)
X(test_hybrid_saturation)
X(test_hybrid_abs_sine)
X(test_hybrid_zeno)
X(test_hybrid_switching)
X(test_hybrid_vectors)
X(test_hybrid_filters)
X(test_hybrid_stop)
X(test_hybrid_linearize)
X(test_hybrid_cli_events)
X(test_hybrid_ball_solvers)
X(test_hybrid_chain_solvers)

/* the fcn block: values, switches as events, the quarter car: test_fcn.c */
X(test_fcn_values)
X(test_fcn_events)
X(test_fcn_vector_events)
X(test_fcn_quarter_car)
X(test_fcn_asymmetric_damper)
X(test_fcn_active_suspension)

/* sample times and discrete states: test_discrete.c */
X(test_discrete_difference)
X(test_discrete_zoh_loop)
X(test_discrete_no_drift)
X(test_discrete_multirate)
X(test_discrete_counter)
X(test_discrete_late_start)

/* transport delays: test_delay.c */
X(test_delay_sine)
X(test_delay_step)
X(test_delay_zero_initial)
X(test_delay_suspension)
X(test_delay_settled_start)

/* sources (issue 8): test_sources.c */
X(test_sources_edges)
X(test_sources_pulse_no_drift)
X(test_sources_pulse_json)
X(test_sources_lookup)
X(test_sources_csv)
X(test_sources_csv_distance)
X(test_sources_white_noise)
X(test_sources_noise_values)
X(test_sources_from_t0)
X(test_sources_bump)
X(test_sources_iso8608)
X(test_suspension_bump)
X(test_swap_speed_bump)
X(test_suspension_random_road)

/* sinks (scope, psd): test_sinks.c */
X(test_sinks_periodogram)
X(test_sinks_welch)
X(test_sinks_spectra)
X(test_sinks_scope)
X(test_sinks_scope_labels)
X(test_sinks_many_tables)

/* tables as .npy and .mat files: test_formats.c */
X(test_formats_npy)
X(test_formats_mat)
X(test_formats_mat_second_reader)
X(test_formats_cli)

/* engine: loading, scheduling, solver: test_engine.c */
X(test_engine_schedule_order)
X(test_engine_adams)
X(test_engine_stop_time_and_rerun)
X(test_engine_solver_failure)
X(test_engine_init_failure_keeps_files)
X(test_engine_same_file)
X(test_engine_stop_off_grid)
X(test_engine_not_a_number)
X(test_engine_stale_files)
X(test_engine_start_time)
X(test_engine_max_step)
X(test_engine_steady_fraction)
X(test_engine_defaults)

/* Newton's linear solvers, the Jacobian's structure: test_jacobian.c,
   internal/test_jacobian_exact.c */
X(test_jacobian_solvers_agree)
X(test_jacobian_auto)
X(test_jacobian_colours)
X(test_jacobian_reordered)
X(test_jacobian_cli)
X(test_jacobian_exact_linear)
X(test_jacobian_exact_nonlinear)

/* one model, many runs: test_runs.c */
X(test_runs_two_threads)
X(test_runs_ten_thousand)
X(test_runs_diagram_from_c)
X(test_runs_diagram_from_c_errors)
X(test_runs_parameter_ranges)

/* faults outside the model: test_faults.c */
X(test_faults_disk_full)
X(test_faults_sigterm_run)
X(test_faults_sighup_run)
X(test_faults_sigterm_sweep)

/* limits and refusals: test_limits.c */
X(test_limits_every_bad_model_says_why)
X(test_limits_every_block_type_from_defaults)
X(test_limits_dense_jacobian)
X(test_limits_out_of_address_space)
X(test_limits_file_size)
X(test_limits_not_a_file)

/* bad models: test_bad.c */
X(test_bad_models)
X(test_bad_overrides)

/* subsystems: test_subsystems.c */
X(test_subsystems_flat_twin)
X(test_subsystems_lib_study)
X(test_subsystems_scopes)
X(test_subsystems_inline)
X(test_subsystems_names)
X(test_subsystems_swaps)
X(test_subsystems_parts)

/* blocksim graph: test_graph.c */
X(test_graph_dot_matches_model)
X(test_graph_svg)
X(test_graph_problems)
X(test_graph_collapse)

/* blocksim schema: test_schema.c */
X(test_schema_current)
X(test_schema_validates)

/* libraries opened when first needed: internal/test_dl.c, test_linking.c */
X(test_dl_missing_library)
X(test_dl_missing_symbol)
X(test_dl_threads)
/* blocks filled at once: internal/test_memory.c */
X(test_memory_filled)
X(test_linking_needed)
X(test_linking_loaded_when_needed)

/* the docs' pasted output is the program's: test_docs.c */
X(test_docs_outputs)
X(test_docs_checker)

/* command line: test_cli.c */
X(test_cli_exit_codes)
X(test_cli_blocks)
X(test_cli_run_json)
X(test_cli_run_json_partial)
X(test_cli_run_json_null)
X(test_cli_run_json_events)
X(test_cli_run_options)
X(test_cli_check_schedule)
X(test_cli_file_failure)
X(test_cli_json_reader)
X(test_cli_solver_failure)
X(test_cli_signals)
X(test_cli_source_lines)

/* suspension study against the reference: test_suspension.c */
X(test_suspension_transfer_functions)
X(test_suspension_c3000)
X(test_suspension_c1000)
X(test_suspension_c6000)
X(test_suspension_mode2)
X(test_suspension_partd)
X(test_suspension_state_space)
X(test_suspension_asymmetric)
X(test_suspension_kerb)
X(test_suspension_zero_padded)

/* plots: test_plot.c */
X(test_plot_scope)
X(test_plot_psd)
X(test_plot_errors)
X(test_plot_run_option)
X(test_plot_partial)
X(test_plot_command)
X(test_plot_report)
X(test_plot_marks_by_part)
X(test_plot_freqresp_marks)
X(test_plot_refusals)
X(test_plot_units)
X(test_plot_spectra)
X(test_plot_windows)
X(test_plot_marks_and_bands)
X(test_plot_options)

/* sweep: test_sweep.c */
X(test_sweep_closed_form)
X(test_sweep_metrics)
X(test_sweep_ranges)
X(test_sweep_product_and_tie)
X(test_sweep_jobs)
X(test_sweep_shard_merge)
X(test_sweep_failed_variant)
X(test_sweep_keep_outputs)
X(test_sweep_writes_nothing)
X(test_sweep_signal_labels)
X(test_sweep_bad_arguments)

/* analysis: test_analysis.c */
X(test_analysis_operating_point)
X(test_analysis_linearize)
X(test_analysis_keep_states)
X(test_analysis_modes)
X(test_analysis_partd)
X(test_analysis_tf)
X(test_analysis_tf_blocks)
X(test_analysis_freqresp)
X(test_analysis_steady)
X(test_analysis_nonlinear)
X(test_analysis_freqresp_cli)
X(test_analysis_steady_phase)
X(test_analysis_at_state)
X(test_analysis_complex_modes)
X(test_analysis_cli_exit_codes)
X(test_analysis_cli_output)

/* the lab (blocksim lab, over HTTP and in a browser): test_lab.c */
X(test_lab_run_equals_cli)
X(test_lab_bad_requests)
X(test_lab_supersede_limits)
X(test_lab_many_clients)
X(test_lab_swap_and_graph)
X(test_lab_browser)
