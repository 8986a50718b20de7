# The map designer's widgets are a static library so that widget tests drive them directly.
add_library(tfd_som_widgets STATIC MapView.cpp MapView.h SomPanel.cpp SomPanel.h)
set_target_properties(tfd_som_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(tfd_som_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tfd_som_widgets PUBLIC tfcore Qt6::Widgets PRIVATE tfd_warnings)

tfd_add_plugin(tfd_som
  METADATA som.json
  SOURCES SomPlugin.cpp SomPlugin.h
  LIBRARIES tfd_som_widgets)
