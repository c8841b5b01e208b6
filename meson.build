project('blocksim', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : ['c_std=c11', 'warning_level=3', 'werror=true',
                     'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
if get_option('fuzz')
  # every object carries libFuzzer's coverage hooks; the harnesses link
  # the fuzzer's own main (tests/fuzz/meson.build)
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang (CC=clang meson setup ...)')
  endif
  add_project_arguments('-fsanitize=fuzzer-no-link', language : 'c')
endif
# Tables (a block's parameters, a command's options) are written
# positionally and leave their trailing optional fields out (a parameter's
# `choices`), which -Wextra's missing-field-initializers would refuse.
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-Wshadow', '-Wstrict-prototypes',
                      '-Wmissing-prototypes', '-Wno-unused-parameter',
                      '-Wno-missing-field-initializers', language : 'c')

m_dep = cc.find_library('m')
threads_dep = dependency('threads')
yaml_dep = dependency('yaml-0.1')
plplot_dep = dependency('plplot')
# Debian's libsundials-dev 6.4 ships CMake configs and no pkg-config files;
# the libraries and headers sit in the default paths, so find them directly.
sundials_libs = []
# Newton's linear solvers: dense, band, KLU (sparse LU from SuiteSparse,
# whose klu.h Debian puts under suitesparse/) and SPGMR (matrix-free).
foreach lib : ['sundials_cvode', 'sundials_nvecserial', 'sundials_sunmatrixdense',
               'sundials_sunlinsoldense', 'sundials_sunmatrixband', 'sundials_sunlinsolband',
               'sundials_sunmatrixsparse', 'sundials_sunlinsolklu', 'sundials_sunlinsolspgmr',
               'sundials_sunnonlinsolfixedpoint', 'klu']
  sundials_libs += cc.find_library(lib)
endforeach
if not cc.has_header('cvode/cvode.h')
  error('SUNDIALS CVODE headers not found: install libsundials-dev')
endif
suitesparse_inc = '/usr/include/suitesparse'
if not cc.has_header('klu.h', args : '-I' + suitesparse_inc)
  error('KLU headers not found: install libsuitesparse-dev')
endif
sundials_dep = declare_dependency(dependencies : sundials_libs,
  compile_args : ['-I' + suitesparse_inc])

# engine/include holds the public headers (blocksim/*.h); engine/ itself is
# the root of the private ones ("base/expr.h", "model/model.h", ...).
engine_inc = include_directories('engine/include', 'engine')
subdir('engine/include/blocksim')   # version.h, from project()'s version

# numfmt.c's powers of ten and floor-logarithm formulas, computed and
# checked exactly on the build machine (engine/base/numfmt_gen.c); the
# project arguments above are the host's, so its warnings are repeated.
numfmt_gen = executable('numfmt_gen', 'engine/base/numfmt_gen.c', native : true,
  c_args : ['-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes'],
  dependencies : meson.get_compiler('c', native : true).find_library('m'))
numfmt_table = custom_target('numfmt_table.h', output : 'numfmt_table.h',
  command : [numfmt_gen, '@OUTPUT@'])

engine_src = files(
  # base: what every stage uses
  'engine/base/arena.c',
  'engine/base/dl.c',
  'engine/base/memory.c',
  'engine/base/error.c',
  'engine/base/expr.c',
  'engine/base/expr_parse.c',
  'engine/base/expr_compile.c',
  'engine/base/expr_program.c',
  'engine/base/names.c',
  'engine/base/numfmt.c',
  'engine/base/random.c',
  # diagram: YAML (or C calls) -> plain data
  'engine/diagram/diagram.c',
  'engine/diagram/load_yaml.c',
  'engine/diagram/subsystem.c',
  'engine/diagram/wiring.c',
  'engine/diagram/swap.c',
  # model: diagram -> resolved, checked, scheduled
  'engine/model/build.c',
  'engine/model/params.c',
  'engine/model/ports.c',
  'engine/model/schedule.c',
  'engine/model/scopes.c',
  'engine/model/parts.c',
  # run: model -> results
  'engine/run/sim.c',
  'engine/run/solver.c',
  'engine/run/jacobian.c',
  'engine/run/events.c',
  'engine/run/discrete.c',
  'engine/run/history.c',
  'engine/run/context.c',
  'engine/run/results.c',
  'engine/run/files.c',
  'engine/run/formats.c',
  # analysis: model -> linear system, modes, transfer functions
  'engine/analysis/linearize.c',
  'engine/analysis/linalg.c',
)

blocks_src = files(
  'blocks/registry.c',
  # what a family of blocks shares (not block types: registry.c lists none)
  'blocks/family_lti.c',
  'blocks/family_modes.c',
  'blocks/family_pid.c',
  'blocks/family_states.c',
  'blocks/constant.c',
  'blocks/step.c',
  'blocks/sine.c',
  'blocks/clock.c',
  'blocks/ramp.c',
  'blocks/pulse.c',
  'blocks/chirp.c',
  'blocks/from_csv.c',
  'blocks/white_noise.c',
  'blocks/road_bump.c',
  'blocks/road_iso8608.c',
  'blocks/lookup_table.c',
  'blocks/gain.c',
  'blocks/sum.c',
  'blocks/product.c',
  'blocks/fcn.c',
  'blocks/saturation.c',
  'blocks/dead_zone.c',
  'blocks/relay.c',
  'blocks/abs.c',
  'blocks/sign.c',
  'blocks/min_max.c',
  'blocks/switch.c',
  'blocks/coulomb_friction.c',
  'blocks/integrator.c',
  'blocks/transfer_function.c',
  'blocks/state_space.c',
  'blocks/transport_delay.c',
  'blocks/derivative.c',
  'blocks/pid.c',
  'blocks/zero_order_hold.c',
  'blocks/unit_delay.c',
  'blocks/discrete_integrator.c',
  'blocks/discrete_transfer_function.c',
  'blocks/discrete_state_space.c',
  'blocks/discrete_pid.c',
  'blocks/mux.c',
  'blocks/demux.c',
  'blocks/scope.c',
  'blocks/psd.c',
  'blocks/stop.c',
)

# Libraries opened when first needed (blocksim/library.h), not linked: each
# drags in libraries of its own that a run, a check or --version would
# load for nothing (LAPACKE: LAPACK, BLAS, libgfortran and libquadmath;
# FFTW: itself, 2 MB; libmatio: HDF5 and some thirty more).  What the build
# takes from each is its header (types and prototypes) and the soname the
# linker would have recorded, read from the library pkg-config finds.
# The compile arguments are taken as text, not as a partial dependency,
# which blocksim.pc would list in Requires.private: a static link of
# libblocksim.a needs none of these libraries.
pkg_config = find_program('pkg-config')
readelf = find_program('readelf')
lazy_args = []
foreach lib : [
    # pkg-config name, library, prefix of its defines, Debian 12's package
    ['lapacke', 'lapacke', 'BS_LAPACKE', 'liblapacke'],
    ['fftw3', 'fftw3', 'BS_FFTW', 'libfftw3-double3'],
    ['matio', 'matio', 'BS_MATIO', 'libmatio11'],
    ['libmicrohttpd', 'microhttpd', 'BS_MICROHTTPD', 'libmicrohttpd12']]
  file = dependency(lib[0]).get_variable(pkgconfig : 'libdir') / ('lib' + lib[1] + '.so')
  dynamic = run_command(readelf, '--dynamic', file, check : true,
                        env : {'LC_ALL' : 'C'}).stdout()
  if not dynamic.contains('Library soname: [')
    error('@0@ has no soname (readelf --dynamic): it cannot be opened by name'.format(file))
  endif
  soname = dynamic.split('Library soname: [')[1].split(']')[0]
  lazy_args += run_command(pkg_config, '--cflags', lib[0], check : true).stdout().strip().split()
  lazy_args += ['-D@0@_SONAME="@1@"'.format(lib[2], soname),
                '-D@0@_PACKAGE="@1@"'.format(lib[2], lib[3])]
endforeach
lazy_dep = declare_dependency(compile_args : lazy_args)
dl_dep = cc.find_library('dl', required : false)
engine_deps = [m_dep, threads_dep, yaml_dep, sundials_dep, lazy_dep, dl_dep]

# One set of objects, two libraries: the shared one is what is installed
# and what the blocksim program uses, exporting only the public API
# (everything else is built with hidden visibility); the static one is
# what tests of the engine's internals link against.
libblocksim = both_libraries('blocksim', engine_src, numfmt_table, blocks_src,
  include_directories : engine_inc,
  dependencies : engine_deps,
  gnu_symbol_visibility : 'hidden',
  version : meson.project_version(),
  install : true)

public_inc = include_directories('engine/include')
# The public API: headers under engine/include/blocksim, the shared library.
blocksim_dep = declare_dependency(link_with : libblocksim.get_shared_lib(),
  include_directories : public_inc)
# The static library with the public headers only (the tests), and with
# the private ones too (tests of internals: "base/expr.h" ...).
blocksim_static_dep = declare_dependency(link_with : libblocksim.get_static_lib(),
  include_directories : public_inc, dependencies : engine_deps)
blocksim_internal_dep = declare_dependency(link_with : libblocksim.get_static_lib(),
  include_directories : engine_inc, dependencies : engine_deps)

install_headers('engine/include/blocksim/blocksim.h', 'engine/include/blocksim/block.h',
  'engine/include/blocksim/error.h', 'engine/include/blocksim/library.h', version_h,
  subdir : 'blocksim')
pkgconfig = import('pkgconfig')
pkgconfig.generate(libblocksim,
  name : 'blocksim',
  description : 'block-diagram simulation engine (YAML diagrams, SUNDIALS CVODE)',
  url : 'https://example.invalid/blocksim')

# The plotting code (PLplot) is a module the blocksim program opens only
# when it draws (tools/plot_loader.c): a run, a check or --version never
# loads PLplot and what it pulls in.  The tests link the code directly.
cli_src = files('tools/cli.c', 'tools/options.c', 'tools/json.c', 'tools/run_json.c',
                'tools/plot_defaults.c')
plot_src = files('tools/plot.c', 'tools/plot_figure.c', 'tools/plot_layout.c',
                 'tools/plot_draw.c')
plot_module_dir = get_option('libdir') / 'blocksim'
plot_module = shared_module('blocksim-plot', plot_src, cli_src,
  name_prefix : '',
  dependencies : [blocksim_dep, plplot_dep, m_dep],
  gnu_symbol_visibility : 'hidden',
  install : true, install_dir : plot_module_dir)
# the module relative to the program, wherever the install's prefix is
plot_module_relative = run_command('python3', '-c',
  'import os, sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))',
  get_option('prefix') / plot_module_dir / 'blocksim-plot.so',
  get_option('prefix') / get_option('bindir'), check : true).stdout().strip()
# The lab (tools/cmd_lab.c, lab_*.c): an HTTP server on libmicrohttpd
# (opened when the lab starts, see the libraries above), its page (tools/lab/index.html) compiled in as bytes by a build-machine
# program, the charting library read at start from where Debian's
# libjs-dygraphs installs it (-Ddygraphs_dir=... elsewhere).
lab_embed = executable('lab_embed', 'tools/lab/embed.c', native : true,
  c_args : ['-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes'])
lab_page = custom_target('lab_page.c', input : 'tools/lab/index.html', output : 'lab_page.c',
  command : [lab_embed, '@INPUT@', '@OUTPUT@', 'lab_page'])
lab_src = files('tools/cmd_lab.c', 'tools/lab_http.c', 'tools/lab_api.c', 'tools/lab_runs.c',
                'tools/lab_series.c', 'tools/json_read.c')

blocksim_exe = executable('blocksim', 'tools/blocksim.c', cli_src, 'tools/plot_loader.c',
  'tools/lsan_hooks.c',
  'tools/cmd_plot.c', 'tools/cmd_sweep.c', 'tools/sweep_table.c',
  'tools/cmd_analysis.c', 'tools/analysis_parts.c', 'tools/cmd_modes.c', 'tools/report.c',
  'tools/cmd_graph.c', 'tools/cmd_schema.c', lab_src, lab_page,
  c_args : ['-DBS_PLOT_MODULE_RELATIVE="@0@"'.format(plot_module_relative),
            '-DBS_DYGRAPHS_DIR="@0@"'.format(get_option('dygraphs_dir'))],
  dependencies : [blocksim_dep, m_dep, cc.find_library('dl'), lazy_dep, threads_dep],
  install : true,
  install_rpath : get_option('prefix') / get_option('libdir'))

subdir('tests')
subdir('bench')
subdir('examples')
if get_option('fuzz')
  subdir('tests/fuzz')
endif
