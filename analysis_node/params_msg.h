/* params_msg.h - the parameters in force from a <prefix>PARAMS message.
 *
 * The message carries the full effective configuration (config_yaml) and the numeric keys
 * as name/value pairs ("params.K", ...).  Both go through io/config, the one schema table
 * sim_node uses: the YAML first (it also names the scene), then every pair whose name is a
 * numeric key of the table, so ranges are checked the same way as in sim_node.  Names
 * outside the table (e.g. per-cell "cells.17.K", which the STATE carries anyway) are
 * ignored. */
#ifndef EPI_ANALYSIS_PARAMS_MSG_H
#define EPI_ANALYSIS_PARAMS_MSG_H

#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "epi_params_t.h"

/* Returns 0, or -1 with a message naming the revision and the offending key/value. */
int analysis_config_from_msg(const epi_params_t *msg, epi_config *cfg, char *err, size_t errlen);

/* sim_node's end-of-run count (io/end_of_run.h) in msg: 1 with *seq_last (the seq of its
 * last STATE) and *published (its STATEs in all), 0 when msg has none, -1 with a message
 * naming the value and what is allowed when they are not whole numbers >= 0 (seq_last >=
 * published - 1) or only one of them is there. */
int analysis_params_end(const epi_params_t *msg, int64_t *seq_last, int64_t *published, char *err,
                        size_t errlen);

#endif
