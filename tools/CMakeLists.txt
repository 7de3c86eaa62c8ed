add_subdirectory(render)
add_subdirectory(launcher)
add_subdirectory(console)
add_subdirectory(cli)
