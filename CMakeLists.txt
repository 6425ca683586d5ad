cmake_minimum_required(VERSION 3.22)
# RelWithDebInfo (the default build) with line tables only (-g1), not full debug info: backtraces,
# sanitizer reports and perf still name file and line, and the build takes a third less time
# (a Fast DDS or Boost.Geometry file: 35 s with -g, 22.5 s with -g1, 20.7 s with none). For a
# debugger's view of locals, configure -DCMAKE_BUILD_TYPE=Debug or pass the flags yourself.
# Set before project() so that a value given on the command line still wins.
if(NOT DEFINED CMAKE_CXX_FLAGS_RELWITHDEBINFO)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C++ flags of RelWithDebInfo")
endif()
if(NOT DEFINED CMAKE_C_FLAGS_RELWITHDEBINFO)
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "C flags of RelWithDebInfo")
endif()
project(pso_swarm VERSION 0.1.0 LANGUAGES C CXX)

# One build for the whole system. Every executable lands in <build>/bin and is named swarm-<name>.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARM_BUILD_TESTS "Build the tests" ON)
option(SWARM_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark; pagmo2 baseline if found)" ON)
option(SWARM_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(SWARM_WERROR "Treat the project's own warnings as errors (CI turns it on)" OFF)
# Unity builds: the sources of each library compile in batches of eight, so the
# headers of Fast DDS, Boost.Geometry, CLI11 and nlohmann-json are parsed and their templates
# instantiated once a batch instead of once a file. Tests compile file by file (tests/ turns it
# off: their helpers share names), and so does the sanitizer build of the cores
# (deploy/scripts/sanitize-cores.sh), which keeps each file's own includes complete. Services
# compile file by file too (see below).
option(SWARM_UNITY_BUILD "Compile each library's sources in batches (faster builds)" ON)
if(SWARM_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# Warnings for the project's own code only (generated code is compiled with its own flags).
add_library(swarm_warnings INTERFACE)
target_compile_options(swarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(SWARM_WERROR)
  target_compile_options(swarm_warnings INTERFACE -Werror)
endif()

# LLVM's linker when it is there (install-deps.sh installs it): the tests link Fast DDS, Boost and
# gtest into some 60 executables, and GNU ld spent 15 % of the build on them.
include(CheckLinkerFlag)
option(SWARM_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(SWARM_USE_LLD)
  check_linker_flag(CXX -fuse-ld=lld SWARM_HAVE_LLD)
  if(SWARM_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

if(SWARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CLI11 REQUIRED)

set(SWARM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Where the shared data (surveys, paper) of the workplace lives: tests read surveys from here.
set(SWARM_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Folder holding data/surveys")

add_subdirectory(idl)

# Libraries, services and tests each live in a folder of their own with a CMakeLists.txt;
# new folders are picked up without editing this file.
foreach(area libs services)
  if(area STREQUAL "services")
    # A service is its main.cpp and one DDS shell: nothing to batch, and a shell's private types
    # inside its Impl would read as a header's to the compiler (-Wsubobject-linkage).
    set(CMAKE_UNITY_BUILD OFF)
  endif()
  file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*)
  list(SORT dirs)
  foreach(dir ${dirs})
    if(EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endforeach()

# What the main job needs (deploy/scripts/demo.sh builds only this): the launcher and the six
# services the default launch file starts. Tests, benchmarks and tools build with `all`.
add_custom_target(swarm-search DEPENDS swarm-launch swarm-recorder swarm-localization
  swarm-gateway swarm-rssi swarm-planner swarm-optimizer)

if(SWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
