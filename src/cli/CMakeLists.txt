# sharksim-cli: the headless front end. Links core and render, never Qt widgets.
add_executable(sharksim-cli main.cpp CommonOptions.cpp InfoCommand.cpp QcCommand.cpp KinematicsCommand.cpp ModelCommand.cpp
  SceneArguments.cpp RenderCommand.cpp VideoCommand.cpp)
target_link_libraries(sharksim-cli PRIVATE sharksim_render nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS sharksim-cli RUNTIME DESTINATION bin)
