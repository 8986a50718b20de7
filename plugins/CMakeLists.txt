add_subdirectory(manual)
add_subdirectory(history)
add_subdirectory(genetic)
add_subdirectory(boundary)
