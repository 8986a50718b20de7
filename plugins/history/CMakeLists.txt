# The history tree of saved TFs. method/: the tree's layout for the graph view.
tfd_add_method(tfd_history_method SOURCES method/HistoryLayout.cpp method/HistoryLayout.h)
if(TFD_BUILD_APP)
  tfd_add_plugin(tfd_history
    METADATA history.json
    SOURCES HistoryPlugin.cpp HistoryPlugin.h HistoryTreeView.cpp HistoryTreeView.h
    LIBRARIES tfd_history_method)
endif()
if(TFD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
