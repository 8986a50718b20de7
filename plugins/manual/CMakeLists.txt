tfd_add_plugin(tfd_manual
  METADATA manual.json
  SOURCES ManualEditorPlugin.cpp ManualEditorPlugin.h TransferFunctionPlot.cpp TransferFunctionPlot.h)
