/*
 * fuzz_check.h -- what the adem-deposit fuzz targets (fuzz_config.c,
 * fuzz_args.c) check beyond "no crash, no hang, no sanitizer report".
 * See fuzz/README.md.
 *
 * Every input is either accepted or rejected, and the properties are:
 *
 *   1. A rejected input gets a message: something was written to stderr,
 *      every line of it starts with "adem-deposit: " and it ends with a
 *      newline; the status is CLI_EXIT_USAGE (2) or CLI_EXIT_FAILURE (1).
 *   2. An accepted input prints nothing.
 *   3. An accepted configuration survives the round trip of the
 *      --print-config promise: its printed form is read back without a
 *      message, resolves again, and prints the identical text.
 *
 * A broken property is reported on the real stderr and ends the process
 * with abort(), which libFuzzer records as a crash with its input.
 *
 * Messages are caught by pointing the C stream `stderr` at a memory
 * stream for the duration of one call.  That relies on glibc, where
 * `stderr` is an assignable variable; the targets are built only with
 * clang on Linux (meson -Dfuzz=true).  libFuzzer and the sanitizers keep
 * writing to file descriptor 2, which is untouched.
 */
#ifndef ADEM_FUZZ_CHECK_H
#define ADEM_FUZZ_CHECK_H

#include <stddef.h>

#include "config.h"

/* Once, from LLVMFuzzerInitialize: program name, stdin from /dev/null. */
void fuzz_setup(void);

/* Starts catching what the code under test writes to stderr and stdout. */
void fuzz_capture_begin(void);

/* Stops catching; checks properties 1 and 2 for `status`.  `what` names
   the input in a failure report. */
void fuzz_capture_end(int status, const char *what);

/* Checks property 3 for the accepted, resolved *cfg. */
void fuzz_check_round_trip(const run_config *cfg);

#endif /* ADEM_FUZZ_CHECK_H */
