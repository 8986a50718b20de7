# The shell's suites: the main window, its views and dialogs, the CLI, and the bundled plugins
# working together in the window, driven by QTest events under Xvfb. Each designer's own widget
# suites live in its plugin folder.
tfd_add_test(test_mainwindow SOURCES test_mainwindow.cpp LIBRARIES tfdesigner_shell LABELS gui GUI)
tfd_add_test(test_translations SOURCES test_translations.cpp LIBRARIES tfdesigner_shell LABELS gui GUI
             ENVIRONMENT "LANG=pt_BR.UTF-8" "LC_ALL=pt_BR.UTF-8" "LANGUAGE=pt_BR")
add_dependencies(test_mainwindow tfd_manual tfd_history tfd_som tfd_boundary tfd_genetic tfd_tf2d tfd_visibility tfd_paint tfd_test_good tfd_test_throwing tfd_test_wrongiid)
add_dependencies(test_translations tfd_manual tfd_history)
tfd_add_test(test_sessions_window SOURCES test_sessions_window.cpp LIBRARIES tfdesigner_shell tfd_som_method tfd_boundary_method LABELS gui GUI)
add_dependencies(test_sessions_window tfd_manual tfd_history tfd_som)
tfd_add_test(test_cli SOURCES test_cli.cpp LIBRARIES tfd_synthetic_dicom LABELS app)
target_compile_definitions(test_cli PRIVATE TFD_CLI="$<TARGET_FILE:tfdesigner-cli>")
add_dependencies(test_cli tfdesigner-cli tfd_manual tfd_history tfd_boundary tfd_genetic tfd_som tfd_tf2d tfd_visibility tfd_paint)
tfd_add_test(test_vtk_oracle SOURCES test_vtk_oracle.cpp LABELS data)
tfd_add_test(test_export_paraview SOURCES test_export_paraview.cpp LABELS app data)
target_compile_definitions(test_export_paraview PRIVATE TFD_CLI="$<TARGET_FILE:tfdesigner-cli>")
add_dependencies(test_export_paraview tfdesigner-cli tfd_manual tfd_history tfd_boundary tfd_genetic tfd_som)
# pvbatch (serial, then two MPI ranks) creating its render windows on the Xvfb display while another
# ParaView or VTK process does the same aborted in vtkSMRenderViewProxy::CreateVTKObjects, or hung,
# under ctest -j2: the suites that start ParaView or VTK (pvbatch, pvpython, VTK's Python) take
# turns. The GL suites may still run beside them (that load is what the retries absorb); three
# runs of two minutes at most fit the longer timeout.
set_tests_properties(test_export_paraview PROPERTIES RESOURCE_LOCK paraview TIMEOUT 900)
set_tests_properties(test_vtk_oracle PROPERTIES RESOURCE_LOCK paraview)
tfd_add_test(test_import_window SOURCES test_import_window.cpp LIBRARIES tfdesigner_shell tfd_synthetic_dicom LABELS gui data GUI)
add_dependencies(test_import_window tfd_manual tfd_history)
tfd_add_test(test_mpr_panel SOURCES test_mpr_panel.cpp LIBRARIES tfdesigner_shell LABELS gui GUI)
tfd_add_test(test_renderer SOURCES test_renderer.cpp LIBRARIES tfd_glrender LABELS gui data GUI)
tfd_add_test(test_renderer_view SOURCES test_renderer_view.cpp LIBRARIES tfd_glrender LABELS gui data GUI)
tfd_add_test(test_level_of_detail SOURCES test_level_of_detail.cpp LIBRARIES tfd_glrender LABELS gui)
tfd_add_test(test_render_panel SOURCES test_render_panel.cpp LIBRARIES tfdesigner_shell LABELS gui GUI)
add_dependencies(test_render_panel tfd_manual tfd_history)
tfd_add_test(test_gallery_window SOURCES test_gallery_window.cpp LIBRARIES tfdesigner_shell LABELS gui data GUI)
add_dependencies(test_gallery_window tfd_manual tfd_history tfd_genetic tfd_boundary tfd_som)
tfd_add_test(test_paint_window SOURCES test_paint_window.cpp LIBRARIES tfdesigner_shell LABELS gui GUI)
add_dependencies(test_paint_window tfd_manual tfd_history tfd_paint tfd_tf2d tfd_labels)
tfd_add_test(test_labels_window SOURCES test_labels_window.cpp LIBRARIES tfdesigner_shell LABELS gui GUI)
add_dependencies(test_labels_window tfd_manual tfd_history tfd_labels)
