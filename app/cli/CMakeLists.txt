# tfdesigner-cli: the built-in commands (import, render, movie, export-paraview, bench-render,
# plugins, tf) and a host
# that loads the plugins for their TF kinds and commands.
add_executable(tfdesigner-cli main.cpp CliHost.cpp CliHost.h ImportCommands.cpp ImportCommands.h CliOutput.h
  RenderCommand.cpp RenderCommand.h CutOptions.cpp CutOptions.h BenchRenderCommand.cpp BenchRenderCommand.h TfFiles.cpp TfFiles.h)
target_link_libraries(tfdesigner-cli PRIVATE tfd_glrender tfcore tfimport tfrender tfhost tfmovie tfd_warnings)
install(TARGETS tfdesigner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
