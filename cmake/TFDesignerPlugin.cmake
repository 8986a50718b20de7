# tfd_add_plugin(<name> SOURCES <files...> [METADATA <json>] [LIBRARIES <targets...>] [NO_INSTALL]
#                [OUTPUT_DIRECTORY <dir>])
#
# Builds a TF Designer plugin: a Qt plugin module linked against the SDK (TFDesigner::core) and
# Qt Widgets, placed where the application looks for plugins (the build tree mirrors the install
# tree) and installed into the plugin folder. Used in-tree and, through the installed CMake package,
# by out-of-tree plugins.
function(tfd_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_INSTALL" "METADATA;OUTPUT_DIRECTORY" "SOURCES;LIBRARIES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "tfd_add_plugin(${name}): SOURCES is required")
  endif()
  find_package(Qt6 REQUIRED COMPONENTS Widgets)
  add_library(${name} MODULE ${arg_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  if(arg_METADATA)
    # moc reads the JSON named in Q_PLUGIN_METADATA; make edits to it rebuild the plugin.
    set_property(TARGET ${name} APPEND PROPERTY AUTOMOC_DEPEND_FILTERS "Q_PLUGIN_METADATA" "${arg_METADATA}")
    target_sources(${name} PRIVATE ${arg_METADATA})
  endif()
  target_link_libraries(${name} PRIVATE TFDesigner::core Qt6::Widgets ${arg_LIBRARIES})
  if(TARGET tfd_warnings)
    target_link_libraries(${name} PRIVATE tfd_warnings)
  endif()
  if(arg_OUTPUT_DIRECTORY)
    set(out "${arg_OUTPUT_DIRECTORY}")
  elseif(DEFINED TFD_PLUGIN_OUTPUT_DIR)
    set(out "${TFD_PLUGIN_OUTPUT_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}/plugins")
  endif()
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${out}")
  if(NOT arg_NO_INSTALL)
    if(NOT DEFINED TFD_PLUGIN_INSTALL_DIR)
      include(GNUInstallDirs)
      set(TFD_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/tfdesigner/plugins")
    endif()
    # Plugins find libtfcore two folders up (<libdir>/tfdesigner/plugins -> <libdir>).
    # Plugins find the core two folders up (<libdir>/tfdesigner/plugins -> <libdir>) and the
    # bundled designers' method libraries one up (<libdir>/tfdesigner).
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..:$ORIGIN/..")
    install(TARGETS ${name} LIBRARY DESTINATION "${TFD_PLUGIN_INSTALL_DIR}" COMPONENT runtime)
  endif()
endfunction()
