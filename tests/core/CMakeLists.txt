tfd_add_test(test_volume SOURCES test_volume.cpp LABELS core)
tfd_add_test(test_transferfunction SOURCES test_transferfunction.cpp LABELS core)
tfd_add_test(test_document SOURCES test_document.cpp LABELS core)
tfd_add_test(test_jobrunner SOURCES test_jobrunner.cpp LABELS core)
tfd_add_test(test_cpurenderer SOURCES test_cpurenderer.cpp LABELS core)
tfd_add_test(test_pluginmanager SOURCES test_pluginmanager.cpp LABELS core)
add_dependencies(test_pluginmanager tfd_test_good tfd_test_wrongiid tfd_test_oldapi tfd_test_throwing
                 tfd_test_missingsymbol tfd_test_badmeta tfd_test_notaplugin)
