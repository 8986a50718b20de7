# QtTest suites, run by ctest. Core suites (model, algorithms, plugin manager) also build under the
# asan preset; GUI suites need the shell and run under Xvfb (scripts/test wraps ctest in xvfb-run).

find_package(ZLIB REQUIRED)
# Real scans the project shares beside its clone (../shared/data): a Philips head CT, DICOM
# validation sets. Tests that need them skip with a message when they are absent.
if(NOT DEFINED TFD_SHARED_DATA)
  set(TFD_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")
  if(NOT EXISTS "${TFD_SHARED_DATA}" AND EXISTS "/work/shared/data")
    set(TFD_SHARED_DATA "/work/shared/data")
  endif()
endif()
get_filename_component(TFD_SHARED_DATA "${TFD_SHARED_DATA}" ABSOLUTE)
set(TFD_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/test-output")
set(TFD_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/tests/testplugins")
file(MAKE_DIRECTORY "${TFD_TEST_OUTPUT_DIR}")
# Tests never read or write the user's settings or plugin folders.
set(TFD_TEST_ENVIRONMENT
  "XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-home/config"
  "XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-home/data"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test-home/runtime"
  "TFDESIGNER_PLUGIN_PATH="
  "TFD_NO_CLOSE_PROMPT=1")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-home/runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/test-home/runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# tfd_add_test(<name> SOURCES <files> [LIBRARIES <targets>] [LABELS <labels>] [ENVIRONMENT <k=v...>])
function(tfd_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES;LABELS;ENVIRONMENT")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE tfcore Qt6::Test tfd_warnings ${arg_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    TFD_TEST_OUTPUT_DIR="${TFD_TEST_OUTPUT_DIR}" TFD_TEST_PLUGIN_DIR="${TFD_TEST_PLUGIN_DIR}"
    TFD_BUNDLED_PLUGIN_DIR="${TFD_PLUGIN_OUTPUT_DIR}" TFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${TFD_TEST_ENVIRONMENT};${arg_ENVIRONMENT}"
                       LABELS "${arg_LABELS}" TIMEOUT 300)
endfunction()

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
