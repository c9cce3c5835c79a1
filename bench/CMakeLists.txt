find_package(benchmark REQUIRED)
add_executable(sharksim_bench bench_track_pipeline.cpp)
target_sources(sharksim_bench PRIVATE bench_time_curve.cpp bench_path.cpp bench_skinning.cpp bench_locomotion.cpp bench_shark_frame.cpp bench_speed_filters.cpp bench_time_parse.cpp)
target_include_directories(sharksim_bench SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(sharksim_bench PRIVATE sharksim_core benchmark::benchmark)

# Frames of the playback scene (render library, needs an X display: run under xvfb-run).
if(TARGET sharksim_render)
  add_executable(sharksim_render_bench bench_render_frame.cpp)
  target_link_libraries(sharksim_render_bench PRIVATE sharksim_render benchmark::benchmark_main)
  target_compile_definitions(sharksim_render_bench PRIVATE SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # Hours of simulated playback: memory, clock drift, frame times (docs/performance.md, "Soak").
  add_executable(sharksim_soak soak_playback.cpp)
  target_include_directories(sharksim_soak SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(sharksim_soak PRIVATE sharksim_render)
endif()

# The desktop window loading and playing a large file (needs an X display and the app).
if(TARGET sharksim_app)
  find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle)
  add_executable(sharksim_app_bench bench_app_load.cpp)
  target_link_libraries(sharksim_app_bench PRIVATE sharksim_app)
  vtk_module_autoinit(TARGETS sharksim_app_bench MODULES ${VTK_LIBRARIES})
  # The window playing for half an hour, its memory sampled (docs/performance.md, "Soak").
  add_executable(sharksim_window_soak soak_window.cpp)
  target_link_libraries(sharksim_window_soak PRIVATE sharksim_app)
  vtk_module_autoinit(TARGETS sharksim_window_soak MODULES ${VTK_LIBRARIES})
endif()
