# libtfhost: what a host of plugins needs (the shell, the CLI, tests): the plugin manager, the
# PluginContext implementation with its thumbnail service, sessions and TF file formats.
tfd_core_library(tfhost
  PUBLIC_HEADERS include/tfd/HostContext.h include/tfd/MemoryAccount.h include/tfd/ParaViewExport.h include/tfd/PluginManager.h include/tfd/Session.h include/tfd/TfFileDetails.h include/tfd/TfFormats.h
  SOURCES src/HostContext.cpp src/MemoryAccount.cpp src/ParaViewExport.cpp src/PluginManager.cpp src/Session.cpp src/TfFormats.cpp
    # One file per TF file format (the registry is the SDK's TfFileFormat).
    src/formats/OneDimensionalFormat.cpp src/formats/NativeFormat.cpp src/formats/ParaViewFormat.cpp src/formats/SlicerFormats.cpp
    src/formats/ImageVis3DFormat.cpp src/formats/VoreenFormat.cpp src/formats/InviwoFormat.cpp)
target_link_libraries(tfhost PUBLIC tfcore tfrender tfimport)
install(TARGETS tfhost LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)
