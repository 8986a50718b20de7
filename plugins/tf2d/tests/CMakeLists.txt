tfd_add_test(test_tf2d SOURCES test_tf2d.cpp LIBRARIES tfd_tf2d_method LABELS core)
if(TFD_BUILD_APP)
  tfd_add_test(test_tf2d_panel SOURCES test_tf2d_panel.cpp LIBRARIES tfd_tf2d_widgets Qt6::Widgets LABELS gui GUI)
endif()
