/* analysis_embed.h - analysis_node as a component of another process.
 *
 * In the manner of ROS 2's composable nodes: the same analysis (analysis_node_run, the whole
 * of analysis_node: options, checks, accounting, outputs, PROFILE) runs in a thread of the
 * process that makes the states, subscribed on an LCM instance the embedder gives it (an
 * in-process memq://), and publishes PROFILE on another (the bus).  A state then crosses a
 * queue in memory instead of a socket buffer: nothing of a 10^5-10^6-cell state is lost in
 * the kernel (docs/throughput.md).  sim_node --with-analysis is the embedder
 * (sim_node/sim_analysis.h).
 *
 * One embedded analysis per process (its stop flags are the file's statics).
 */
#ifndef EPI_ANALYSIS_EMBED_H
#define EPI_ANALYSIS_EMBED_H

#include <lcm/lcm.h>

typedef struct analysis_embed {
  lcm_t *lcm;              /* STATE and PARAMS come from here (borrowed; not destroyed) */
  lcm_t *pub;              /* PROFILE goes here (borrowed; NULL: published nowhere) */
  void *ctx;               /* the embedder's, given to the callbacks */
  void (*ready)(void *ctx); /* subscribed: the embedder may publish (NULL: not told) */
  /* polled after every message and every 100 ms: 0 go on; SIGTERM: analyse what is queued
   * (--drain-seconds) and finish; SIGINT: count it without analysing and finish */
  int (*stop)(void *ctx);
} analysis_embed;

/* The analysis of analysis_node with its command line (argv[0] is a name).  emb NULL: the
 * program (its own LCM URL and signal handlers); else embedded as above (its --lcm-url is
 * then only the input named in the provenance).  Returns analysis_node's exit status. */
int analysis_node_run(int argc, char **argv, const analysis_embed *emb);

#endif
