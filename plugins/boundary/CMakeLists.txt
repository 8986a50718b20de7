tfd_add_plugin(tfd_boundary
  METADATA boundary.json
  SOURCES BoundaryPlugin.cpp BoundaryPlugin.h BoundaryPanel.cpp BoundaryPanel.h)
