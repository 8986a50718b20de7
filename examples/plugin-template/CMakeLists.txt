# A TF Designer plugin built out of tree against the installed SDK (package tfdesigner-dev):
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=/usr] && cmake --build build
# then point TFDESIGNER_PLUGIN_PATH at build/plugins (or copy the .so into the plugin folder).
cmake_minimum_required(VERSION 3.25)
project(TFDesignerPluginTemplate VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(TFDesigner 0.1 REQUIRED)

tfd_add_plugin(tfd_example_opacity_tools
  METADATA example.json
  SOURCES OpacityToolsPlugin.cpp OpacityToolsPlugin.h
  OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")
