/*
 * fuzz_check.c -- the properties the fuzz targets check; see fuzz_check.h.
 */
#define _POSIX_C_SOURCE 200809L

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "config.h"
#include "fuzz_check.h"

static FILE *real_stderr, *real_stdout;
static FILE *err_stream, *out_stream;   /* non-NULL while capturing */
static char *err_text, *out_text;
static size_t err_size, out_size;

void fuzz_setup(void)
{
  /* "-c /dev/stdin" is a valid way to read a configuration; under the
     fuzzer it must not wait for a terminal. */
  int fd = open("/dev/null", O_RDONLY);
  if (fd >= 0) {
    dup2(fd, STDIN_FILENO);
    close(fd);
  }
  cli_set_program("adem-deposit");
}

void fuzz_capture_begin(void)
{
  real_stderr = stderr;
  real_stdout = stdout;
  err_stream = open_memstream(&err_text, &err_size);
  out_stream = open_memstream(&out_text, &out_size);
  if (err_stream == NULL || out_stream == NULL) {
    fprintf(real_stderr, "fuzz: open_memstream failed\n");
    abort();
  }
  stderr = err_stream;
  stdout = out_stream;
}

/* Reports a broken property with the messages caught, and aborts. */
static void broken(const char *property, const char *what, int status,
                   const char *detail)
{
  if (err_stream != NULL)
    fflush(err_stream);   /* a memory stream updates err_text only then */
  fprintf(real_stderr, "fuzz: PROPERTY BROKEN: %s\n  input: %s\n  status: %d\n"
                       "  messages: <<%s>>\n", property, what, status,
          err_text ? err_text : "");
  if (detail != NULL)
    fprintf(real_stderr, "  detail: <<%s>>\n", detail);
  abort();
}

void fuzz_capture_end(int status, const char *what)
{
  static const char prefix[] = "adem-deposit: ";
  fclose(err_stream);
  fclose(out_stream);
  err_stream = out_stream = NULL;
  stderr = real_stderr;
  stdout = real_stdout;
  if (status == 0) {
    if (err_size != 0)
      broken("an accepted input prints no message", what, status, NULL);
  } else {
    if (status != CLI_EXIT_USAGE && status != CLI_EXIT_FAILURE)
      broken("a rejected input exits 1 or 2", what, status, NULL);
    if (err_size <= sizeof prefix || err_text[err_size - 1] != '\n')
      broken("a rejected input gets a message ending in a newline", what,
             status, NULL);
    /* Only the start is checked: a message may quote a command-line
       argument that itself holds a newline. */
    if (strncmp(err_text, prefix, sizeof prefix - 1) != 0)
      broken("a message starts with 'adem-deposit: '", what, status, NULL);
  }
  free(err_text);
  free(out_text);
  err_text = out_text = NULL;
  err_size = out_size = 0;
}

/* The --print-config text of *cfg, malloc'ed. */
static char *printed(const run_config *cfg, size_t *size)
{
  char *text = NULL;
  FILE *fp = open_memstream(&text, size);
  if (fp == NULL) {
    fprintf(stderr, "fuzz: open_memstream failed\n");
    abort();
  }
  config_print(cfg, fp);
  fclose(fp);
  return text;
}

void fuzz_check_round_trip(const run_config *cfg)
{
  size_t size1, size2;
  char *text1 = printed(cfg, &size1), *text2;
  run_config again = config_default();
  int status;
  fuzz_capture_begin();
  status = config_read_buffer(&again, "print-config", text1, size1);
  if (status == 0)
    status = config_resolve(&again);
  if (status != 0)
    broken("the --print-config text of an accepted input reads back", "print-config",
           status, text1);
  fuzz_capture_end(status, "print-config");
  text2 = printed(&again, &size2);
  if (size1 != size2 || memcmp(text1, text2, size1) != 0) {
    fprintf(stderr, "fuzz: first print:\n%s\nsecond print:\n%s\n", text1, text2);
    broken("--print-config, read back and printed again, is identical",
           "print-config", 0, NULL);
  }
  free(text1);
  free(text2);
}
