# The shell (a static library shared by the executable and the GUI tests), the tfdesigner
# executable and the tfdesigner-cli command-line tool.
# The GL volume renderer: shared by the shell (the 3D view, export, GL thumbnails) and the CLI's
# bench-render.
qt_add_library(tfd_glrender STATIC render/GlVolumeRenderer.cpp render/GlVolumeRenderer.h render/LevelOfDetail.cpp render/LevelOfDetail.h
  render/OffscreenRenderer.cpp render/OffscreenRenderer.h)
target_include_directories(tfd_glrender PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
qt_add_resources(tfd_glrender tfd_shaders PREFIX /tfdesigner BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/shaders/raycast.vert ${PROJECT_SOURCE_DIR}/resources/shaders/raycast.frag
        ${PROJECT_SOURCE_DIR}/resources/shaders/slicer.vert ${PROJECT_SOURCE_DIR}/resources/shaders/slicer.frag
        ${PROJECT_SOURCE_DIR}/resources/shaders/volume_common.glsl)
target_link_libraries(tfd_glrender PUBLIC tfcore tfrender Qt6::Gui Qt6::OpenGL PRIVATE tfd_warnings)

qt_add_library(tfdesigner_shell STATIC
  AboutPluginsDialog.cpp AboutPluginsDialog.h
  DicomBrowserDialog.cpp DicomBrowserDialog.h
  ExportImageDialog.cpp ExportImageDialog.h
  CropBoxHandles.cpp CropBoxHandles.h
  ClippingPlanesPanel.cpp ClippingPlanesPanel.h
  CropBoxPanel.cpp CropBoxPanel.h
  Exporter.cpp Exporter.h
  FieldSelector.cpp FieldSelector.h
  JobProgressWidget.cpp JobProgressWidget.h
  LightKitPanel.cpp LightKitPanel.h
  MainWindow.cpp MainWindow.h
  MovieDialog.cpp MovieDialog.h
  MprPanel.cpp MprPanel.h
  PreferencesDialog.cpp PreferencesDialog.h
  RenderSettingsCommand.cpp RenderSettingsCommand.h
  RenderSettingsPanel.cpp RenderSettingsPanel.h
  RawImportDialog.cpp RawImportDialog.h
  SessionController.cpp SessionController.h
  ShadowsPanel.cpp ShadowsPanel.h
  Translations.cpp Translations.h
  UserGuideDialog.cpp UserGuideDialog.h
  UserMessages.h
  ViewActions.cpp ViewActions.h
  VolumeOpener.cpp VolumeOpener.h
  VolumeView.cpp VolumeView.h
  WorkspaceLayout.cpp WorkspaceLayout.h
  render/GlThumbnailService.cpp render/GlThumbnailService.h)
target_include_directories(tfdesigner_shell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Help > User Guide reads the sources' docs/ in a build tree (the package installs them).
target_compile_definitions(tfdesigner_shell PRIVATE TFD_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# Target-based resources: Qt links them as objects, so a static library's resources are not lost.
qt_add_resources(tfdesigner_shell tfdesigner_resources PREFIX /tfdesigner BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/tfdesigner.svg)
target_link_libraries(tfdesigner_shell PUBLIC tfd_glrender tfcore tfimport tfrender tfhost tfmovie Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets PRIVATE tfd_warnings)

qt_add_executable(tfdesigner main.cpp)
target_link_libraries(tfdesigner PRIVATE tfdesigner_shell tfd_warnings)

file(GLOB TFD_TRANSLATED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
     ${PROJECT_SOURCE_DIR}/core/*/src/*.cpp ${PROJECT_SOURCE_DIR}/core/*/src/*/*.cpp ${PROJECT_SOURCE_DIR}/core/*/include/tfd/*.h
     ${PROJECT_SOURCE_DIR}/plugins/*/*.cpp ${PROJECT_SOURCE_DIR}/plugins/*/*.h
     ${PROJECT_SOURCE_DIR}/plugins/*/method/*.cpp ${PROJECT_SOURCE_DIR}/plugins/*/method/*.h)
# Translations: lupdate scans the shell, core and bundled plugin sources (target update_translations);
# the build compiles the .ts files to .qm and embeds them under :/i18n.
qt_add_translations(tfdesigner_shell
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/tfdesigner_pt_BR.ts
  SOURCES ${TFD_TRANSLATED_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/core/sdk/include ${PROJECT_SOURCE_DIR}/core/import/include
                      ${PROJECT_SOURCE_DIR}/core/render/include ${PROJECT_SOURCE_DIR}/core/host/include
                      ${PROJECT_SOURCE_DIR}/core/movie/include
  LUPDATE_OPTIONS -no-obsolete -locations none)
if(TFD_BUILD_TESTS)
  # Every message the user can see is translated: lupdate into a copy of each .ts, failing on any
  # new or unfinished message (cmake/CheckTranslations.cmake).
  string(REPLACE ";" "\n" tfd_sources_text "${TFD_TRANSLATED_SOURCES}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/translated_sources.txt" "${tfd_sources_text}")
  set(tfd_translation_includes ${PROJECT_SOURCE_DIR}/core/sdk/include ${PROJECT_SOURCE_DIR}/core/import/include
                               ${PROJECT_SOURCE_DIR}/core/render/include ${PROJECT_SOURCE_DIR}/core/host/include
                      ${PROJECT_SOURCE_DIR}/core/movie/include)
  string(REPLACE ";" "|" tfd_translation_includes "${tfd_translation_includes}")
  add_test(NAME test_translations_complete
           COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DSOURCES_FILE=${CMAKE_CURRENT_BINARY_DIR}/translated_sources.txt
                   -DINCLUDES=${tfd_translation_includes} -DTS_FILES=${PROJECT_SOURCE_DIR}/translations/tfdesigner_pt_BR.ts
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translation-check -P ${PROJECT_SOURCE_DIR}/cmake/CheckTranslations.cmake)
  set_tests_properties(test_translations_complete PROPERTIES LABELS core)
endif()

add_subdirectory(cli)

install(TARGETS tfdesigner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
