find_package(benchmark REQUIRED)
add_executable(splinepost_bench bench_read_fit.cpp)
target_link_libraries(splinepost_bench PRIVATE splinepost_core splinepost_testgen benchmark::benchmark
                      splinepost_warnings)

add_executable(splinepost_make_raster make_raster.cpp)
target_link_libraries(splinepost_make_raster PRIVATE splinepost_testgen splinepost_warnings)

add_executable(splinepost_bench_plan bench_plan.cpp)
target_link_libraries(splinepost_bench_plan PRIVATE splinepost_core splinepost_testgen benchmark::benchmark
                      splinepost_warnings)

add_executable(splinepost_bench_mesh bench_mesh.cpp)
target_link_libraries(splinepost_bench_mesh PRIVATE splinepost_core splinepost_testgen benchmark::benchmark
                      splinepost_warnings)

# The window on a large program (run under Xvfb; prints, asserts nothing).
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
add_executable(splinepost_bench_window bench_window.cpp)
target_link_libraries(splinepost_bench_window PRIVATE splinepost_ui Qt5::Test splinepost_warnings)
