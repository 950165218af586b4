/* node_main.c - the analysis_node program: its analysis (main.c, analysis_node_run) on its own
 * LCM URL.  Everything else in analysis_node/ is the epi_analysis library, which sim_node
 * links too for --with-analysis (analysis_embed.h). */
#include <stddef.h>

#include "analysis_embed.h"

int main(int argc, char **argv) { return analysis_node_run(argc, argv, NULL); }
