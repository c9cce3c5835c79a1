find_package(benchmark REQUIRED)
add_executable(sharksim_bench bench_track_pipeline.cpp)
target_sources(sharksim_bench PRIVATE bench_time_curve.cpp bench_path.cpp bench_skinning.cpp bench_locomotion.cpp bench_shark_frame.cpp)
target_link_libraries(sharksim_bench PRIVATE sharksim_core benchmark::benchmark)
