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
  'integrate',
]

foreach name : unit_suites
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [adem_dep, check_dep, gsl_dep, m_dep])
  test(name, exe, suite : 'unit', timeout : 120)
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
