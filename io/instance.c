/* instance.c - new instance ids (see instance.h). */
#include "instance.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>

int epi_instance_new(char *id, size_t len, char *err, size_t errlen)
{
  if (len < EPI_INSTANCE_LEN) {
    snprintf(err, errlen, "instance id buffer of %zu bytes, need %d", len, EPI_INSTANCE_LEN);
    return -1;
  }
  unsigned char b[8];
  size_t got = 0;
  while (got < sizeof b) {
    ssize_t n = getrandom(b + got, sizeof b - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      snprintf(err, errlen, "getrandom: %s", n < 0 ? strerror(errno) : "no bytes");
      return -1;
    }
    got += (size_t)n;
  }
  for (int i = 0; i < 8; i++) snprintf(id + 2 * i, 3, "%02x", b[i]);
  return 0;
}
