# Plugins built only to test the plugin manager: one good, and one for each way a plugin can be
# broken. They go to their own folder, never to the bundled plugin folder, and are not installed.
set(out "${TFD_TEST_PLUGIN_DIR}")
foreach(p good wrongiid oldapi throwing missingsymbol badmeta dependent needsmissing needsnewer needsthrowing)
  tfd_add_plugin(tfd_test_${p} SOURCES ${p}/Plugin.cpp METADATA ${p}/plugin.json NO_INSTALL OUTPUT_DIRECTORY "${out}")
endforeach()
# A shared library that is not a Qt plugin at all.
add_library(tfd_test_notaplugin SHARED notaplugin/library.cpp)
set_target_properties(tfd_test_notaplugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${out}")
