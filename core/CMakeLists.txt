# The core, one library per subsystem (each folder: include/tfd/ public headers, src/):
#   sdk/     libtfcore   the model and the plugin contract: what plugins link and see (installed
#                        with -dev); QtCore and QtGui only (QUndoStack lives in QtGui), no GL
#   import/  libtfimport volumes in and out: DICOM (DCMTK), NRRD, MetaImage, NIfTI (nifti2), raw
#   render/  libtfrender the CPU reference renderer, pre-integration, what the GL renderer uploads,
#                        slice images and the probe
#   host/    libtfhost   the plugin host: plugin manager, host context (thumbnails), sessions,
#                        TF file formats, the export to ParaView
#   movie/   libtfmovie  movies (turntables, clipping sweeps, history walks) through FFmpeg
find_package(Threads REQUIRED)

# tfd_core_library(<name> <export alias> SOURCES ... [PUBLIC_HEADERS ...]): a shared library of
# the core with its export header, hidden visibility and the project's version.
function(tfd_core_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC_HEADERS")
  add_library(${name} SHARED ${arg_PUBLIC_HEADERS} ${arg_SOURCES})
  generate_export_header(${name} EXPORT_FILE_NAME "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/${name}_export.h")
  target_include_directories(${name} PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tfdesigner>")
  target_link_libraries(${name} PRIVATE tfd_warnings)
  set_target_properties(${name} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME ${name})
endfunction()

# Hot loops are optimised even in Debug builds (at -O0 a test-sized SOM fit or render takes
# seconds instead of milliseconds); sanitizer builds keep their flags. -fno-math-errno lets
# square roots vectorise (nothing here reads errno).
function(tfd_optimise_always)
  set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno)
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS -O2)
  endif()
endfunction()

add_subdirectory(sdk)
add_subdirectory(import)
add_subdirectory(render)
add_subdirectory(host)
add_subdirectory(movie)
