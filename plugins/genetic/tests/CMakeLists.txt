tfd_add_test(test_genetic SOURCES test_genetic.cpp LIBRARIES tfd_genetic_method LABELS core)
# The designers on real scans: ch2 (mricron-data) and the shared Philips head CT.
# With the 2D kind registered (tfd_tf2d_method), as the app and the CLI load it: buried designs.
tfd_add_test(test_designers_real SOURCES test_designers_real.cpp LIBRARIES tfd_genetic_method tfd_tf2d_method LABELS data)
if(TFD_BUILD_APP)
  tfd_add_test(test_gallery SOURCES test_gallery.cpp LIBRARIES tfd_genetic_widgets tfd_tf2d_method Qt6::Widgets LABELS gui data GUI)
endif()
