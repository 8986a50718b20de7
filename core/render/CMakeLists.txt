# libtfrender: the CPU reference renderer over the render contract, pre-integration tables, the
# textures and block ranges the GL renderer uploads, and slice images (MPR, the clipping plane's
# inset, the probe). No GL.
tfd_core_library(tfrender
  PUBLIC_HEADERS include/tfd/ColourLegend.h include/tfd/CpuRenderer.h include/tfd/Illumination.h include/tfd/Mpr.h include/tfd/PreIntegration.h include/tfd/Probe.h include/tfd/RenderSupport.h
  SOURCES src/ColourLegend.cpp src/CpuRenderer.cpp src/Illumination.cpp src/Mpr.cpp src/PreIntegration.cpp src/Probe.cpp src/RenderSupport.cpp)
tfd_optimise_always(src/CpuRenderer.cpp src/Illumination.cpp src/PreIntegration.cpp)
target_link_libraries(tfrender PUBLIC tfcore PRIVATE Threads::Threads)
install(TARGETS tfrender LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)
