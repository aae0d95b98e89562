# Benchmarks: programs used by the scripts in bench/ (never by the tests).
bench_steps_exe = executable('bench_steps', 'bench_steps.c',
  dependencies : [adem_dep, hdf5_dep],
  install : false)
