tfd_add_plugin(tfd_history
  METADATA history.json
  SOURCES HistoryPlugin.cpp HistoryPlugin.h HistoryTreeView.cpp HistoryTreeView.h)
