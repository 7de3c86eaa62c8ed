add_subdirectory(render)
add_subdirectory(launcher)
add_subdirectory(cli)
