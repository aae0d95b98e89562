# One Check suite per library module, through the public
# headers only.  Each runs in seconds; long runs live in bench/.  (The
# top-level meson.build finds check_dep, under the option 'tests'.)

unit_suites = [
  'params',
  'jkr',
  'friction',
  'rolling',
  'contact',
  'cells',
  'packing',
  'errors',
]
# These run OpenMP with two threads; sharing two cores with another test
# makes every barrier wait for a descheduled thread, so they run alone.
threaded_suites = [
  'integrate',
  'deposit',
]

# The acceptance tests of doc/model.md §10 on full depositions (minutes each):
# suite 'slow', run by CI and by './test.sh --suite slow', not by ./test.sh.
# They run in order (priority), one at a time (so OpenMP's spinning wait,
# the default, costs nothing and gains the second core); 'absolute' reuses the L = 20
# r_p measurement of 'table_s2', and 'sleep_u0_10' the exact seed 1 of 'u0_10'.  'absolute' (doc/model.md §10) and 'table_s2'
# (measured: L = 40 r_p comes out looser, see test_slow.c) are expected to
# fail; meson reports an unexpected pass as a failure.
test_slow_exe = executable('test_slow', 'test_slow.c',
  dependencies : [adem_dep, check_dep, gsl_dep, m_dep])
test('table_s2', test_slow_exe, args : ['table_s2'], suite : 'slow',
     timeout : 3600, is_parallel : false, priority : 30, should_fail : true)
test('u0_10', test_slow_exe, args : ['u0_10'], suite : 'slow',
     timeout : 3600, is_parallel : false, priority : 20)
test('sleep_u0_10', test_slow_exe, args : ['sleep'], suite : 'slow',
     timeout : 3600, is_parallel : false, priority : 15)
test('absolute_table_s2', test_slow_exe, args : ['absolute'], suite : 'slow',
     timeout : 3600, is_parallel : false, priority : 10, should_fail : true)

foreach name : unit_suites + threaded_suites
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [adem_dep, check_dep, gsl_dep, m_dep])
  # OMP_WAIT_POLICY=PASSIVE: threads waiting at a barrier sleep instead of
  # spinning, so that a busy machine slows these tests down instead of
  # stalling them (a spinning thread can hold the core its partner needs).
  test(name, exe, suite : 'unit', timeout : 300,
       is_parallel : not threaded_suites.contains(name),
       env : ['OMP_WAIT_POLICY=PASSIVE'])
endforeach

bash = find_program('bash')

# The shared library exports the functions of the public headers and
# nothing else (tests/test_symbols.sh): every dynamic symbol is named
# adem_* and declared with ADEM_API.  Left out without nm or without a
# shared library.
nm = find_program('nm', required : false)
if nm.found() and get_option('default_library') != 'static'
  test('symbols', bash,
    args : [files('test_symbols.sh'), nm.full_path(), libadem_shared,
            meson.project_source_root() / 'include' / 'adem'],
    suite : 'unit', timeout : 30)
endif

# adem.pc as a user's build sees it (tests/test_pkgconfig.sh): the
# include folder alone in Cflags, OpenMP among the --static link flags,
# and a program (doc/examples/two_spheres.c) linked with the static
# libadem.a and those flags runs.  Left out without pkg-config, without a static
# library, and in sanitizer builds (a sanitized libadem.a needs the
# sanitizers' runtime on the link line, which adem.pc does not carry).
pkgconfig = find_program('pkg-config', 'pkgconf', required : false)
if pkgconfig.found() and get_option('default_library') != 'shared' and \
   get_option('b_sanitize') == 'none'
  libadem_static = get_option('default_library') == 'both' ? \
    libadem.get_static_lib() : libadem
  test('pkgconfig', bash,
    args : [files('test_pkgconfig.sh'), pkgconfig.full_path(),
            meson.project_build_root() / 'meson-private',
            meson.project_build_root() / 'meson-uninstalled',
            libadem_static, omp_dep.found() ? '1' : '0',
            files('../doc/examples/two_spheres.c'), cc.cmd_array()],
    suite : 'unit', timeout : 300)   # the link runs LTO over all of libadem
endif

# Helpers of the tools' tests, built on HDF5 (and GSL) only, not libadem:
# read_table_h5 reads adem-table's HDF5 file back, h5_mutate makes damaged
# copies of a file, h5_same compares the datasets of two files bit for bit.
read_table_h5_exe = executable('read_table_h5', 'read_table_h5.c',
  dependencies : [hdf5_dep, gsl_dep, m_dep])
h5_mutate_exe = executable('h5_mutate', 'h5_mutate.c',
  dependencies : [hdf5_dep])
h5_same_exe = executable('h5_same', 'h5_same.c', dependencies : [hdf5_dep])

# The blocked contact loop (lib/contact_block.c) against the loop over one
# contact at a time that it stands in for: the library compiled again with
# -DADEM_NO_BLOCKS, statically; blocked_state.c built against each must
# print the same digests of the same depositions (tests/test_blocked.sh).
libadem_ref = static_library('adem_ref', adem_sources, version_h,
  include_directories : adem_internal_inc,
  c_args : adem_c_args + ['-DADEM_NO_BLOCKS'],
  dependencies : [m_dep, gsl_dep, omp_dep])
blocked_state_exe = executable('blocked_state', 'blocked_state.c',
  dependencies : [adem_dep])
blocked_state_ref_exe = executable('blocked_state_ref', 'blocked_state.c',
  include_directories : adem_public_inc,
  link_with : libadem_ref,
  link_args : adem_c_args,
  dependencies : [gsl_dep, m_dep, omp_dep])
# The contact laws are written once (lib/laws.h) for the one-contact API
# and the blocked loop's lanes; test_lanes.c compares the two, bit for bit,
# on random contacts.  It needs the private headers and the internal
# functions, so it links the static library above (whose blocked loop,
# contact_block.c, is the same: -DADEM_NO_BLOCKS changes integrate.c only).
test_lanes_exe = executable('test_lanes', 'test_lanes.c',
  include_directories : adem_internal_inc,
  link_with : libadem_ref,
  link_args : adem_c_args,
  dependencies : [check_dep, gsl_dep, m_dep, omp_dep])
test('lanes', test_lanes_exe, suite : 'unit', timeout : 300)

# Sleeping's lists kept up to date against made anew (lib/sleep.c); it
# reads the world's private lists, so it links the static library too.
test_sleep_lists_exe = executable('test_sleep_lists', 'test_sleep_lists.c',
  include_directories : adem_internal_inc,
  link_with : libadem_ref,
  link_args : adem_c_args,
  dependencies : [check_dep, gsl_dep, m_dep, omp_dep])
test('sleep_lists', test_sleep_lists_exe, suite : 'unit', timeout : 300)

# (One of its cases runs two threads: PASSIVE, as for the threaded suites.
# Under the sanitizers, with the machine's cores shared, it took over 300 s.)
test('blocked', bash,
  args : [files('test_blocked.sh'), blocked_state_exe, blocked_state_ref_exe],
  suite : 'unit', timeout : 900, is_parallel : false,
  env : ['OMP_WAIT_POLICY=PASSIVE'])

# The tools' tests, when the tools are built (-Dtools=true, the default).
if get_option('tools')
  # The options the tools share (tools/cli.h: -h, -V, -q, -o, --json,
  # --csv): the same help lines, version line and refusals in every tool.
  test('adem-options', bash,
    args : [files('test_adem_options.sh'), adem_table_exe, adem_collide_exe,
            adem_analyze_exe, adem_sweep_exe, adem_deposit_exe],
    suite : 'unit', timeout : 60)

  # adem-table (tools/adem-table.c): its command line, exit statuses and
  # files; the HDF5 file is read back by read_table_h5.c.
  test('adem-table', bash,
    args : [files('test_adem_table.sh'), adem_table_exe, read_table_h5_exe],
    suite : 'unit', timeout : 120)

  # adem-collide (tools/adem-collide.c): its command line, exit statuses and
  # files, and the undamped head-on theory of doc/model.md §1 read back from
  # its CSV.  Draws plots only if gnuplot is on PATH.
  test('adem-collide', bash,
    args : [files('test_adem_collide.sh'), adem_collide_exe],
    suite : 'unit', timeout : 120)

  # adem-analyze (tools/adem-analyze.c): the numbers of adem-deposit's own
  # analysis from its file, custom slabs, the profile CSV, and hostile
  # inputs (empty, random, truncated, foreign, damaged copies made by
  # h5_mutate.c) each refused with exit 1.
  test('adem-analyze', bash,
    args : [files('test_adem_analyze.sh'), adem_analyze_exe, adem_deposit_exe,
            h5_mutate_exe],
    suite : 'unit', timeout : 120)

  # Checkpoint and restart (adem-deposit --resume): kill -9, resume, and the
  # result bit for bit as the run never interrupted (h5_same compares the
  # state datasets); SIGTERM, refused changes, the instability guard.
  test('resume', bash, args : [files('test_resume.sh'), adem_deposit_exe, h5_same_exe],
       suite : 'unit', timeout : 300, is_parallel : false)

  # When things go wrong (tests/test_failures.sh): hostile checkpoints for
  # --resume (a table of them, each refused with a message, never a crash), a
  # full disk (ulimit -f) keeps the last good checkpoint, a lost output
  # directory keeps the final state, and out of memory fails at once.
  test('failures', bash,
    args : [files('test_failures.sh'), adem_deposit_exe, h5_same_exe, h5_mutate_exe],
    suite : 'unit', timeout : 300, is_parallel : false)

  # adem-deposit (tools/adem-deposit.c, config.c): a table of bad command
  # lines and configuration files, each refused with its exit status and a
  # message naming the key and value; outputs refused before the run; the
  # --print-config round trip; a tiny deposition; SIGINT and SIGTERM.
  test('adem-deposit', bash,
    args : [files('test_adem_deposit.sh'), adem_deposit_exe],
    suite : 'unit', timeout : 120)

  # adem-sweep (tools/adem-sweep.c, sweep.c): bad sweep files, each refused
  # with FILE:LINE, the key and the value, and nothing written; the
  # expansion; the aggregate's arithmetic by hand, with a stand-in
  # adem-deposit; small real sweeps (-j 2), runs at their time limit, kill -9
  # of the whole sweep then a rerun (bit for bit as uninterrupted), and with
  # MPI (-Dmpi), mpirun -n 2 against -j 1 (skipped without MPI or mpirun).
  test('adem-sweep', bash,
    args : [files('test_adem_sweep.sh'), adem_sweep_exe, adem_deposit_exe],
    suite : 'unit', timeout : 300)
endif
