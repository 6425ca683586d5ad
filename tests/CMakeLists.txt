# Tests compile file by file: their files' helpers (error_of, from, ...) share names, which one
# unity batch cannot hold, and a test is read best on its own.
set(CMAKE_UNITY_BUILD OFF)

# The sanitizer build's test environment (-DSWARM_SANITIZE=ON), on every test below: Debian's
# Fast DDS 2.9.1 (libfastrtps, built without sanitizers) frees a StatisticsWriterImpl through a
# base pointer whose size differs from the allocated one, and AddressSanitizer aborts every DDS
# test with new-delete-type-mismatch inside that library, not in this project's code. ASan's
# suppressions file cannot name this report (its suppressions cover interceptor_via_fun,
# interceptor_via_lib and odr_violation only; new-delete-type-mismatch is raised by the allocator,
# which checks no suppression), so the narrowest switch there is turns this one check off:
# new_delete_type_mismatch=0. Every other ASan check (heap overflow, use after free, double free,
# leaks, mismatched malloc/delete) and UBSan stay on.
set(SWARM_TEST_ENVIRONMENT "")
if(SWARM_SANITIZE)
  set(SWARM_TEST_ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
endif()
# gtest_discover_tests properties: the timeout, and the environment above when there is one.
set(SWARM_TEST_PROPERTIES TIMEOUT 300)
if(SWARM_TEST_ENVIRONMENT)
  list(APPEND SWARM_TEST_PROPERTIES ENVIRONMENT "${SWARM_TEST_ENVIRONMENT}")
endif()
# swarm_test_environment(TEST...): the environment above on tests made with add_test.
function(swarm_test_environment)
  if(SWARM_TEST_ENVIRONMENT)
    set_tests_properties(${ARGN} PROPERTIES ENVIRONMENT "${SWARM_TEST_ENVIRONMENT}")
  endif()
endfunction()

# swarm_add_unit_test(NAME [SERIAL] [COST N] SOURCES... LIBS ...): one gtest executable, each test
# case a ctest test. COST: ctest starts costlier tests first; a fresh build folder has no timings
# of its own yet, so a test that takes minutes says so here, or it may start last and run alone.
function(swarm_add_unit_test name)
  cmake_parse_arguments(T "SERIAL" "COST" "SOURCES;LIBS" ${ARGN})
  set(properties ${SWARM_TEST_PROPERTIES})
  if(T_COST)
    list(APPEND properties COST ${T_COST})
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main swarm_warnings)
  target_compile_definitions(${name} PRIVATE SWARM_SHARED_DIR="${SWARM_SHARED_DIR}"
    SWARM_SOURCE_DIR="${SWARM_SOURCE_DIR}" SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(T_SERIAL)
    # Whole-system runs time robots and restarts: run them one at a time, not beside other tests.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties} RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  endif()
endfunction()

# The test-only npm packages (tests/js/package-lock.json, pinned) are installed by one ctest
# fixture into build/js, so a build needs no network; every test that runs node on them requires
# it. One fixture for all: two installs into one folder at once (ctest -j) break each other.
find_program(SWARM_NODE node REQUIRED)
set(SWARM_JS_DIR ${CMAKE_BINARY_DIR}/js)
add_test(NAME js_packages_setup COMMAND ${SWARM_SOURCE_DIR}/tests/js/setup.sh ${SWARM_JS_DIR})
set_tests_properties(js_packages_setup PROPERTIES FIXTURES_SETUP js_packages TIMEOUT 600)

# Every folder under tests/ with a CMakeLists.txt is a test layer (unit tests per library,
# integration tests across processes, benchmarks).
file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT dirs)
foreach(dir ${dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(name ${dir} NAME)
    if(name STREQUAL "bench" AND NOT SWARM_BUILD_BENCHMARKS)
      continue()
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()

# The docs' figures (tables, distances, positions, log lines) against what the commands print now:
# deploy/scripts/docs-figures.sh --check runs them (about 60 s) and names every figure that differs.
# It runs swarm-bench-table4, a benchmark, so it needs SWARM_BUILD_BENCHMARKS; jq comes from
# install-deps.sh. Its figures come from fixed seeds and it masks whatever the wall clock sets, so
# it runs beside other tests; COST starts it early (about a minute).
if(SWARM_BUILD_BENCHMARKS)
  add_test(NAME docs.figures
           COMMAND ${SWARM_SOURCE_DIR}/deploy/scripts/docs-figures.sh --check --build ${CMAKE_BINARY_DIR})
  set(docs_figures_env "SWARM_SHARED_DIR=${SWARM_SHARED_DIR}")
  if(SWARM_TEST_ENVIRONMENT)
    list(APPEND docs_figures_env "${SWARM_TEST_ENVIRONMENT}")
  endif()
  set_tests_properties(docs.figures PROPERTIES TIMEOUT 600 COST 60
                       ENVIRONMENT "${docs_figures_env}")
endif()
