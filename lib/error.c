/*
 * error.c -- status strings and the one place where messages are written.
 *
 * Every validation in the library ends in adem_error_set() (declared in
 * internal.h): it formats the message into the caller's adem_error, if the
 * caller gave one, and returns the status so that a check reads
 *
 *     if (!(E > 0)) return adem_error_set(err, ADEM_EINVAL, "...", E);
 *
 * This is GSL's "one gsl_error() choke point", without the global handler:
 * adem never prints and never aborts.
 */
#include <stdarg.h>
#include <stdio.h>

#include "adem/error.h"
#include "internal.h"

const char *adem_strerror(adem_status status)
{
  switch (status) {
  case ADEM_OK:      return "success";
  case ADEM_EINVAL:  return "invalid parameter";
  case ADEM_EDOM:    return "argument outside the domain of the function";
  case ADEM_ENOMEM:  return "out of memory";
  case ADEM_EIO:     return "input/output error";
  case ADEM_EFORMAT: return "file content not in the expected format";
  case ADEM_EUNSTABLE: return "the simulation went unstable";
  }
  return "unknown status";
}

adem_status adem_error_set(adem_error *err, adem_status status,
                           const char *format, ...)
{
  if (err != NULL) {
    va_list args;
    err->status = status;
    va_start(args, format);
    vsnprintf(err->message, sizeof err->message, format, args);
    va_end(args);
  }
  return status;
}

adem_status adem_error_clear(adem_error *err)
{
  if (err != NULL) {
    err->status = ADEM_OK;
    err->message[0] = '\0';
  }
  return ADEM_OK;
}
