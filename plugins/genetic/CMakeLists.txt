# The genetic gallery (level 1 of the two-level interface). method/: the genetic operators on 1D
# TFs and the gallery's design (what each tile emphasises, the look rule that folds
# near-duplicates), built on the boundary method.
tfd_add_method(tfd_genetic_method
  SOURCES method/Genetic.cpp method/Genetic.h method/GalleryDesign.cpp method/GalleryDesign.h
  LIBRARIES tfd_boundary_method)
if(TFD_BUILD_APP)
  add_library(tfd_genetic_widgets STATIC GalleryPanel.cpp GalleryPanel.h ThumbnailGrid.cpp ThumbnailGrid.h
    GalleryModel.cpp GalleryModel.h GalleryCommands.cpp GalleryCommands.h)
  set_target_properties(tfd_genetic_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_genetic_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_genetic_widgets PUBLIC tfd_genetic_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_genetic
    METADATA genetic.json
    SOURCES GeneticPlugin.cpp GeneticPlugin.h GalleryCliCommand.cpp GalleryCliCommand.h
    LIBRARIES tfd_genetic_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
