# One Check suite per library module (STYLE.md 11), through the public
# headers only.  Each runs in seconds; long runs live in bench/.
check_dep = dependency('check')

unit_suites = [
  'params',
  'jkr',
  'friction',
  'rolling',
  'contact',
  'cells',
  'packing',
]
# These run OpenMP with two threads; sharing two cores with another test
# makes every barrier wait for a descheduled thread, so they run alone.
threaded_suites = [
  'integrate',
  'deposit',
]

foreach name : unit_suites + threaded_suites
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [adem_dep, check_dep, gsl_dep, m_dep])
  test(name, exe, suite : 'unit', timeout : 300,
       is_parallel : not threaded_suites.contains(name))
endforeach

# adem-table (tools/adem-table.c): its command line, exit statuses and
# files; the HDF5 file is read back by read_table_h5.c, which uses HDF5
# and GSL only, not libadem.
read_table_h5_exe = executable('read_table_h5', 'read_table_h5.c',
  dependencies : [hdf5_dep, gsl_dep, m_dep])
bash = find_program('bash')
test('adem-table', bash,
  args : [files('test_adem_table.sh'), adem_table_exe, read_table_h5_exe],
  suite : 'unit', timeout : 120)

# adem-collide (tools/adem-collide.c): its command line, exit statuses and
# files, and the undamped head-on theory of physics.md 1 read back from
# its CSV.  Draws plots only if gnuplot is on PATH.
test('adem-collide', bash,
  args : [files('test_adem_collide.sh'), adem_collide_exe],
  suite : 'unit', timeout : 120)
