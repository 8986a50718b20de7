tfd_add_test(test_som SOURCES test_som.cpp LIBRARIES tfd_som_method LABELS core)
if(TFD_BUILD_APP)
  tfd_add_test(test_som_panel SOURCES test_som_panel.cpp LIBRARIES tfd_som_widgets Qt6::Widgets LABELS gui GUI)
endif()
