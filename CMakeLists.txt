cmake_minimum_required(VERSION 3.22)
project(Loft VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Design high-power model rockets and predict their flight")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LOFT_BUILD_GUI "Build the Qt desktop app (ui/ and loft)" ON)
option(LOFT_BUILD_TESTS "Build the QTest suites" ON)
option(LOFT_BUILD_BENCH "Build the Google Benchmark flight benchmark" ON)
option(LOFT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOFT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies the sanitizers)" OFF)

# Sanitized builds (packaging/sanitize.sh, tests/fuzz/run.sh): every target, so that a report
# from any library is caught; undefined behaviour aborts instead of printing and going on.
if(LOFT_SANITIZE OR LOFT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Tests that hold code to a CPU-time budget skip that check: instrumented code is several
  # times slower, and the budget is a release-build figure.
  add_compile_definitions(LOFT_SANITIZED_BUILD)
endif()
if(LOFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LOFT_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
  endif()
  # Coverage instrumentation for the fuzzer in every library; only the targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Link-time optimisation of the programs (issue 16, docs/performance.md "sixth round"): a flight
# crosses core's libraries on every right-hand side (sim -> aero -> atmosphere -> motor), which
# only the linker can inline. Core's libraries are compiled with their intermediate code beside
# the ordinary code (-ffat-lto-objects, loft_add_domain); the shipped programs (loft-cli, loft)
# and the benchmark link with -flto and optimise across them (loft_optimize_at_link), while the
# test executables link the ordinary code, so their many links stay as cheap as before. The
# results are the same bit for bit (no -ffast-math: inlining does not change IEEE arithmetic).
option(LOFT_LTO "Link loft-cli, loft and bench_flight with link-time optimisation (GCC, Release)" ON)
set(LOFT_LTO_ACTIVE OFF)
if(LOFT_LTO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND NOT (LOFT_SANITIZE OR LOFT_FUZZ))
  set(LOFT_LTO_ACTIVE ON)
  # The archives' symbol index must include the intermediate code: GCC's wrappers of ar/ranlib.
  set(CMAKE_AR "${CMAKE_CXX_COMPILER_AR}")
  set(CMAKE_RANLIB "${CMAKE_CXX_COMPILER_RANLIB}")
endif()
function(loft_optimize_at_link target)
  if(LOFT_LTO_ACTIVE)
    target_link_options(${target} PRIVATE -flto=auto)
  endif()
endfunction()
# GCC's linker plugin runs link-time optimisation on any link that meets intermediate code,
# -flto or not, so the test executables say -fno-lto (the fat objects' ordinary code). Only on
# them: a -fno-lto on a program's link turns its -flto=auto off, wherever the two stand.
function(loft_link_without_lto target)
  if(LOFT_LTO_ACTIVE)
    target_link_options(${target} PRIVATE -fno-lto)
  endif()
endfunction()

# Profile-guided optimisation (issue 16, docs/performance.md "seventh round"). packaging/build.sh
# builds loft-cli instrumented (LOFT_PGO=generate), flies the bundled examples with it
# (packaging/pgo-train.sh writes the profile to LOFT_PGO_DIR), then builds everything with that
# profile (LOFT_PGO=use): core's libraries and loft-cli are compiled with it, the other targets
# as before. Only code layout, inlining and branch decisions follow the profile; no -ffast-math,
# so the results are the same bit for bit (checked: simulate --json of the four examples and a
# 100,000-run Monte Carlo's JSON). In use, a source edited since the profile was taken is
# compiled without it for what changed (-Wno-coverage-mismatch), never wrongly.
set(LOFT_PGO "" CACHE STRING "Profile-guided optimisation of core and loft-cli (GCC): empty (off), generate or use")
set(LOFT_PGO_DIR "${CMAKE_BINARY_DIR}/pgo-profile" CACHE PATH "Where LOFT_PGO=generate's programs write the profile and use reads it")
set(LOFT_PGO_FLAGS "")
if(LOFT_PGO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT (LOFT_SANITIZE OR LOFT_FUZZ))
  if(LOFT_PGO STREQUAL "generate")
    set(LOFT_PGO_FLAGS "-fprofile-generate=${LOFT_PGO_DIR}")
    # Every program linking an instrumented library needs GCC's profiling runtime.
    add_link_options("-fprofile-generate=${LOFT_PGO_DIR}")
  elseif(LOFT_PGO STREQUAL "use")
    # Functions the training never ran keep their ordinary optimisation (partial training).
    set(LOFT_PGO_FLAGS "-fprofile-use=${LOFT_PGO_DIR}" -fprofile-partial-training -Wno-missing-profile
        -Wno-coverage-mismatch)
  else()
    message(FATAL_ERROR "LOFT_PGO must be empty, generate or use (it is '${LOFT_PGO}')")
  endif()
endif()
function(loft_optimize_with_profile target)
  if(LOFT_PGO_FLAGS)
    target_compile_options(${target} PRIVATE ${LOFT_PGO_FLAGS})
    target_link_options(${target} PRIVATE ${LOFT_PGO_FLAGS})
  endif()
endfunction()

# Source-tree locations handed to tests and tools as compile definitions.
set(LOFT_RESOURCES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
get_filename_component(LOFT_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(app/cli)

if(LOFT_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Concurrent Test)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(ui)
  add_subdirectory(app/gui)
endif()

if(LOFT_BUILD_TESTS)
  if(NOT TARGET Qt6::Test)
    find_package(Qt6 6.2 REQUIRED COMPONENTS Core Test)
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()

if(LOFT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(LOFT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

include(packaging/Packaging.cmake)
