/* sim_checkpoint.h - a run to and from a checkpoint file (io/checkpoint.h).
 *
 * sim_node --checkpoint-out FILE writes one at the end of the run, `simctl checkpoint NAME`
 * at the next cycle boundary (as NAME in sim_node's --checkpoint-dir); sim_node --resume
 * FILE continues from one, bit for bit.
 */
#ifndef EPI_SIM_CHECKPOINT_H
#define EPI_SIM_CHECKPOINT_H

#include "checkpoint.h"
#include "cli.h"
#include "sim_run.h"

/* Write the state of r (at a cycle boundary) to path (the operator's --checkpoint-out:
 * replaced if it exists); *bytes (may be NULL) gets the size. */
int sim_run_checkpoint(const sim_run *r, const char *path, size_t *bytes, char *err,
                       size_t errlen);

/* The same as the file `name` (a bare file name, checked: epi_safe_name_check) in the
 * directory open as dirfd, named dir in messages: a checkpoint requested over the bus.  An
 * existing file is replaced only with flags EPI_SAFE_REPLACE. */
int sim_run_checkpoint_at(const sim_run *r, int dirfd, const char *dir, const char *name,
                          int flags, size_t *bytes, char *err, size_t errlen);

/* Read path into ck and build the configuration the run continues with: the stored YAML
 * and run id, then the --set arguments that may change on resume (lcm.url, lcm.prefix,
 * run.id: applied here), then --cycles (run.cycles, total).  Live-tunable --set keys are
 * not applied here but returned in *live (pointers into sets) for sim_resume_apply_live,
 * so that they reach the cells and bump the revision like a live change; any other key is
 * refused (the checkpoint fixes it).  Returns 0, or 2 (usage/configuration error) with a
 * message. */
int sim_resume_load(const char *path, const epi_cli_sets *sets, const char *cycles,
                    epi_checkpoint *ck, epi_config *cfg, epi_cli_sets *live, char *err,
                    size_t errlen);

/* The run stored in ck, with the configuration cfg (from sim_resume_load); takes over
 * ck's mesh, substrate and generator.  NULL with a message when they do not fit cfg. */
sim_run *sim_run_from_checkpoint(epi_checkpoint *ck, const epi_config *cfg, lcm_t *lcm,
                                 char *err, size_t errlen);

/* Apply the live --set arguments of a resume with sim_run_set, in order. */
int sim_resume_apply_live(sim_run *r, const epi_cli_sets *live, char *err, size_t errlen);

#endif
