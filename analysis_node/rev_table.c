/* rev_table.c - parameters by revision number (see rev_table.h). */
#include "rev_table.h"

#include <stdlib.h>
#include <string.h>

void rev_table_init(rev_table *t) { memset(t, 0, sizeof *t); }

void rev_table_free(rev_table *t)
{
  free(t->v);
  free(t->slot);
  memset(t, 0, sizeof *t);
}

static size_t hash(int32_t rev, size_t nslot)
{
  uint32_t h = (uint32_t)rev * 2654435761u; /* Knuth's multiplicative hash */
  return (size_t)(h ^ (h >> 16)) & (nslot - 1);
}

static size_t probe(const rev_table *t, int32_t rev)
{
  size_t i = hash(rev, t->nslot);
  while (t->slot[i] >= 0 && t->v[t->slot[i]].revision != rev) i = (i + 1) & (t->nslot - 1);
  return i;
}

const param_rev *rev_table_find(const rev_table *t, int32_t revision)
{
  if (!t->nslot) return NULL;
  int64_t k = t->slot[probe(t, revision)];
  return k >= 0 ? &t->v[k] : NULL;
}

const param_rev *rev_table_last(const rev_table *t) { return t->n ? &t->v[t->n - 1] : NULL; }

static int rehash(rev_table *t, size_t nslot)
{
  int64_t *s = malloc(nslot * sizeof *s);
  if (!s) return -1;
  for (size_t i = 0; i < nslot; i++) s[i] = -1;
  free(t->slot);
  t->slot = s;
  t->nslot = nslot;
  for (size_t k = 0; k < t->n; k++) t->slot[probe(t, t->v[k].revision)] = (int64_t)k;
  return 0;
}

int rev_table_add(rev_table *t, const param_rev *r)
{
  if (rev_table_find(t, r->revision)) return 0;
  if (t->n == t->cap) {
    size_t cap = t->cap ? 2 * t->cap : 16;
    param_rev *v = realloc(t->v, cap * sizeof *v);
    if (!v) return -1;
    t->v = v;
    t->cap = cap;
  }
  if (2 * (t->n + 1) > t->nslot && rehash(t, t->nslot ? 2 * t->nslot : 64)) return -1;
  t->v[t->n] = *r;
  t->slot[probe(t, r->revision)] = (int64_t)t->n;
  t->n++;
  return 0;
}
