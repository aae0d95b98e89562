# One Check suite per library module (STYLE.md 11), through the public
# headers only.  Each runs in seconds; long runs live in bench/.
check_dep = dependency('check')

unit_suites = [
  'params',
  'jkr',
  'friction',
  'rolling',
  'contact',
]

foreach name : unit_suites
  exe = executable('test_' + name, 'test_' + name + '.c',
    dependencies : [adem_dep, check_dep, gsl_dep, m_dep])
  test(name, exe, suite : 'unit', timeout : 120)
endforeach
