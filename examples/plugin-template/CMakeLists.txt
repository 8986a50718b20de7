# A TF Designer plugin built out of tree against the installed SDK (package tfdesigner-dev):
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=/usr] && cmake --build build
# then point TFDESIGNER_PLUGIN_PATH at build/plugins (or copy the .so into the plugin folder).
# docs/PLUGINS.md walks through it.
cmake_minimum_required(VERSION 3.25)
project(TFDesignerPluginTemplate VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(TFDesigner 0.1 REQUIRED)

tfd_add_plugin(tfd_example_bands
  METADATA example.json
  SOURCES BandsPlugin.cpp BandsPlugin.h BandsTransferFunction.cpp BandsTransferFunction.h
          BandsPanel.cpp BandsPanel.h BandsCliCommand.cpp BandsCliCommand.h BandsFileFormat.cpp BandsFileFormat.h
          EdgeBandsTransferFunction.cpp EdgeBandsTransferFunction.h
  OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")

# Its tests: the kind against its definition, through the SDK's render contract.
option(TFD_EXAMPLE_TESTS "Build the example's tests" ON)
if(TFD_EXAMPLE_TESTS)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  enable_testing()
  add_executable(test_bands tests/test_bands.cpp BandsTransferFunction.cpp BandsTransferFunction.h BandsFileFormat.cpp BandsFileFormat.h
                 EdgeBandsTransferFunction.cpp EdgeBandsTransferFunction.h)
  target_include_directories(test_bands PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(test_bands PROPERTIES AUTOMOC ON)
  target_link_libraries(test_bands PRIVATE TFDesigner::core Qt6::Test)
  add_test(NAME test_bands COMMAND test_bands)
endif()
