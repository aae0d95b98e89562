# The one generated public header.  Configured here so that it lands in
# <builddir>/lib/adem/, where include_directories('..') finds it as
# <adem/version.h>, just as installed code will.
ver = meson.project_version().split('.')
version_h = configure_file(
  input : 'version.h.in',
  output : 'version.h',
  configuration : {
    'VERSION' : meson.project_version(),
    'MAJOR' : ver[0], 'MINOR' : ver[1], 'PATCH' : ver[2],
  })
