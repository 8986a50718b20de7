# libtfcore: the plugin SDK. The model (volume, TFs, the render contract, document, commands,
# history, derived data), the plugin contract and the job runner. Installed with -dev; nothing
# here needs DCMTK, GL or a designer's internals.
file(RELATIVE_PATH TFD_BIN_TO_PLUGIN_DIR "/${CMAKE_INSTALL_BINDIR}" "/${TFD_PLUGIN_INSTALL_DIR}")
configure_file(include/tfd/Version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/tfd/Version.h" @ONLY)

set(TFCORE_PUBLIC_HEADERS
  include/tfd/Classification.h
  include/tfd/ColourMaps.h
  include/tfd/Commands.h
  include/tfd/DerivedData.h
  include/tfd/Derivatives.h
  include/tfd/Document.h
  include/tfd/HistoryTree.h
  include/tfd/InteractionState.h
  include/tfd/JobRunner.h
  include/tfd/LabelMap.h
  include/tfd/Occlusion.h
  include/tfd/PluginInterface.h
  include/tfd/Presets.h
  include/tfd/SDK.h
  include/tfd/SlicerVolumeProperty.h
  include/tfd/TfFileFormat.h
  include/tfd/TransferFunction.h
  include/tfd/TransferFunction1D.h
  include/tfd/ViewState.h
  include/tfd/Visibility.h
  include/tfd/VoxelFeatures.h
  include/tfd/Volume.h)
tfd_core_library(tfcore
  PUBLIC_HEADERS ${TFCORE_PUBLIC_HEADERS}
  SOURCES
    # The model: volumes, TFs and the render contract, the document, undo commands, history,
    # the plugin contract and the TF file-format registry.
    src/model/Classification.cpp
    src/model/Commands.cpp
    src/model/Document.cpp
    src/model/HistoryTree.cpp
    src/model/InteractionState.cpp
    src/model/PluginInterface.cpp
    src/model/TfFileFormat.cpp
    src/model/TransferFunction.cpp
    src/model/TransferFunction1D.cpp
    src/model/ViewState.cpp
    src/model/Volume.cpp
    # Background jobs (and, in internal/, the loop splitter they share).
    src/jobs/JobRunner.cpp
    # Colour maps (ParaView's presets) and the TF presets.
    src/colour/ColourMaps.cpp
    src/colour/Presets.cpp
    # Other tools' files that more than one format reads (3D Slicer's volume property).
    src/formats/SlicerVolumeProperty.cpp
    # Derived data and the derivatives every designer reads.
    src/derived/DerivedData.cpp
    src/derived/Derivatives.cpp
    src/derived/LabelMap.cpp
    src/derived/Occlusion.cpp
    src/derived/VoxelFeatures.cpp
    # Visibility histograms (what the renderers measure and the designers read).
    src/visibility/Visibility.cpp)
# Helpers the bundled code shares but the SDK does not promise (not installed): the loop splitter
# and its AVX dispatch macros (Parallel.h), and translation across lupdate contexts (Translate.h).
target_sources(tfcore PRIVATE internal/tfd/Parallel.h internal/tfd/Translate.h)
target_include_directories(tfcore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>")
add_library(TFDesigner::core ALIAS tfcore)
set_target_properties(tfcore PROPERTIES EXPORT_NAME core)
tfd_optimise_always(src/derived/Derivatives.cpp src/derived/Occlusion.cpp src/derived/VoxelFeatures.cpp src/model/Classification.cpp)
target_link_libraries(tfcore PUBLIC Qt6::Core Qt6::Gui PRIVATE Threads::Threads)
# The colour-map presets (ColourMaps.h), taken from ParaView by scripts/make-colourmaps.py.
qt_add_resources(tfcore tfd_colourmaps PREFIX /tfdesigner BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/colourmaps/paraview-5.11.json)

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
