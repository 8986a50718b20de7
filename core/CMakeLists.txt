# libtfcore: the plugin SDK. Plain C++ with QtCore/QtGui (QUndoStack lives in QtGui in Qt 6); no GL.
include(GenerateExportHeader)

file(RELATIVE_PATH TFD_BIN_TO_PLUGIN_DIR "/${CMAKE_INSTALL_BINDIR}" "/${TFD_PLUGIN_INSTALL_DIR}")
configure_file(include/tfd/Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/Version.h" @ONLY)

set(TFCORE_PUBLIC_HEADERS
  include/tfd/BoundaryEmphasis.h
  include/tfd/Commands.h
  include/tfd/CpuRenderer.h
  include/tfd/DicomImport.h
  include/tfd/Document.h
  include/tfd/Genetic.h
  include/tfd/GalleryDesign.h
  include/tfd/HistoryLayout.h
  include/tfd/HistoryTree.h
  include/tfd/HostContext.h
  include/tfd/JobRunner.h
  include/tfd/MapTransferFunction.h
  include/tfd/Mpr.h
  include/tfd/PluginInterface.h
  include/tfd/PluginManager.h
  include/tfd/PreIntegration.h
  include/tfd/Presets.h
  include/tfd/Probe.h
  include/tfd/RenderSupport.h
  include/tfd/SamplePhantom.h
  include/tfd/SomMap.h
  include/tfd/SomReduction.h
  include/tfd/SomSignatures.h
  include/tfd/Session.h
  include/tfd/VolumeIO.h
  include/tfd/SDK.h
  include/tfd/TfEdits.h
  include/tfd/TfFormats.h
  include/tfd/TransferFunction.h
  include/tfd/TransferFunction1D.h
  include/tfd/ViewState.h
  include/tfd/Volume.h)

add_library(tfcore SHARED
  ${TFCORE_PUBLIC_HEADERS}
  src/BoundaryEmphasis.cpp
  src/BoundaryTfs.cpp
  src/GalleryDesign.cpp
  src/Genetic.cpp
  src/Commands.cpp
  src/CpuRenderer.cpp
  src/DicomHeader.cpp
  src/DicomHeader.h
  src/DicomLoad.cpp
  src/DicomScan.cpp
  src/Document.cpp
  src/HistoryLayout.cpp
  src/HistoryTree.cpp
  src/HostContext.cpp
  src/JobRunner.cpp
  src/MapTransferFunction.cpp
  src/MemoryCheck.cpp
  src/MemoryCheck.h
  src/Mpr.cpp
  src/NiftiIO.cpp
  src/Parallel.h
  src/PluginManager.cpp
  src/PreIntegration.cpp
  src/Presets.cpp
  src/Probe.cpp
  src/RenderSupport.cpp
  src/ReaderSupport.h
  src/ResearchFormats.cpp
  src/ResearchFormats.h
  src/SamplePhantom.cpp
  src/SomMap.cpp
  src/SomReduction.cpp
  src/SomSignatures.cpp
  src/Session.cpp
  src/VolumeIO.cpp
  src/TfEdits.cpp
  src/TfFormats.cpp
  src/TransferFunction.cpp
  src/ViewState.cpp
  src/VolumeWriters.cpp
  src/Volume.cpp)
add_library(TFDesigner::core ALIAS tfcore)
# The SOM's training and RBF loops (and Eigen's LU) are optimised even in Debug builds: at -O0 a
# test-sized fit takes seconds instead of milliseconds. Sanitizer builds keep their own flags.
# -fno-math-errno lets square roots vectorise (nothing here reads errno).
set(tfd_som_sources src/SomMap.cpp src/SomReduction.cpp src/SomSignatures.cpp src/CpuRenderer.cpp src/PreIntegration.cpp)
set_property(SOURCE ${tfd_som_sources} APPEND PROPERTY COMPILE_OPTIONS -fno-math-errno)
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  set_property(SOURCE ${tfd_som_sources} APPEND PROPERTY COMPILE_OPTIONS -O2)
endif()

generate_export_header(tfcore EXPORT_FILE_NAME "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/tfcore_export.h")
target_include_directories(tfcore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tfdesigner>")
target_link_libraries(tfcore PUBLIC Qt6::Core Qt6::Gui PRIVATE tfd_warnings)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# DICOM: DCMTK's parser, its functional-group reader (dcmfg), its image stage (BitsStored, sign, colour models) and its JPEG, JPEG-LS
# and RLE decoders. NIfTI: Debian's nifti2 library (reads NIfTI-1 and -2, gzip through znzlib).
find_package(DCMTK REQUIRED CONFIG)
find_library(TFD_NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(TFD_ZNZ_LIBRARY znz REQUIRED)
find_path(TFD_NIFTI_INCLUDE nifti/nifti2_io.h REQUIRED)
target_include_directories(tfcore SYSTEM PRIVATE ${TFD_NIFTI_INCLUDE} ${TFD_NIFTI_INCLUDE}/nifti)
target_link_libraries(tfcore PRIVATE Threads::Threads ZLIB::ZLIB Eigen3::Eigen
  DCMTK::dcmdata DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmimgle DCMTK::dcmimage DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd DCMTK::oflog
  ${TFD_NIFTI2_LIBRARY} ${TFD_ZNZ_LIBRARY})
set_target_properties(tfcore PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME core OUTPUT_NAME tfcore)

install(TARGETS tfcore EXPORT TFDesignerTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tfdesigner)
install(FILES ${TFCORE_PUBLIC_HEADERS}
  "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/tfcore_export.h"
  "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/Version.h"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tfdesigner/tfd COMPONENT dev)

# The CMake package: find_package(TFDesigner) gives TFDesigner::core and tfd_add_plugin().
include(CMakePackageConfigHelpers)
set(TFD_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/TFDesigner")
install(EXPORT TFDesignerTargets NAMESPACE TFDesigner:: DESTINATION ${TFD_CMAKE_DIR} COMPONENT dev)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/TFDesignerConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/TFDesignerConfig.cmake" INSTALL_DESTINATION ${TFD_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/TFDesignerConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/TFDesignerConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/TFDesignerConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/TFDesignerPlugin.cmake"
  DESTINATION ${TFD_CMAKE_DIR} COMPONENT dev)
