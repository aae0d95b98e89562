# The command-line tools.  cli.c holds what they share (exit statuses,
# strict number parsing, atomic output; see cli.h); it is tool-internal and
# not installed.  Each tool is exposed as <name>_exe for tests/.
cli_sources = files('cli.c')

# h5in.c and h5out.c, the tools' HDF5 reader and writer, call HDF5's
# high-level H5LT functions, which are a library of their own, hdf5_hl
# (Debian: libhdf5_serial_hl, in libhdf5-dev).  Meson's hdf5 dependency
# links it when it lies beside libhdf5, as Debian's does; else it is
# looked for by name.  Only the tools need it: libadem does no HDF5.
hdf5_hl_test = '''#include <hdf5.h>
#include <hdf5_hl.h>
int main(void) { return H5LTfind_attribute(0, "x") > 0; }
'''
if cc.links(hdf5_hl_test, dependencies : hdf5_dep,
            name : 'HDF5 high-level library (H5LT) with the hdf5 dependency')
  hdf5_hl_dep = hdf5_dep
else
  hdf5_hl_lib = cc.find_library('hdf5_serial_hl', required : false,
                                has_headers : ['hdf5_hl.h'],
                                header_dependencies : hdf5_dep)
  if not hdf5_hl_lib.found()
    hdf5_hl_lib = cc.find_library('hdf5_hl', has_headers : ['hdf5_hl.h'],
                                  header_dependencies : hdf5_dep)
  endif
  hdf5_hl_dep = declare_dependency(dependencies : [hdf5_hl_lib, hdf5_dep])
endif

adem_table_exe = executable('adem-table', 'adem-table.c', 'h5out.c', cli_sources,
  dependencies : [adem_dep, hdf5_hl_dep],
  install : true)

# adem-deposit: the deposition (doc/model.md §8), its command line and
# checkpoints (deposit_setup.c), its configuration (config.c) and its
# result file (result.c, on h5out.c: files built in memory, written
# atomically).
adem_deposit_exe = executable('adem-deposit',
  'adem-deposit.c', 'deposit_setup.c', 'config.c', 'result.c', 'h5in.c',
  'h5out.c', 'json.c', cli_sources,
  dependencies : [adem_dep, hdf5_hl_dep, m_dep],
  install : true)

# adem-collide: the command line (adem-collide.c), the experiment
# (collide_run.c) and its report (collide_report.c); collide.h joins them.
adem_collide_exe = executable('adem-collide', 'adem-collide.c',
  'collide_run.c', 'collide_report.c', cli_sources,
  dependencies : [adem_dep, m_dep],
  install : true)

# Fuzz targets for adem-deposit's configuration parser and command line
# (config.c, deposit_setup.c; fuzz/README.md; built by fuzz/run.sh).  libFuzzer comes with clang, so
# -Dfuzz=true needs CC=clang.  The library's sources are compiled into each
# target, so that coverage guidance and the sanitizers reach the
# validation code config_resolve() calls; OpenMP is left out.
if get_option('fuzz')
  if cc.get_id() != 'clang'
    error('-Dfuzz=true needs clang (libFuzzer): configure with CC=clang')
  endif
  fuzz_flags = ['-fsanitize=fuzzer,address,undefined',
                '-fno-sanitize-recover=all', '-fno-omit-frame-pointer']
  fuzz_common = [files('config.c', '../fuzz/fuzz_check.c'), cli_sources,
                 adem_sources, version_h]
  fuzz_config_exe = executable('fuzz_config',
    '../fuzz/fuzz_config.c', fuzz_common,
    include_directories : adem_internal_inc,
    c_args : fuzz_flags, link_args : fuzz_flags,
    dependencies : [gsl_dep, m_dep])
  fuzz_args_exe = executable('fuzz_args',
    '../fuzz/fuzz_args.c', 'deposit_setup.c', 'h5in.c', 'h5out.c',
    fuzz_common,
    include_directories : [adem_internal_inc, include_directories('.')],
    c_args : fuzz_flags, link_args : fuzz_flags,
    dependencies : [gsl_dep, hdf5_hl_dep, m_dep])
endif

# adem-analyze: the packing measures of doc/model.md §9 for an existing
# adem-deposit result, read by result.c; h5in.c reads HDF5 files that may
# be hostile, with a message for every way they can be wrong (h5in.h).
adem_analyze_exe = executable('adem-analyze',
  'adem-analyze.c', 'result.c', 'h5in.c', 'h5out.c', 'json.c', cli_sources,
  dependencies : [adem_dep, hdf5_hl_dep, gsl_dep, m_dep],
  install : true)

# adem-sweep: parameter studies of adem-deposit runs (sweep.c reads and
# expands the sweep file through config.c; every case is an adem-deposit
# child process).  With MPI (-Dmpi, auto) the cases can be spread over
# the ranks of mpirun; without it the same tool runs them with -j local
# workers.
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
adem_sweep_exe = executable('adem-sweep',
  'adem-sweep.c', 'sweep.c', 'config.c', 'h5out.c', cli_sources,
  c_args : mpi_dep.found() ? ['-DADEM_SWEEP_MPI'] : [],
  dependencies : [adem_dep, hdf5_hl_dep, m_dep, mpi_dep],
  install : true)
