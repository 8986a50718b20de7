add_subdirectory(manual)
add_subdirectory(history)
