add_executable(tfdesigner-cli main.cpp ImportCommands.cpp ImportCommands.h CliOutput.h RenderCommand.cpp RenderCommand.h)
target_link_libraries(tfdesigner-cli PRIVATE tfcore tfd_warnings)
install(TARGETS tfdesigner-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
