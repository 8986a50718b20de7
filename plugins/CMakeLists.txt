# The bundled designers. Each folder holds one TF method end to end: method/ (its algorithms and
# TF kinds, a library its tests link), the panel, the plugin (which registers its kinds and CLI
# commands) and tests/. Method libraries and their tests build without the app as well (the
# sanitizer build); panels and plugin modules need it.
# tfd_add_method(<name> [SHARED] SOURCES ... [LIBRARIES ...]): a designer's method library, its
# folder on the include path. Static (linked into its plugin and its tests) unless another
# designer shares it: then shared, exported, and installed beside the plugin folder.
function(tfd_add_method name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SHARED" "" "SOURCES;LIBRARIES")
  if(arg_SHARED)
    add_library(${name} SHARED ${arg_SOURCES})
    generate_export_header(${name} EXPORT_FILE_NAME "${CMAKE_CURRENT_BINARY_DIR}/${name}_export.h")
    target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_BINARY_DIR}")
    set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                          LIBRARY_OUTPUT_DIRECTORY "${TFD_PRIVATE_LIB_OUTPUT_DIR}" INSTALL_RPATH "$ORIGIN/..")
    install(TARGETS ${name} LIBRARY DESTINATION "${TFD_PRIVATE_LIB_INSTALL_DIR}" COMPONENT runtime NAMELINK_SKIP)
  else()
    add_library(${name} STATIC ${arg_SOURCES})
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/method")
  target_link_libraries(${name} PUBLIC tfcore ${arg_LIBRARIES} PRIVATE tfd_warnings)
endfunction()

add_subdirectory(manual)
add_subdirectory(history)
add_subdirectory(boundary)
add_subdirectory(genetic)
add_subdirectory(som)
add_subdirectory(tf2d)
add_subdirectory(visibility)
add_subdirectory(paint)
add_subdirectory(labels)
