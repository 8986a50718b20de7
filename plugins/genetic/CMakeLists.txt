add_library(tfd_genetic_widgets STATIC GalleryPanel.cpp GalleryPanel.h ThumbnailGrid.cpp ThumbnailGrid.h
  GalleryModel.cpp GalleryModel.h GalleryCommands.cpp GalleryCommands.h)
set_target_properties(tfd_genetic_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(tfd_genetic_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tfd_genetic_widgets PUBLIC tfcore Qt6::Widgets PRIVATE tfd_warnings)

tfd_add_plugin(tfd_genetic
  METADATA genetic.json
  SOURCES GeneticPlugin.cpp GeneticPlugin.h
  LIBRARIES tfd_genetic_widgets)
