# libadem, from the sources in this folder.  The public headers are in
# include/adem/ (include/adem/meson.build); every header in lib/ is
# private to the library: it is on the include path of the library's own
# sources and of what asks for adem_internal_inc below, never of a user.
adem_sources = files(
  'error.c', 'params.c', 'jkr.c', 'friction.c', 'rolling.c', 'contact.c',
  'cells.c', 'timestep.c', 'world.c', 'integrate.c', 'contact_block.c', 'contact_slot.c',
  'sleep.c', 'deposit.c',
  'packing.c',
  'version.c')
# The commit the library is built from (adem_version_commit()), so that
# every result names the source that made it.  Tags are left out (only
# the abbreviated hash, '+' if the tree had uncommitted changes); the file
# is rewritten only when that changes, so a build does not relink for it.
adem_sources += vcs_tag(
  command : ['git', '-C', meson.project_source_root(), 'describe', '--always',
             '--dirty=+', '--abbrev=7', '--exclude=*'],
  input : 'commit.c.in', output : 'commit.c', fallback : 'unknown')

adem_private_inc = include_directories('.')
# What the library's own sources see: the public headers and these.  Also
# for what builds on the library's internals: test_lanes and the static
# reference library (tests/meson.build), the fuzz targets (tools/).
adem_internal_inc = [adem_public_inc, adem_private_inc]

# The library calls its own public functions in the contact loop (the
# world is built from the pure laws).  By default a shared library must
# let every exported function be interposed, which forbids inlining them
# into each other and sends each call through the PLT; adem does not
# support interposing its functions, so it tells the compiler so.
#
# The library never reads errno after a math function, so it tells the
# compiler not to set it: otherwise every sqrt() in the contact loop is a
# test and a rarely taken call to libm, whose registers the loop must save
# around it.  Measured (bench/instructions.sh): 973 -> 912
# instructions per particle-step in the contact loop; the results are bit
# for bit the same.
#
# -ffp-contract=off: no fused multiply-adds, on any machine; the contact
# loop has a copy for newer x86-64 processors (ADEM_HOT, lib/hot.h),
# and both copies must round alike.  A result is the same bit for bit on
# every machine and build only with it, so a compiler without it is
# refused.
#
# -fno-trapping-math: adem never enables floating-point traps, so the
# compiler may compute both sides of a choice such as "slips ? capped :
# trial" and keep one, which is what lets it vectorise the blocked
# contact loop (contact_block.c).  Every operation still rounds as IEEE
# 754 says; only the exception flags, which adem never reads, may differ.
if not cc.has_argument('-ffp-contract=off')
  error('the C compiler (' + cc.get_id() + ' ' + cc.version() + ') does ' +
        'not accept -ffp-contract=off: without it the compiler may fuse ' +
        'multiplies and adds, and adem\'s results would no longer be the ' +
        'same bit for bit on every machine; use GCC or clang')
endif
adem_c_args = cc.get_supported_arguments('-fno-semantic-interposition',
                                         '-fno-math-errno',
                                         '-fno-trapping-math') + \
              ['-ffp-contract=off']

# The include path is adem_internal_inc alone, public headers first:
# without implicit_include_directories : false Meson would put lib/ (and
# its build folder) ahead of include/.
libadem = library('adem', adem_sources,
  include_directories : adem_internal_inc,
  implicit_include_directories : false,
  c_args : adem_c_args,
  # Only what the public headers declare with ADEM_API
  # (include/adem/export.h) is exported; tests/test_symbols.sh checks it.
  gnu_symbol_visibility : 'hidden',
  link_args : adem_c_args,   # with b_lto the code is generated at the link
  dependencies : [m_dep, gsl_dep, omp_dep],
  version : meson.project_version(),
  install : true)

install_headers(adem_headers, version_h, subdir : 'adem')

# The shared library alone, for what loads or inspects it (the symbol
# test, tests/; ctypes, python/); a disabler when only the static one is
# built.
if get_option('default_library') == 'both'
  libadem_shared = libadem.get_shared_lib()
elif get_option('default_library') == 'shared'
  libadem_shared = libadem
else
  libadem_shared = disabler()
endif

# [doc:dependency]
adem_dep = declare_dependency(
  link_with : libadem,
  include_directories : adem_public_inc,
  dependencies : [m_dep, gsl_dep])
meson.override_dependency('adem', adem_dep)

# For a static link (pkg-config --static) adem.pc lists, in Libs.private,
# what libadem itself links with: libm and OpenMP's flag (-fopenmp), which
# Meson takes from the library's dependencies (tests/meson.build checks
# that it is there).
pkg = import('pkgconfig')
pkg.generate(libadem,
  name : 'adem',
  description : 'Adhesive discrete-element simulation (JKR contact mechanics)',
  subdirs : [],
  requires : ['gsl'])
# [/doc:dependency]
