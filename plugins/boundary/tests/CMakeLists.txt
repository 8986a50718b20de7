tfd_add_test(test_boundary SOURCES test_boundary.cpp LIBRARIES tfd_boundary_method LABELS core)
