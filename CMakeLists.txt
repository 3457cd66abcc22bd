cmake_minimum_required(VERSION 3.25)
project(cvs_validate LANGUAGES C CXX)

# Release unless the caller chose otherwise (single-config generators only).
get_property(is_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(NOT is_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

# ccache, when installed, caches every compilation (a rebuild after `git pull` or a branch switch
# recompiles only what changed); CVS_USE_CCACHE=OFF turns it off. Its sloppiness settings let it
# cache translation units that use the precompiled headers below.
option(CVS_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(CCACHE_PROGRAM ccache)
if(CVS_USE_CCACHE AND CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
  message(STATUS "Compiling through ${CCACHE_PROGRAM}")
endif()

# Unity build: each target compiles its sources in batches of CVS_UNITY_BATCH_SIZE files, so the
# templates of Eigen, nlohmann-json and GoogleTest are instantiated once per batch instead of once
# per file (a fresh build takes a third of the time). Files therefore keep their file-local names
# unique within a target. CVS_UNITY_BUILD=OFF compiles file by file (to check that every file
# includes what it uses, or to rebuild one file alone after an edit).
option(CVS_UNITY_BUILD "Compile each target's sources in batches" ON)
set(CVS_UNITY_BATCH_SIZE 8 CACHE STRING "Source files per unity batch")
set(CMAKE_UNITY_BUILD ${CVS_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE ${CVS_UNITY_BATCH_SIZE})

# Sanitizers (`make sanitize`): CVS_SANITIZE=ON builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal. Fuzzing (`make fuzz`, clang only): CVS_FUZZ=ON
# instruments everything for libFuzzer's coverage and both sanitizers and builds one fuzzer per
# reader (tests/fuzz/).
option(CVS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CVS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(CVS_SANITIZE OR CVS_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CVS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---------------------------------------------------------------------------
# Dependencies: all from Debian packages, nothing fetched.
# ---------------------------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(NLopt 2.7 REQUIRED)
# Boost.Random's Sobol sequence (Joe-Kuo direction numbers) for the studies' designs; headers only.
find_package(Boost 1.74 REQUIRED)

# HDF5: the serial C library (Debian also ships the OpenMPI flavour side by side).
set(HDF5_PREFER_PARALLEL FALSE)
find_package(HDF5 REQUIRED COMPONENTS C HL)
# Open MPI (Debian's default MPI) for parameter studies over ranks (pipeline/study/study_ranks).
find_package(MPI REQUIRED COMPONENTS CXX)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Found a parallel HDF5 (${HDF5_C_INCLUDE_DIRS}); the serial one is required")
endif()

# SUNDIALS (CVODES for the dynamics and their sensitivities, KINSOL for quasi-static equilibria): the packaged CMake config when it provides the alias targets, else find_library.
set(sundials_components cvodes kinsol nvecserial sunmatrixdense sunlinsoldense)
find_package(SUNDIALS 6 QUIET CONFIG COMPONENTS ${sundials_components})
add_library(cvs_sundials INTERFACE)
set(sundials_config_usable ${SUNDIALS_FOUND})
foreach(component IN LISTS sundials_components)
  if(NOT TARGET SUNDIALS::${component})
    set(sundials_config_usable FALSE)
  endif()
endforeach()
if(sundials_config_usable)
  foreach(component IN LISTS sundials_components)
    target_link_libraries(cvs_sundials INTERFACE SUNDIALS::${component})
  endforeach()
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION} from its CMake config")
else()
  find_path(SUNDIALS_INCLUDE_DIR cvodes/cvodes.h REQUIRED)
  target_include_directories(cvs_sundials INTERFACE ${SUNDIALS_INCLUDE_DIR})
  foreach(component IN LISTS sundials_components generic)
    find_library(SUNDIALS_${component}_LIBRARY sundials_${component} REQUIRED)
    target_link_libraries(cvs_sundials INTERFACE ${SUNDIALS_${component}_LIBRARY})
  endforeach()
  message(STATUS "SUNDIALS from find_library (${SUNDIALS_INCLUDE_DIR})")
endif()

# ---------------------------------------------------------------------------
# code_version(): `git describe` of the source tree ("-dirty" for edited code), regenerated on every build.
# The script only rewrites the source when the text changes, so nothing rebuilds needlessly.
# ---------------------------------------------------------------------------
set(generated_dir ${CMAKE_BINARY_DIR}/generated)
set(code_version_source ${generated_dir}/pipeline/code_version.cpp)
set(code_version_script ${generated_dir}/write_code_version.cmake)
file(WRITE ${code_version_script} [=[
# Generated by CMakeLists.txt; run with -DSOURCE_DIR=... -DOUTPUT=...
set(version "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} describe --always --tags
    RESULT_VARIABLE describe_result
    OUTPUT_VARIABLE describe_output
    OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
  if(describe_result EQUAL 0 AND NOT describe_output STREQUAL "")
    set(version "${describe_output}")
    # "-dirty" when a tracked file differs from the commit, except the correlation history that
    # `cvs validate` itself appends to (data, not code: it must not change the program).
    execute_process(
      COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain --untracked-files=no -- .
              ":(exclude)reports/correlation_history.tsv"
      RESULT_VARIABLE status_result
      OUTPUT_VARIABLE status_output
      OUTPUT_STRIP_TRAILING_WHITESPACE
      ERROR_QUIET)
    if(status_result EQUAL 0 AND NOT status_output STREQUAL "")
      set(version "${version}-dirty")
    endif()
  endif()
endif()
string(REPLACE "\\" "\\\\" version "${version}")
string(REPLACE "\"" "\\\"" version "${version}")
set(text "// Generated at build time from `git describe --always --tags` and `git status`; do not edit.
#include \"pipeline/version.hpp\"

namespace cvs {
const char* code_version() { return \"${version}\"; }
} // namespace cvs
")
set(previous_text "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous_text)
endif()
if(NOT previous_text STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
]=])
add_custom_target(cvs_code_version ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${code_version_source}
          -P ${code_version_script}
  BYPRODUCTS ${code_version_source}
  COMMENT "Checking code_version (git describe)"
  VERBATIM)

# ---------------------------------------------------------------------------
# Targets. Globs may be empty while the tree is being written; empty ones are skipped
# (cvs_core then becomes an interface library so that its dependants still link).
# ---------------------------------------------------------------------------
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
file(GLOB_RECURSE pipeline_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pipeline/*.cpp)
list(FILTER pipeline_sources EXCLUDE REGEX "/pipeline/cli/")
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pipeline/cli/*.cpp)
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/reports/*.cpp)
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)

# Engine: model, dynamics, integration.
if(core_sources)
  add_library(cvs_core STATIC ${core_sources})
  set(core_scope PUBLIC)
else()
  add_library(cvs_core INTERFACE)
  set(core_scope INTERFACE)
endif()
target_include_directories(cvs_core ${core_scope} ${CMAKE_SOURCE_DIR})
target_link_libraries(cvs_core ${core_scope} Eigen3::Eigen cvs_sundials)

# Pipeline: case loading, units, results files; always holds the generated code_version.
add_library(cvs_pipeline STATIC ${pipeline_sources} ${code_version_source})
add_dependencies(cvs_pipeline cvs_code_version)
target_include_directories(cvs_pipeline PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(cvs_pipeline PUBLIC cvs_core hdf5::hdf5 hdf5::hdf5_hl MPI::MPI_CXX Boost::headers nlohmann_json::nlohmann_json NLopt::nlopt)

# Report generator: HTML pages with gnuplot plots, over the pipeline's comparisons.
if(report_sources)
  add_library(cvs_reports STATIC ${report_sources})
  target_link_libraries(cvs_reports PUBLIC cvs_pipeline)
else()
  add_library(cvs_reports INTERFACE)
  target_link_libraries(cvs_reports INTERFACE cvs_pipeline)
endif()

# Command line front end.
if(cli_sources)
  add_executable(cvs ${cli_sources})
  target_link_libraries(cvs PRIVATE cvs_reports)
endif()

# Precompiled headers: the heavy third-party headers (Eigen, nlohmann-json, GoogleTest) and the
# standard headers most files include are parsed once per target instead of once per file.
# CVS_PRECOMPILED_HEADERS=OFF builds without them (to check that every file includes what it uses).
option(CVS_PRECOMPILED_HEADERS "Precompile the heavy third-party and standard headers" ON)
set(cvs_standard_headers <algorithm> <array> <cmath> <cstddef> <filesystem> <functional> <limits> <map>
    <memory> <optional> <stdexcept> <string> <string_view> <utility> <vector>)
set(cvs_engine_headers <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky> ${cvs_standard_headers})
set(cvs_pipeline_headers ${cvs_engine_headers} <nlohmann/json.hpp>)
function(cvs_precompile target)
  if(CVS_PRECOMPILED_HEADERS AND TARGET ${target})
    get_target_property(target_type ${target} TYPE)
    if(NOT target_type STREQUAL "INTERFACE_LIBRARY")
      target_precompile_headers(${target} PRIVATE ${ARGN})
    endif()
  endif()
endfunction()
cvs_precompile(cvs_core ${cvs_engine_headers})
cvs_precompile(cvs_pipeline ${cvs_pipeline_headers})
cvs_precompile(cvs_reports ${cvs_pipeline_headers})

# Tests: GoogleTest, run from the source root so that cases/... open by relative path.
enable_testing()
if(test_sources)
  include(GoogleTest)
  # The fuzzers' entry points too: tests/fuzz/fuzz_regressions_test.cpp replays their corpus.
  add_executable(cvs_tests ${test_sources} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_entry_points.cpp)
  target_compile_definitions(cvs_tests PRIVATE CVS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_definitions(cvs_tests PRIVATE CVS_BINARY="$<TARGET_FILE:cvs>")
  add_dependencies(cvs_tests cvs)
  target_link_libraries(cvs_tests PRIVATE cvs_reports GTest::gmock GTest::gtest_main)
  # XDMF (libxdmf-dev, its serial build): the library ParaView's XDMF3 reader is built on; the
  # tests read the results' .xdmf files with it, as ParaView does. Its headers use Boost and libxml2.
  find_path(XDMF_INCLUDE_DIR XdmfReader.hpp REQUIRED)
  find_library(XDMF_LIBRARY Xdmf PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/serial NO_DEFAULT_PATH REQUIRED)
  find_library(XDMF_CORE_LIBRARY XdmfCore PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/xdmf/serial NO_DEFAULT_PATH REQUIRED)
  find_package(LibXml2 REQUIRED)
  target_include_directories(cvs_tests SYSTEM PRIVATE ${XDMF_INCLUDE_DIR})
  target_link_libraries(cvs_tests PRIVATE ${XDMF_LIBRARY} ${XDMF_CORE_LIBRARY} LibXml2::LibXml2 Boost::headers)
  # Its headers (Loki, Boost's shared_ptr) stay out of the other test files.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/pipeline/run/results_xdmf_test.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
  cvs_precompile(cvs_tests ${cvs_pipeline_headers} <gtest/gtest.h>)
  # It replaces the global operator new to count allocations; compiled alone so that no other
  # test file sees the replacement inline.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/core/no_allocation_test.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  gtest_discover_tests(cvs_tests
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)
endif()

# Fuzzers: one libFuzzer program per reader, each driving an entry point of tests/fuzz/.
if(CVS_FUZZ)
  foreach(entry case_loader iso_mme_reader measured_csv_reader deck_import)
    add_executable(fuzz_${entry} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzzer_main.cpp
                                 ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_entry_points.cpp)
    target_compile_definitions(fuzz_${entry} PRIVATE CVS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CVS_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${entry} PRIVATE cvs_pipeline)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${entry} PROPERTIES UNITY_BUILD OFF)
  endforeach()
endif()

# Benchmarks: Google Benchmark.
# MuJoCo (Debian's libmujoco-dev), the reference of the chain benchmarks, where it is installed.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  list(FILTER bench_sources EXCLUDE REGEX "/bench/mujoco_")
endif()
if(bench_sources)
  add_executable(cvs_bench ${bench_sources})
  target_compile_definitions(cvs_bench PRIVATE CVS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CVS_BINARY="$<TARGET_FILE:cvs>")
  add_dependencies(cvs_bench cvs)
  target_link_libraries(cvs_bench PRIVATE cvs_reports benchmark::benchmark_main)
  if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
    target_include_directories(cvs_bench PRIVATE ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(cvs_bench PRIVATE ${MUJOCO_LIBRARY})
  endif()
  cvs_precompile(cvs_bench ${cvs_pipeline_headers} <benchmark/benchmark.h>)
endif()
