add_executable(tfdesigner-cli main.cpp ImportCommands.cpp ImportCommands.h CliOutput.h RenderCommand.cpp RenderCommand.h
  BenchRenderCommand.cpp BenchRenderCommand.h)
target_link_libraries(tfdesigner-cli PRIVATE tfd_glrender tfcore tfd_warnings)
install(TARGETS tfdesigner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
