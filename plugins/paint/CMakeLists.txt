# Paint (issue 27): keep and hide strokes on the slices train a classifier on the painted voxels'
# features (the SDK's voxel features, as the SOM's), which classifies every voxel into a keep
# probability; the "paint-classifier" TF kind draws it, "Make TF" fits the nearest 1D TF with its
# IoU. method/ holds the strokes, the classifier, the TF kind and the fit; the panel, the plugin and
# the `classify` command beside them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
tfd_add_method(tfd_paint_method
  SOURCES method/PaintStrokes.cpp method/PaintStrokes.h method/PaintClassifier.cpp method/PaintClassifier.h
          method/ClassifierTransferFunction.cpp method/ClassifierTransferFunction.h
          method/FitTransferFunction.cpp method/FitTransferFunction.h
  LIBRARIES Eigen3::Eigen)
# Training and classifying millions of voxels are hot loops even in Debug builds.
tfd_optimise_always(method/PaintClassifier.cpp method/FitTransferFunction.cpp method/PaintStrokes.cpp)
if(TFD_BUILD_APP)
  add_library(tfd_paint_widgets STATIC PaintPanel.cpp PaintPanel.h)
  set_target_properties(tfd_paint_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_paint_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_paint_widgets PUBLIC tfd_paint_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_paint
    METADATA paint.json
    SOURCES PaintPlugin.cpp PaintPlugin.h PaintCliCommand.cpp PaintCliCommand.h
    LIBRARIES tfd_paint_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
