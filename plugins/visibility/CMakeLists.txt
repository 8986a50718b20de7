# Visibility (issue 26): method/ holds the visibility-driven searches over a 1D TF's opacity
# (Correa and Ma 2011), on the SDK's visibility histograms and evaluators; the panel, the plugin
# and the `visibility` and `visible` commands. The occlusion field is the SDK's (Occlusion.h), since
# the 2D designer and the SOM read it as an attribute.
tfd_add_method(tfd_visibility_method SOURCES method/VisibilityDesign.cpp method/VisibilityDesign.h)
if(TFD_BUILD_APP)
  add_library(tfd_visibility_widgets STATIC VisibilityPanel.cpp VisibilityPanel.h)
  set_target_properties(tfd_visibility_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_visibility_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_visibility_widgets PUBLIC tfd_visibility_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_visibility
    METADATA visibility.json
    SOURCES VisibilityPlugin.cpp VisibilityPlugin.h VisibilityCliCommands.cpp VisibilityCliCommands.h
    LIBRARIES tfd_visibility_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
