/* end_of_run.h - sim_node's end-of-run announcement in its last PARAMS.
 *
 * A STATE lost after the last one a subscriber received leaves no gap in the sequence
 * numbers, so the receiver cannot count it from the stream alone.  At the end of a run
 * (cycles done, `simctl stop`, SIGINT/SIGTERM) sim_node publishes a final PARAMS of the
 * revision in force with two more named values (a named value, not a change of
 * params_t: older readers skip names they do not know, and older logs stay readable):
 *   end.states_published  the STATEs this process published (its last seq + 1 - its first)
 *   end.state_seq_last    the seq of its last STATE (its first - 1 when it published none)
 * On a udpm bus the message is sent EPI_END_OF_RUN_REPEATS times, spaced, since a datagram
 * can be lost like any STATE (sim_node ends 0.25 s later for it); a log gets it once.  analysis_node counts the states after the last
 * one received as lost from it, and says when a stream ended without it (summary.yaml
 * end_of_run_seen: false): then its states_lost is a lower bound.
 */
#ifndef EPI_IO_END_OF_RUN_H
#define EPI_IO_END_OF_RUN_H

#define EPI_END_STATES_PUBLISHED "end.states_published"
#define EPI_END_STATE_SEQ_LAST "end.state_seq_last"
#define EPI_END_OF_RUN_REPEATS 3
/* before the first repeat, 4 times longer before each next one (50 ms, 200 ms): a
 * subscriber whose receive buffer the last STATEs filled has time to empty it */
#define EPI_END_OF_RUN_GAP_US 50000

#endif
