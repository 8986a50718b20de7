# The manual editor: draw the 1D TF by hand. method/: the edit operations (pure functions on a 1D
# TF, each wrapped in one undoable command by the editor).
tfd_add_method(tfd_manual_method SOURCES method/TfEdits.cpp method/TfEdits.h)
if(TFD_BUILD_APP)
  # The editor's widgets are a static library so that widget tests drive them directly; the plugin
  # wraps them.
  add_library(tfd_manual_widgets STATIC
    ManualEditorPanel.cpp ManualEditorPanel.h TransferFunctionPlot.cpp TransferFunctionPlot.h)
  set_target_properties(tfd_manual_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_manual_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_manual_widgets PUBLIC tfd_manual_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_manual
    METADATA manual.json
    SOURCES ManualEditorPlugin.cpp ManualEditorPlugin.h
    LIBRARIES tfd_manual_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
