# One test program, one registry (test_list.h).  Tests use the public API
# only; those of the engine's internals live in tests/internal/ and are the
# only ones built with the private headers (engine/) on their path.
internal_tests = static_library('internal_tests',
  'internal/test_expr.c', 'internal/test_numfmt.c', 'internal/test_jacobian_exact.c',
  'internal/test_dl.c', 'internal/test_memory.c',
  include_directories : include_directories('.'),
  dependencies : [blocksim_internal_dep])

test_src = files('run_tests.c', 'util.c', 'test_blocks.c',
                 'test_sinks.c', 'test_engine.c', 'test_bad.c', 'test_cli.c', 'test_suspension.c',
                 'test_plot.c', 'test_sweep.c', 'test_analysis.c', 'test_runs.c',
                 'test_faults.c', 'test_limits.c', 'test_subsystems.c', 'test_graph.c',
                 'test_schema.c', 'test_jacobian.c', 'test_formats.c', 'test_hybrid.c', 'test_fcn.c',
                 'test_discrete.c', 'test_delay.c', 'test_sources.c', 'test_lab.c', 'test_linking.c',
                 'test_cli_run.c', 'test_cli_signals.c', 'test_docs.c', 'json_read.c')
run_tests = executable('run_tests', test_src, plot_src, cli_src, '../tools/lsan_hooks.c',
  include_directories : include_directories('.', '../tools'),
  link_with : internal_tests,
  dependencies : [blocksim_static_dep, plplot_dep, dependency('matio')])
test('blocksim', run_tests,
  args : ['--blocksim', blocksim_exe.full_path(), '--srcdir', meson.project_source_root()],
  depends : [blocksim_exe], timeout : 1200, verbose : true)
