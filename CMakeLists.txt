cmake_minimum_required(VERSION 3.16)
project(epi_cil C)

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
if(EPI_WERROR)
  add_compile_options(-Werror)
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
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
add_library(epi_lcmtypes STATIC ${EPI_LCM_SOURCES})
target_include_directories(epi_lcmtypes PUBLIC ${EPI_LCM_OUT})
target_link_libraries(epi_lcmtypes PUBLIC PkgConfig::LCM)
set_target_properties(epi_lcmtypes PROPERTIES C_EXTENSIONS ON)
target_compile_options(epi_lcmtypes PRIVATE -Wno-error -w)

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
add_library(epi_io STATIC ${EPI_IO_SOURCES})
target_include_directories(epi_io PUBLIC ${CMAKE_SOURCE_DIR}/io)
target_link_libraries(epi_io PUBLIC epi_model epi_lcmtypes PkgConfig::YAML PkgConfig::LCM)

# --- programs ----------------------------------------------------------------------------
foreach(prog sim_node analysis_node simctl)
  file(GLOB src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${prog}/*.c)
  if(src)
    add_executable(${prog} ${src})
    target_link_libraries(${prog} PRIVATE epi_io)
    if(CAIRO_FOUND)
      target_link_libraries(${prog} PRIVATE PkgConfig::CAIRO)
      target_compile_definitions(${prog} PRIVATE EPI_HAVE_CAIRO=1)
    endif()
  endif()
endforeach()

# epi_render: pictures of states from a log (cairo)
if(CAIRO_FOUND)
  add_executable(epi_render ${CMAKE_SOURCE_DIR}/render/epi_render.c)
  target_link_libraries(epi_render PRIVATE epi_io PkgConfig::CAIRO)
endif()

# --- benchmarks (print their figures; not part of ctest) -----------------------------------
file(GLOB EPI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.c)
foreach(f ${EPI_BENCH_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_link_libraries(${name} PRIVATE epi_io)
endforeach()

# --- tests: every tests/test_*.c is a ctest, every tests/test_*.sh too ---------------------
enable_testing()
file(GLOB EPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.c)
add_library(epi_testlib STATIC ${CMAKE_SOURCE_DIR}/tests/testlib/testlib.c
  ${CMAKE_SOURCE_DIR}/tests/testlib/tissue.c)
target_include_directories(epi_testlib PUBLIC ${CMAKE_SOURCE_DIR}/tests/testlib)
target_link_libraries(epi_testlib PUBLIC epi_io)
foreach(f ${EPI_TEST_SOURCES})
  get_filename_component(name ${f} NAME_WE)
  add_executable(${name} ${f})
  target_link_libraries(${name} PRIVATE epi_testlib)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 600)
endforeach()
file(GLOB EPI_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.sh)
foreach(f ${EPI_TEST_SCRIPTS})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${f})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "EPI_SOURCE_DIR=${CMAKE_SOURCE_DIR};EPI_BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 600)
endforeach()
