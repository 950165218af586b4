/* mc_rest.h - the registry line of the worked example of docs/contributing.md, "Add a move"
 * (tests/examples/mc_rest.c).  In the tree it would be one more line X(rest, REST) in
 * EPI_MOVES (model/mc.h); CI's example build appends it through the EPI_MOVES_EXTRA_HEADER
 * hook instead (CMakeLists.txt, "worked examples"). */
#define EPI_MOVES_EXTRA(X) X(rest, REST)
