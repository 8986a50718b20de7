tfd_add_test(test_tf2d SOURCES test_tf2d.cpp LIBRARIES tfd_tf2d_method LABELS core)
if(TFD_BUILD_APP)
  tfd_add_test(test_tf2d_panel SOURCES test_tf2d_panel.cpp LIBRARIES tfd_tf2d_widgets Qt6::Widgets LABELS gui GUI)
  tfd_add_test(test_tf2d_render SOURCES test_tf2d_render.cpp LIBRARIES tfd_tf2d_method tfd_glrender LABELS gui data GUI)
  tfd_add_test(test_tf2d_cli SOURCES test_tf2d_cli.cpp LABELS app)
  target_compile_definitions(test_tf2d_cli PRIVATE TFD_CLI="$<TARGET_FILE:tfdesigner-cli>")
  add_dependencies(test_tf2d_cli tfdesigner-cli tfd_tf2d)
  set_tests_properties(test_tf2d_cli PROPERTIES RESOURCE_LOCK paraview)  # see tests/gui/CMakeLists.txt
endif()
