# The SOM map designer (thesis, chapter 5). method/: voxel signatures, the map and its training,
# the RBF reduction of every voxel to map coordinates, and the map TF kind ("som-map", registered
# by the plugin).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
tfd_add_method(tfd_som_method
  SOURCES method/SomMap.cpp method/SomMap.h method/SomReduction.cpp method/SomReduction.h
          method/SomSignatures.h method/MapTransferFunction.cpp method/MapTransferFunction.h
          method/SomKernels.h
  LIBRARIES Eigen3::Eigen)
tfd_optimise_always(method/SomMap.cpp method/SomReduction.cpp)
# The same seed trains the same map on every machine: without contraction, the AVX-512, AVX2 and
# baseline clones of the training kernels do the same IEEE operations in the same order (fused
# multiply-adds round differently and break near-ties between almost equal cells differently).
set_property(SOURCE method/SomMap.cpp APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
if(TFD_BUILD_APP)
  # The map designer's widgets are a static library so that widget tests drive them directly.
  add_library(tfd_som_widgets STATIC MapView.cpp MapView.h SomPanel.cpp SomPanel.h)
  set_target_properties(tfd_som_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_som_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_som_widgets PUBLIC tfd_som_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_som
    METADATA som.json
    SOURCES SomPlugin.cpp SomPlugin.h SomCliCommand.cpp SomCliCommand.h
    LIBRARIES tfd_som_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
