tfd_add_test(test_tfedits SOURCES test_tfedits.cpp LIBRARIES tfd_manual_method LABELS core)
if(TFD_BUILD_APP)
  tfd_add_test(test_manualeditor SOURCES test_manualeditor.cpp LIBRARIES tfd_manual_widgets Qt6::Widgets LABELS gui GUI)
endif()
