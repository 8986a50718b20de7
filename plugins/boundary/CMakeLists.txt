# Boundary emphasis (Kindlmann-Durkin). method/: the analysis (g, h, p(v), materials, boundaries)
# and the TFs generated from it. Shared, because the genetic gallery builds on it: one copy of
# the code, and one analysis type both designers find in the document's derived data.
tfd_add_method(tfd_boundary_method SHARED
  SOURCES method/BoundaryEmphasis.cpp method/BoundaryEmphasis.h method/BoundaryTfs.cpp)
tfd_optimise_always(method/BoundaryEmphasis.cpp)
if(TFD_BUILD_APP)
  tfd_add_plugin(tfd_boundary
    METADATA boundary.json
    SOURCES BoundaryPlugin.cpp BoundaryPlugin.h BoundaryPanel.cpp BoundaryPanel.h BoundaryCliCommand.cpp BoundaryCliCommand.h
    LIBRARIES tfd_boundary_method)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
