# sharksim-cli: the headless front end. Links core and render, never Qt widgets.
#
# Two programs from one main: sharksim-cli links only the core (it starts in milliseconds) and
# hands render and video to sharksim-cli-render, which links the render library, VTK and GDAL
# (their shared libraries alone take 0.3 s to load: docs/performance.md).
set(SHARKSIM_CLI_CORE_SOURCES main.cpp CommonOptions.cpp InfoCommand.cpp QcCommand.cpp
                              KinematicsCommand.cpp ModelCommand.cpp BatchCommand.cpp)

add_executable(sharksim-cli ${SHARKSIM_CLI_CORE_SOURCES} SceneForward.cpp)
target_link_libraries(sharksim-cli PRIVATE sharksim_core nlohmann_json::nlohmann_json CLI11::CLI11)
# Only what it calls: without this the linker keeps every library a dependency names.
target_link_options(sharksim-cli PRIVATE -Wl,--as-needed)

add_executable(sharksim-cli-render ${SHARKSIM_CLI_CORE_SOURCES} SceneCommands.cpp
                                   SceneArguments.cpp RenderCommand.cpp VideoCommand.cpp)
target_link_libraries(sharksim-cli-render PRIVATE sharksim_render nlohmann_json::nlohmann_json
                                                  CLI11::CLI11)
# sharksim-cli finds it beside itself (the build tree) or in libexec/sharksim (installed).
add_dependencies(sharksim-cli sharksim-cli-render)

install(TARGETS sharksim-cli RUNTIME DESTINATION bin)
install(TARGETS sharksim-cli-render RUNTIME DESTINATION libexec/sharksim)
