# GUI suites: real widgets driven by QTest events under Xvfb (scripts/test runs ctest in xvfb-run).
set(gui_env "QT_QPA_PLATFORM=xcb" "LIBGL_ALWAYS_SOFTWARE=1")
tfd_add_test(test_mainwindow SOURCES test_mainwindow.cpp LIBRARIES tfdesigner_shell LABELS gui ENVIRONMENT ${gui_env})
tfd_add_test(test_translations SOURCES test_translations.cpp LIBRARIES tfdesigner_shell LABELS gui
             ENVIRONMENT ${gui_env} "LANG=pt_BR.UTF-8" "LC_ALL=pt_BR.UTF-8" "LANGUAGE=pt_BR")
add_dependencies(test_mainwindow tfd_manual tfd_history tfd_test_good tfd_test_throwing tfd_test_wrongiid)
add_dependencies(test_translations tfd_manual tfd_history)
tfd_add_test(test_manualeditor SOURCES test_manualeditor.cpp LIBRARIES tfd_manual_widgets Qt6::Widgets LABELS gui ENVIRONMENT ${gui_env})
tfd_add_test(test_sessions_window SOURCES test_sessions_window.cpp LIBRARIES tfdesigner_shell LABELS gui ENVIRONMENT ${gui_env})
add_dependencies(test_sessions_window tfd_manual tfd_history)
tfd_add_test(test_cli SOURCES test_cli.cpp LABELS app)
target_compile_definitions(test_cli PRIVATE TFD_CLI="$<TARGET_FILE:tfdesigner-cli>")
add_dependencies(test_cli tfdesigner-cli tfd_manual tfd_history)
tfd_add_test(test_gallery SOURCES test_gallery.cpp LIBRARIES tfd_genetic_widgets Qt6::Widgets LABELS gui ENVIRONMENT ${gui_env})
