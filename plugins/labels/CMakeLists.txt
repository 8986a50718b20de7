# Labels (issue 27): a label map beside the image (a .seg.nrrd, a TotalSegmentator or nnU-Net
# output, a painted classification), each label with its own colour, opacity and optional 1D TF,
# drawn by both renderers through the render contract's LabelMap form with a smooth surface.
# method/ holds the "label-map" TF kind; the panel, the plugin and the `label-tf` command beside it.
tfd_add_method(tfd_labels_method
  SOURCES method/LabelMapTransferFunction.cpp method/LabelMapTransferFunction.h)
if(TFD_BUILD_APP)
  add_library(tfd_labels_widgets STATIC LabelsPanel.cpp LabelsPanel.h)
  set_target_properties(tfd_labels_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tfd_labels_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(tfd_labels_widgets PUBLIC tfd_labels_method Qt6::Widgets PRIVATE tfd_warnings)
  tfd_add_plugin(tfd_labels
    METADATA labels.json
    SOURCES LabelsPlugin.cpp LabelsPlugin.h LabelTfCliCommand.cpp LabelTfCliCommand.h
    LIBRARIES tfd_labels_widgets)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
