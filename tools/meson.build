# The command-line tools.  cli.c holds what they share (exit statuses,
# strict number parsing, atomic output; see cli.h); it is tool-internal and
# not installed.  Each tool is exposed as <name>_exe for tests/.
cli_sources = files('cli.c')

adem_table_exe = executable('adem-table', 'adem-table.c', cli_sources,
  dependencies : [adem_dep, hdf5_dep],
  install : true)
