# 2D transfer functions (Kniss, Kindlmann and Hansen). method/: the "tf2d" kind (widgets over two
# attributes, classified into the render contract's 2D table) and the joint histogram.
tfd_add_method(tfd_tf2d_method
  SOURCES method/TransferFunction2D.cpp method/TransferFunction2D.h method/Histogram2D.cpp method/Histogram2D.h
          method/Tf2dFileFormats.cpp method/Tf2dFileFormats.h method/WidgetVisibility.cpp method/WidgetVisibility.h)
tfd_optimise_always(method/Histogram2D.cpp method/TransferFunction2D.cpp)
if(TFD_BUILD_APP)
  add_library(tfd_tf2d_widgets STATIC Histogram2DView.cpp Histogram2DView.h Tf2dPanel.cpp Tf2dPanel.h)
  set_target_properties(tfd_tf2d_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_tf2d_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_tf2d_widgets PUBLIC tfd_tf2d_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_tf2d
    METADATA tf2d.json
    SOURCES Tf2dPlugin.cpp Tf2dPlugin.h Tf2dCliCommand.cpp Tf2dCliCommand.h
    LIBRARIES tfd_tf2d_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
