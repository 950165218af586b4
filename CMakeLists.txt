cmake_minimum_required(VERSION 3.16)
project(epi_cil VERSION 0.1 LANGUAGES C)

# Release by default: the Monte Carlo kernel is what users wait for.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

if(DEFINED ENV{CI})
  set(EPI_WERROR_DEFAULT ON)
else()
  set(EPI_WERROR_DEFAULT OFF)
endif()
option(EPI_WERROR "Treat warnings as errors (on in CI)" ${EPI_WERROR_DEFAULT})
add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter)
# The sanitizer build (scripts/test.sh runs the `security` tests in it; docs/security.md).
option(EPI_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(EPI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EPI_WERROR)
  add_compile_options(-Werror)
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
# GTK 3 (libgtk-3-dev): view_node's window; without it view_node is headless only
pkg_check_modules(GTK3 IMPORTED_TARGET gtk+-3.0)
# GLib (LCM's own dependency, libglib2.0-dev): analysis_node's SHA-256 of the configuration
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
find_program(LCM_GEN lcm-gen REQUIRED)
find_program(LCM_LOGGER lcm-logger)
find_program(LCM_LOGPLAYER lcm-logplayer)

# --- message types: lcm-gen -c at build time, nothing generated is committed -------------
# lcmtypes/legacy/ keeps earlier versions of the types, so that old logs still decode
# (io/msg_decode.h).
file(GLOB EPI_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lcmtypes/*.lcm
  ${CMAKE_SOURCE_DIR}/lcmtypes/legacy/*.lcm)
set(EPI_LCM_OUT ${CMAKE_BINARY_DIR}/lcmtypes)
set(EPI_LCM_SOURCES)
foreach(f ${EPI_LCM_FILES})
  get_filename_component(base ${f} NAME_WE)
  list(APPEND EPI_LCM_SOURCES ${EPI_LCM_OUT}/epi_${base}.c)
  add_custom_command(
    OUTPUT ${EPI_LCM_OUT}/epi_${base}.c ${EPI_LCM_OUT}/epi_${base}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${EPI_LCM_OUT}
    COMMAND ${LCM_GEN} -c --c-cpath ${EPI_LCM_OUT} --c-hpath ${EPI_LCM_OUT} ${f}
    DEPENDS ${f}
    COMMENT "lcm-gen -c ${base}.lcm")
endforeach()
# The wire check's layouts (io/wire_check.h), generated from the same .lcm files
find_program(EPI_BUILD_PYTHON python3 REQUIRED)
add_custom_command(
  OUTPUT ${EPI_LCM_OUT}/epi_wire_layouts.c ${EPI_LCM_OUT}/epi_wire_layouts.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EPI_LCM_OUT}
  COMMAND ${EPI_BUILD_PYTHON} ${CMAKE_SOURCE_DIR}/cmake/lcm_wire_layouts.py
          ${EPI_LCM_OUT}/epi_wire_layouts.h ${EPI_LCM_OUT}/epi_wire_layouts.c ${EPI_LCM_FILES}
  DEPENDS ${EPI_LCM_FILES} ${CMAKE_SOURCE_DIR}/cmake/lcm_wire_layouts.py
  COMMENT "wire-check layouts from the .lcm files")
list(APPEND EPI_LCM_SOURCES ${EPI_LCM_OUT}/epi_wire_layouts.c)
add_library(epi_lcmtypes STATIC ${EPI_LCM_SOURCES})
target_include_directories(epi_lcmtypes PUBLIC ${EPI_LCM_OUT})
target_link_libraries(epi_lcmtypes PUBLIC PkgConfig::LCM)
set_target_properties(epi_lcmtypes PROPERTIES C_EXTENSIONS ON)
target_compile_options(epi_lcmtypes PRIVATE -Wno-error -w)
if(EPI_SANITIZE)
  # lcm-gen's copy functions memcpy zero-length arrays through NULL pointers (LCM 1.3.1's
  # lcm_coretypes.h, __X_clone_array): undefined by the letter, harmless in fact, and not
  # the project's code; only this check, and only in the generated types, is left out.
  target_compile_options(epi_lcmtypes PRIVATE -fno-sanitize=nonnull-attribute)
endif()

# Python: lcm-gen -p into build/python/epi beside the pure-Python reader (python/epi/*.py),
# so that PYTHONPATH=build/python gives `import epi` (no LCM Python module needed).  The
# legacy types (lcmtypes/legacy/) are generated too: old logs decode by their fingerprint.
set(EPI_PY_OUT ${CMAKE_BINARY_DIR}/python)
file(GLOB EPI_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/epi/*.py)
add_custom_command(
  OUTPUT ${EPI_PY_OUT}/epi/state_t.py
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${EPI_PY_OUT}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${EPI_PY_OUT}/epi
  COMMAND ${LCM_GEN} -p --ppath ${EPI_PY_OUT}/gen ${EPI_LCM_FILES}
  COMMAND sh -c "cp ${EPI_PY_OUT}/gen/epi/*_t.py ${EPI_PY_OUT}/epi/"
  COMMAND ${CMAKE_COMMAND} -E copy ${EPI_PY_SOURCES} ${EPI_PY_OUT}/epi/
  DEPENDS ${EPI_LCM_FILES} ${EPI_PY_SOURCES}
  COMMENT "lcm-gen -p: the Python types, with the epi reader, in build/python/epi")
add_custom_target(epi_python ALL DEPENDS ${EPI_PY_OUT}/epi/state_t.py)
# Debian's python3 (it has python3-numpy); another python3 earlier in PATH may not
find_program(EPI_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(EPI_PYTHON python3)

# Java jar of the types for lcm-spy (needs liblcm-java and javac; optional).
find_program(JAVAC javac)
find_program(JAR jar)
if(JAVAC AND JAR AND EXISTS /usr/share/java/lcm.jar)
  set(EPI_JAVA_OUT ${CMAKE_BINARY_DIR}/java)
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/epi_types.jar
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${EPI_JAVA_OUT}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${EPI_JAVA_OUT}/src ${EPI_JAVA_OUT}/classes
    COMMAND ${LCM_GEN} -j --jpath ${EPI_JAVA_OUT}/src ${EPI_LCM_FILES}
    COMMAND sh -c "${JAVAC} -nowarn -cp /usr/share/java/lcm.jar -d ${EPI_JAVA_OUT}/classes ${EPI_JAVA_OUT}/src/epi/*.java"
    COMMAND ${JAR} cf ${CMAKE_BINARY_DIR}/epi_types.jar -C ${EPI_JAVA_OUT}/classes .
    DEPENDS ${EPI_LCM_FILES}
    COMMENT "lcm-gen -j: epi_types.jar for lcm-spy")
  add_custom_target(epi_types_jar ALL DEPENDS ${CMAKE_BINARY_DIR}/epi_types.jar)
endif()

# --- the model library: mesh, geometry, energy, moves, substrate (no LCM, no I/O) --------
file(GLOB EPI_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/model/*.c)
add_library(epi_model STATIC ${EPI_MODEL_SOURCES})
target_include_directories(epi_model PUBLIC ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(epi_model PUBLIC PkgConfig::GSL m)

# --- I/O library: YAML config, command line, messages <-> mesh, checkpoints ---------------
file(GLOB EPI_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/io/*.c)
# the version (git describe), written at every build and compiled only when it changed
set(EPI_VERSION_C ${CMAKE_BINARY_DIR}/version/epi_version.c)
add_custom_target(epi_version_c
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${EPI_VERSION_C}
          -DFALLBACK=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${EPI_VERSION_C}
  COMMENT "version: git describe")
add_library(epi_io STATIC ${EPI_IO_SOURCES} ${EPI_VERSION_C})
add_dependencies(epi_io epi_version_c)
target_include_directories(epi_io PUBLIC ${CMAKE_SOURCE_DIR}/io)
target_link_libraries(epi_io PUBLIC epi_model epi_lcmtypes PkgConfig::YAML PkgConfig::LCM)

# --- programs ----------------------------------------------------------------------------
# The analysis (analysis_node/*.c but its entry point node_main.c) is a library: the program
# analysis_node links it, and sim_node too, which runs it in-process for --with-analysis
# (analysis_node/analysis_embed.h): one analysis, not a copy.
file(GLOB EPI_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/analysis_node/*.c)
list(REMOVE_ITEM EPI_ANALYSIS_SOURCES ${CMAKE_SOURCE_DIR}/analysis_node/node_main.c)
add_library(epi_analysis STATIC ${EPI_ANALYSIS_SOURCES})
target_include_directories(epi_analysis PUBLIC ${CMAKE_SOURCE_DIR}/analysis_node)
target_link_libraries(epi_analysis PUBLIC epi_io PkgConfig::GLIB)
foreach(prog sim_node analysis_node simctl)
  file(GLOB src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${prog}/*.c)
  if(prog STREQUAL analysis_node)
    set(src ${CMAKE_SOURCE_DIR}/analysis_node/node_main.c)
  endif()
  if(src)
    add_executable(${prog} ${src})
    target_link_libraries(${prog} PRIVATE epi_io PkgConfig::GLIB)
    if(NOT prog STREQUAL simctl)
      target_link_libraries(${prog} PRIVATE epi_analysis)
    endif()
    if(CAIRO_FOUND)
      target_link_libraries(${prog} PRIVATE PkgConfig::CAIRO)
      target_compile_definitions(${prog} PRIVATE EPI_HAVE_CAIRO=1)
    endif()
  endif()
endforeach()

# tools/: one program per file (epi_loginfo, epi_export, ...), each linking epi_io (built
# just below)
file(GLOB EPI_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.c)

# epi_sweep: sweeps of batch runs from one spec (sweep/*.c; GSL for the statistics)
file(GLOB EPI_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sweep/*.c)
add_executable(epi_sweep ${EPI_SWEEP_SOURCES})
target_link_libraries(epi_sweep PRIVATE epi_io)

# epi_render: pictures of states from a log (cairo); reads PARAMS as analysis_node does.
# The drawing (render/*.c but its main.c) is a library that view_node links too: one
# renderer for logs and for the live view.
if(CAIRO_FOUND)
  file(GLOB EPI_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.c)
  list(REMOVE_ITEM EPI_RENDER_SOURCES ${CMAKE_SOURCE_DIR}/render/main.c)
  add_library(epi_render_lib STATIC ${EPI_RENDER_SOURCES}
    ${CMAKE_SOURCE_DIR}/analysis_node/params_msg.c)
  target_include_directories(epi_render_lib PUBLIC ${CMAKE_SOURCE_DIR}/render
    ${CMAKE_SOURCE_DIR}/analysis_node)
  target_link_libraries(epi_render_lib PUBLIC epi_io PkgConfig::CAIRO m)
  add_executable(epi_render ${CMAKE_SOURCE_DIR}/render/main.c)
  target_link_libraries(epi_render PRIVATE epi_render_lib)
  # view_node: the live picture of a run (STATE + PROFILE), headless PNGs or a window
  file(GLOB EPI_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/view_node/*.c)
  if(NOT GTK3_FOUND)
    # the window's files (window.c, controls.c) need GTK; the headless frames do not
    list(REMOVE_ITEM EPI_VIEW_SOURCES ${CMAKE_SOURCE_DIR}/view_node/window.c
      ${CMAKE_SOURCE_DIR}/view_node/controls.c)
  endif()
  # seq_track and stream_account: the same account of lost states as analysis_node's
  add_executable(view_node ${EPI_VIEW_SOURCES} ${CMAKE_SOURCE_DIR}/analysis_node/seq_track.c
    ${CMAKE_SOURCE_DIR}/analysis_node/stream_account.c)
  target_link_libraries(view_node PRIVATE epi_render_lib)
  if(GTK3_FOUND)
    target_link_libraries(view_node PRIVATE PkgConfig::GTK3)
    target_compile_definitions(view_node PRIVATE EPI_HAVE_GTK=1)
  endif()
endif()

# tools/*.c: one program each, linking epi_io
foreach(f ${EPI_TOOL_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_link_libraries(${name} PRIVATE epi_io)
endforeach()


# --- tests: every tests/test_*.c is a ctest, every tests/test_*.sh too ---------------------
enable_testing()
file(GLOB EPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.c)
add_library(epi_testlib STATIC ${CMAKE_SOURCE_DIR}/tests/testlib/testlib.c
  ${CMAKE_SOURCE_DIR}/tests/testlib/tissue.c ${CMAKE_SOURCE_DIR}/tests/testlib/cil_reference.c)
target_include_directories(epi_testlib PUBLIC ${CMAKE_SOURCE_DIR}/tests/testlib)
target_link_libraries(epi_testlib PUBLIC epi_io)

# --- benchmarks (print their figures; not part of ctest); they link the test library for
# the reference routines they time against (e.g. tests/testlib/cil_reference.c) ----------
file(GLOB EPI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.c)
foreach(f ${EPI_BENCH_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_link_libraries(${name} PRIVATE epi_testlib)
endforeach()
# bench_analysis (issue 15) times sim_node's cycle against analysis_node's analysis of one
# state in one process: sim_node/sim_run.c built into it, and the analysis library.
if(TARGET bench_analysis)
  target_sources(bench_analysis PRIVATE ${CMAKE_SOURCE_DIR}/sim_node/sim_run.c)
  target_include_directories(bench_analysis PRIVATE ${CMAKE_SOURCE_DIR}/sim_node)
  target_link_libraries(bench_analysis PRIVATE epi_analysis)
  target_compile_definitions(bench_analysis PRIVATE EPI_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
endif()
# The floor kernel of issue 13 (../shared/anchors/mclimit.c, outside the tree and not copied
# into it): built with GSL's taus2 when present, and run by bench_mc in alternating blocks.
set(EPI_MCLIMIT_SRC ${CMAKE_SOURCE_DIR}/../shared/anchors/mclimit.c)
if(EXISTS ${EPI_MCLIMIT_SRC})
  add_executable(mclimit ${EPI_MCLIMIT_SRC})
  target_compile_definitions(mclimit PRIVATE USE_GSL)
  target_compile_options(mclimit PRIVATE -O2 -w)
  target_link_libraries(mclimit PRIVATE PkgConfig::GSL m)
  add_dependencies(bench_mc mclimit)
  target_compile_definitions(bench_mc PRIVATE EPI_MCLIMIT="$<TARGET_FILE:mclimit>")
  # the same kernel with its software prefetch: the host's own flatness, beside bench_mc's
  add_executable(mclimit_prefetch ${EPI_MCLIMIT_SRC})
  target_compile_definitions(mclimit_prefetch PRIVATE USE_GSL PREFETCH)
  target_compile_options(mclimit_prefetch PRIVATE -O2 -w)
  target_link_libraries(mclimit_prefetch PRIVATE PkgConfig::GSL m)
  add_dependencies(bench_mc mclimit_prefetch)
  target_compile_definitions(bench_mc PRIVATE
    EPI_MCLIMIT_PREFETCH="$<TARGET_FILE:mclimit_prefetch>")
endif()
foreach(f ${EPI_TEST_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_link_libraries(${name} PRIVATE epi_testlib)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR};EPI_PYTHON=${EPI_PYTHON}" TIMEOUT 600)
endforeach()
# --- the worked examples of docs/contributing.md, built and tested like the rest ----------
# (not in the sanitizer build, which runs only the `security` tests, none of them an
# example's: the variants compile the model, the I/O library, the analysis and sim_node
# again, about 35 CPU s for the move's alone in this build, more under the sanitizers)
if(NOT EPI_SANITIZE)
# "Add an energy term": the model and the I/O library built again with one more term
# registered from outside the tree (tests/examples/free_tension.h, through the registry's
# EPI_TERMS_EXTRA_HEADER hook), and the generic term test plus the example's own on them.
add_library(epi_model_example STATIC ${EPI_MODEL_SOURCES})
target_include_directories(epi_model_example PUBLIC ${CMAKE_SOURCE_DIR}/model)
target_include_directories(epi_model_example PUBLIC ${CMAKE_SOURCE_DIR}/tests/examples)
target_compile_definitions(epi_model_example PUBLIC EPI_TERMS_EXTRA_HEADER="free_tension.h")
target_link_libraries(epi_model_example PUBLIC PkgConfig::GSL m)
add_library(epi_io_example STATIC ${EPI_IO_SOURCES})
target_include_directories(epi_io_example PUBLIC ${CMAKE_SOURCE_DIR}/io)
target_link_libraries(epi_io_example PUBLIC epi_model_example epi_lcmtypes PkgConfig::YAML
  PkgConfig::LCM)
add_library(epi_testlib_example STATIC ${CMAKE_SOURCE_DIR}/tests/testlib/testlib.c
  ${CMAKE_SOURCE_DIR}/tests/testlib/tissue.c)
target_include_directories(epi_testlib_example PUBLIC ${CMAKE_SOURCE_DIR}/tests/testlib)
target_link_libraries(epi_testlib_example PUBLIC epi_io_example)
foreach(f ${CMAKE_SOURCE_DIR}/tests/test_terms.c ${CMAKE_SOURCE_DIR}/tests/test_mc_incremental.c
    ${CMAKE_SOURCE_DIR}/tests/examples/test_free_tension.c)
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name}_example ${f})
  target_link_libraries(${name}_example PRIVATE epi_testlib_example)
  add_test(NAME ${name}_example COMMAND ${name}_example)
  set_tests_properties(${name}_example PROPERTIES TIMEOUT 600)
endforeach()
# "Add a move": the model built again with one more move registered from outside the tree
# (tests/examples/mc_rest.c, its registry line tests/examples/mc_rest.h through mc.h's
# EPI_MOVES_EXTRA_HEADER hook), and on it what a move reaches: the I/O library, the
# analysis and sim_node (sim_node_rest); the tests that carry moves by name run on that
# build, and the example's own (tests/examples/test_mc_rest.c: drawn at its weight in a run,
# counters by name in STATE, PARAMS, epi_loginfo and the Python reader, checkpoints of either
# build read by the other).
add_library(epi_model_rest STATIC ${EPI_MODEL_SOURCES} ${CMAKE_SOURCE_DIR}/tests/examples/mc_rest.c)
target_include_directories(epi_model_rest PUBLIC ${CMAKE_SOURCE_DIR}/model
  ${CMAKE_SOURCE_DIR}/tests/examples)
target_compile_definitions(epi_model_rest PUBLIC EPI_MOVES_EXTRA_HEADER="mc_rest.h")
target_link_libraries(epi_model_rest PUBLIC PkgConfig::GSL m)
add_library(epi_io_rest STATIC ${EPI_IO_SOURCES} ${EPI_VERSION_C})
add_dependencies(epi_io_rest epi_version_c)
target_include_directories(epi_io_rest PUBLIC ${CMAKE_SOURCE_DIR}/io)
target_link_libraries(epi_io_rest PUBLIC epi_model_rest epi_lcmtypes PkgConfig::YAML
  PkgConfig::LCM)
add_library(epi_analysis_rest STATIC ${EPI_ANALYSIS_SOURCES})
target_include_directories(epi_analysis_rest PUBLIC ${CMAKE_SOURCE_DIR}/analysis_node)
target_link_libraries(epi_analysis_rest PUBLIC epi_io_rest PkgConfig::GLIB)
file(GLOB EPI_SIM_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim_node/*.c)
add_executable(sim_node_rest ${EPI_SIM_NODE_SOURCES})
target_link_libraries(sim_node_rest PRIVATE epi_analysis_rest)
if(CAIRO_FOUND)
  target_link_libraries(sim_node_rest PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(sim_node_rest PRIVATE EPI_HAVE_CAIRO=1)
endif()
add_library(epi_testlib_rest STATIC ${CMAKE_SOURCE_DIR}/tests/testlib/testlib.c
  ${CMAKE_SOURCE_DIR}/tests/testlib/tissue.c)
target_include_directories(epi_testlib_rest PUBLIC ${CMAKE_SOURCE_DIR}/tests/testlib)
target_link_libraries(epi_testlib_rest PUBLIC epi_io_rest)
foreach(f ${CMAKE_SOURCE_DIR}/tests/test_mc_moves.c ${CMAKE_SOURCE_DIR}/tests/test_params_counters.c
    ${CMAKE_SOURCE_DIR}/tests/test_checkpoint.c ${CMAKE_SOURCE_DIR}/tests/examples/test_mc_rest.c)
  get_filename_component(name ${f} NAME_WE)
  string(REGEX REPLACE "_rest$" "" name ${name}) # the example's own keeps its name, test_mc_rest
  add_executable(${name}_rest ${f})
  target_link_libraries(${name}_rest PRIVATE epi_testlib_rest)
  target_include_directories(${name}_rest PRIVATE ${CMAKE_SOURCE_DIR}/tests) # netns_util.h
  target_compile_definitions(${name}_rest PRIVATE TESTLIB_SIM_NODE="sim_node_rest")
  add_dependencies(${name}_rest sim_node_rest sim_node epi_loginfo epi_python)
  add_test(NAME ${name}_rest COMMAND ${name}_rest)
  set_tests_properties(${name}_rest PROPERTIES ENVIRONMENT
    "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR};EPI_PYTHON=${EPI_PYTHON}" TIMEOUT 600)
endforeach()
# "Add an observable": analysis_node built again with one more per-row observable registered
# from outside the tree (tests/examples/obs_area.h, through the table's
# ANALYSIS_OBS_EXTRA_HEADER hook, analysis_node/observables.h), and the example's test on it.
file(GLOB EPI_ANALYSIS_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/analysis_node/*.c)
add_executable(analysis_node_example ${EPI_ANALYSIS_EXAMPLE_SOURCES})
target_include_directories(analysis_node_example PRIVATE ${CMAKE_SOURCE_DIR}/tests/examples)
target_compile_definitions(analysis_node_example PRIVATE ANALYSIS_OBS_EXTRA_HEADER="obs_area.h")
target_link_libraries(analysis_node_example PRIVATE epi_io PkgConfig::GLIB)
add_test(NAME test_obs_area_example COMMAND bash ${CMAKE_SOURCE_DIR}/tests/examples/test_obs_area.sh)
set_tests_properties(test_obs_area_example PROPERTIES ENVIRONMENT
  "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR};EPI_PYTHON=${EPI_PYTHON}" TIMEOUT 600)
endif() # the worked examples

file(GLOB EPI_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.sh)
foreach(f ${EPI_TEST_SCRIPTS})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${f})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR};EPI_PYTHON=${EPI_PYTHON}" TIMEOUT 600)
endforeach()
# the window's test skips (77) only where Xvfb is not installed
if(TEST test_view_window)
  set_tests_properties(test_view_window PROPERTIES SKIP_RETURN_CODE 77)
endif()

# --- install: cmake --install build --prefix PREFIX (README, "Installing") --------------------
# PREFIX/bin the programs; PREFIX/share/epi/{scripts,config,lcmtypes,java,examples}; the C
# headers of the types in PREFIX/include/epi with libepi_lcmtypes.a and epi.pc (pkg-config);
# the Python reader with its generated types in PREFIX/lib/python3/dist-packages/epi.  The
# scripts find everything relative to their own place (scripts/epi-paths.sh), so the prefix
# can be moved as a whole.
include(GNUInstallDirs)
set(EPI_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/epi)
set(EPI_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING
    "where the Python package epi goes, relative to the prefix")
set(EPI_PROGRAMS sim_node analysis_node simctl epi_sweep)
if(CAIRO_FOUND)
  list(APPEND EPI_PROGRAMS epi_render view_node)
endif()
foreach(f ${EPI_TOOL_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND EPI_PROGRAMS ${name})
endforeach()
install(TARGETS ${EPI_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/launch scripts/replay scripts/lcm-spy scripts/sweep scripts/demo.sh
        DESTINATION ${EPI_INSTALL_DATADIR}/scripts)
install(FILES scripts/epi-paths.sh DESTINATION ${EPI_INSTALL_DATADIR}/scripts)
file(WRITE ${CMAKE_BINARY_DIR}/epi-installed.sh
  "# written by the install: where things are, relative to the prefix (scripts/epi-paths.sh)\n"
  "EPI_REL_BIN=${CMAKE_INSTALL_BINDIR}\nEPI_REL_DATA=${EPI_INSTALL_DATADIR}\n")
install(FILES ${CMAKE_BINARY_DIR}/epi-installed.sh DESTINATION ${EPI_INSTALL_DATADIR}/scripts)
install(DIRECTORY config/ DESTINATION ${EPI_INSTALL_DATADIR}/config FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY lcmtypes/ DESTINATION ${EPI_INSTALL_DATADIR}/lcmtypes FILES_MATCHING PATTERN "*.lcm")
install(DIRECTORY ${EPI_LCM_OUT}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/epi FILES_MATCHING PATTERN "*.h")
install(TARGETS epi_lcmtypes ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET epi_types_jar)
  install(FILES ${CMAKE_BINARY_DIR}/epi_types.jar DESTINATION ${EPI_INSTALL_DATADIR}/java)
endif()
install(DIRECTORY ${EPI_PY_OUT}/epi DESTINATION ${EPI_INSTALL_PYTHONDIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS python/examples/plot_profile.py DESTINATION ${EPI_INSTALL_DATADIR}/examples)
file(RELATIVE_PATH EPI_PC_PREFIX_REL /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p) # ../.. for lib
string(REGEX REPLACE "/$" "" EPI_PC_PREFIX_REL "${EPI_PC_PREFIX_REL}")
configure_file(${CMAKE_SOURCE_DIR}/cmake/epi.pc.in ${CMAKE_BINARY_DIR}/epi.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/epi.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Tests of what the bus, the command line and the disk may throw at the programs: run again
# in the sanitizer build (`ctest -L security`, scripts/test.sh).  Not test_fuzz_control (a
# 20000-cycle live run: over its 60 s limit under ASan; test_fuzz_decode covers the same
# decoders) nor test_config_errors (its signal timing assumes a fast start).
set(EPI_SECURITY_TESTS test_fuzz_decode test_analysis_reject test_checkpoint_bus
    test_checkpoint_nan test_disk_full test_log_writer test_wire_check test_msg_decode
    test_instances test_legacy_log test_render test_checkpoint test_config test_analysis_log
    test_extreme_params test_limits)
foreach(t ${EPI_SECURITY_TESTS})
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES LABELS security)
  endif()
endforeach()
