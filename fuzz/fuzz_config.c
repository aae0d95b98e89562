/*
 * fuzz_config.c -- libFuzzer target: adem-deposit's configuration file.
 *
 * The input is the text of a configuration file.  It is parsed by
 * config_read_buffer() (the parser config_read_file() uses, without the
 * file) and, if that succeeds, resolved by config_resolve(), which fills
 * in the derived defaults and validates the whole run through the library
 * (adem_deposit_def_validate, the contact time and dt rule,
 * adem_deposit_def_resolve): all of that must neither crash nor hang nor
 * trip a sanitizer on any input.  fuzz_check.h lists what is checked on
 * top: a message for every rejected input, silence for an accepted one,
 * and the --print-config round trip.
 *
 * Build and run: fuzz/run.sh (fuzz/README.md).
 */
#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "fuzz_check.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
  (void)argc;
  (void)argv;
  fuzz_setup();
  return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  run_config cfg = config_default();
  int status;
  fuzz_capture_begin();
  status = config_read_buffer(&cfg, "fuzz.cfg", (const char *)data, size);
  if (status == 0)
    status = config_resolve(&cfg);
  fuzz_capture_end(status, "the configuration file (libFuzzer saves it)");
  if (status == 0)
    fuzz_check_round_trip(&cfg);
  return 0;
}
