# epi-paths.sh - sourced by the scripts: where the programs, the configurations and the
# types jar are, in a source tree or under an install prefix (cmake --install).
#
#   EPI_BIN      the programs (sim_node, analysis_node, simctl, epi_render, epi_loginfo, ...)
#   EPI_CONFIG   the configurations (island.yaml, ...)
#   EPI_JAR      epi_types.jar (the types for lcm-spy)
#   EPI_INSTALLED  1 under an install prefix, else empty
#
# In a source tree the programs are in ../build (or $EPI_BUILD_DIR).  Installed, the scripts
# are PREFIX/share/epi/scripts with epi-installed.sh beside them (written by the install),
# and everything is found relative to that, so a prefix can be moved as a whole.
_epi_here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -f "$_epi_here/epi-installed.sh" ]; then
  . "$_epi_here/epi-installed.sh" # EPI_REL_BIN, EPI_REL_DATA: paths from the prefix
  _epi_prefix=$(cd "$_epi_here/../../.." && pwd)
  EPI_INSTALLED=1
  EPI_BIN=$_epi_prefix/$EPI_REL_BIN # not $EPI_BUILD_DIR: an install runs its own programs
  EPI_CONFIG=$_epi_prefix/$EPI_REL_DATA/config
  EPI_JAR=$_epi_prefix/$EPI_REL_DATA/java/epi_types.jar
else
  EPI_INSTALLED=
  EPI_BIN=${EPI_BUILD_DIR:-$_epi_here/../build}
  EPI_CONFIG=$_epi_here/../config
  EPI_JAR=$EPI_BIN/epi_types.jar
fi
EPI_BIN=$(cd "$EPI_BIN" 2>/dev/null && pwd) || {
  echo "$(basename "$0"): programs not found in $EPI_BIN (build first, or set EPI_BUILD_DIR)" >&2
  exit 2
}
EPI_CONFIG=$(cd "$EPI_CONFIG" 2>/dev/null && pwd || echo "$EPI_CONFIG")
export EPI_BIN EPI_CONFIG EPI_JAR EPI_INSTALLED
unset _epi_here _epi_prefix

# --version of a script: the version of the programs beside it (git describe at build time).
epi_script_version() {
  local v
  v=$("$EPI_BIN/sim_node" --version 2>/dev/null) || v="? ?"
  echo "$1 (epi-cil) ${v##* }"
}
