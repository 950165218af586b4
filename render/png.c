/* png.c - pictures written through a checked file (io/safe_file.h): cairo's own
 * cairo_surface_write_to_png does not check fclose, so a full disk would pass silently. */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "render.h"
#include "safe_file.h"

static cairo_status_t png_out(void *closure, const unsigned char *data, unsigned int length)
{
  return fwrite(data, 1, length, (FILE *)closure) == length ? CAIRO_STATUS_SUCCESS
                                                             : CAIRO_STATUS_WRITE_ERROR;
}

int epi_render_write_png(cairo_surface_t *surf, const char *path, char *err, size_t errlen)
{
  epi_safe_file f;
  if (epi_safe_file_open_path(&f, path, err, errlen)) return -1;
  cairo_status_t st = cairo_surface_write_to_png_stream(surf, png_out, f.fp);
  if (st == CAIRO_STATUS_SUCCESS) return epi_safe_file_commit(&f, EPI_SAFE_REPLACE, err, errlen);
  snprintf(err, errlen, "%s: %s%s%s", path, cairo_status_to_string(st), ferror(f.fp) ? ": " : "",
           ferror(f.fp) ? strerror(errno) : "");
  epi_safe_file_abort(&f);
  return -1;
}
