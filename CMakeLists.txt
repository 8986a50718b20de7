cmake_minimum_required(VERSION 3.25)
project(TFDesigner VERSION 0.1.0
        DESCRIPTION "Transfer-function designer for direct volume rendering"
        HOMEPAGE_URL "https://tfdesigner.org"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TFD_BUILD_APP "Build the Qt shell, the CLI and the bundled plugins" ON)
option(TFD_BUILD_TESTS "Build the QtTest suites" ON)
option(TFD_BUILD_BENCH "Build the benchmarks in bench/" OFF)
option(TFD_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
option(TFD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

include(GNUInstallDirs)
include(GenerateExportHeader)

# The build tree mirrors the install tree (bin/, <libdir>/, <libdir>/tfdesigner/plugins), so the
# application finds its plugins in the same relative place in both.
set(TFD_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/tfdesigner/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(TFD_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${TFD_PLUGIN_INSTALL_DIR}")

# Designers' method libraries (shared between plugins, not part of the SDK) live beside the
# plugin folder, not in it: <libdir>/tfdesigner.
set(TFD_PRIVATE_LIB_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/tfdesigner")
set(TFD_PRIVATE_LIB_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${TFD_PRIVATE_LIB_INSTALL_DIR}")

# Relocatable installs: executables find the core's libraries next door, plugins find them two
# levels up.
file(RELATIVE_PATH TFD_BIN_TO_LIB "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${TFD_BIN_TO_LIB}")

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
if(TFD_BUILD_APP)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets LinguistTools)
endif()
if(TFD_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  enable_testing()
endif()

add_library(tfd_warnings INTERFACE)
target_compile_options(tfd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
if(TFD_WARNINGS_AS_ERRORS)
  target_compile_options(tfd_warnings INTERFACE -Werror)
endif()

include(cmake/TFDesignerPlugin.cmake)
include(cmake/TFDesignerData.cmake)
if(TFD_BUILD_TESTS)
  include(cmake/TFDesignerTesting.cmake)
endif()

add_subdirectory(core)
# The plugins' method libraries and their tests build without the app too (the sanitizer build);
# panels and plugin modules need it.
if(TFD_BUILD_APP OR TFD_BUILD_TESTS)
  add_subdirectory(plugins)
endif()
if(TFD_BUILD_APP)
  add_subdirectory(app)
  add_subdirectory(packaging)
  if(TFD_BUILD_BENCH)
    if(NOT TFD_BUILD_TESTS)
      add_subdirectory(tests/data)  # the synthetic DICOM writer the import benchmark uses
    endif()
    add_subdirectory(bench)
  endif()
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TFD_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
