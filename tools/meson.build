# The command-line tools.  cli.c holds what they share (exit statuses,
# strict number parsing, atomic output; see cli.h); it is tool-internal and
# not installed.  Each tool is exposed as <name>_exe for tests/.
cli_sources = files('cli.c')

adem_table_exe = executable('adem-table', 'adem-table.c', cli_sources,
  dependencies : [adem_dep, hdf5_dep],
  install : true)

# adem-deposit: the deposition (physics.md 8), its configuration (config.c)
# and its HDF5 output (h5out.c: files built in memory, written atomically).
adem_deposit_exe = executable('adem-deposit',
  'adem-deposit.c', 'config.c', 'h5out.c', cli_sources,
  dependencies : [adem_dep, hdf5_dep, m_dep],
  install : true)

adem_collide_exe = executable('adem-collide', 'adem-collide.c', cli_sources,
  dependencies : [adem_dep, m_dep],
  install : true)
