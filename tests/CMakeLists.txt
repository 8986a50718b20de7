# QtTest suites, run by ctest. Core suites (model, algorithms, plugin manager) also build under the
# asan preset; GUI suites need the shell and run under Xvfb (scripts/test wraps ctest in xvfb-run).

find_package(ZLIB REQUIRED)
# tfd_add_test() and the shared environment: cmake/TFDesignerTesting.cmake.

add_subdirectory(data)
add_subdirectory(plugins)
add_subdirectory(core)
if(TFD_BUILD_APP)
  add_subdirectory(gui)
endif()

if(TFD_BUILD_APP)
  add_test(NAME test_package COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/package/test_package.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(test_package PROPERTIES LABELS package TIMEOUT 600 RUN_SERIAL ON
                       ENVIRONMENT "${TFD_TEST_ENVIRONMENT};TFD_NO_CLOSE_PROMPT=1")
endif()
