/* version.c -- the version of the linked library (see adem/version.h). */
#include "adem/version.h"

const char *adem_version(void)
{
  return ADEM_VERSION;
}
