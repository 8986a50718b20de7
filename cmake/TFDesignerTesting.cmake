# What every test suite shares (the core's in tests/, each plugin's in plugins/<name>/tests/):
# tfd_add_test(), the real scans' folder and an environment that keeps tests off the user's
# settings and plugin folders. Included before the plugins, so their test folders can use it.

set(TFD_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/test-output")
set(TFD_TEST_PLUGIN_DIR "${CMAKE_BINARY_DIR}/tests/testplugins")
file(MAKE_DIRECTORY "${TFD_TEST_OUTPUT_DIR}")
set(TFD_TEST_ENVIRONMENT
  "XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-home/config"
  "XDG_DATA_HOME=${CMAKE_BINARY_DIR}/test-home/data"
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/test-home/runtime"
  "TFDESIGNER_PLUGIN_PATH="
  "TFD_NO_CLOSE_PROMPT=1")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/test-home/runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/test-home/runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
# GUI suites: real widgets driven by QTest events under Xvfb (scripts/test runs ctest in xvfb-run).
set(TFD_GUI_ENVIRONMENT "QT_QPA_PLATFORM=xcb" "LIBGL_ALWAYS_SOFTWARE=1")

# tfd_add_test(<name> SOURCES <files> [LIBRARIES <targets>] [LABELS <labels>] [ENVIRONMENT <k=v...>] [GUI])
function(tfd_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "GUI" "" "SOURCES;LIBRARIES;LABELS;ENVIRONMENT")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE tfcore tfimport tfrender tfhost Qt6::Test tfd_warnings ${arg_LIBRARIES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  target_compile_definitions(${name} PRIVATE
    TFD_TEST_OUTPUT_DIR="${TFD_TEST_OUTPUT_DIR}" TFD_TEST_PLUGIN_DIR="${TFD_TEST_PLUGIN_DIR}"
    TFD_BUNDLED_PLUGIN_DIR="${TFD_PLUGIN_OUTPUT_DIR}" TFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ${TFD_DATA_DEFINITIONS})
  add_test(NAME ${name} COMMAND ${name})
  set(env ${TFD_TEST_ENVIRONMENT} ${arg_ENVIRONMENT})
  if(arg_GUI)
    list(APPEND env ${TFD_GUI_ENVIRONMENT})
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" LABELS "${arg_LABELS}" TIMEOUT 300)
endfunction()
