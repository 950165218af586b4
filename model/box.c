#include "box.h"

const char *epi_box_kind_name(epi_box_kind k)
{
  switch (k) {
  case EPI_BOX_PERIODIC: return "periodic";
  case EPI_BOX_STRIPE: return "stripe";
  case EPI_BOX_OPEN: return "open";
  }
  return "?";
}
