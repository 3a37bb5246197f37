# coverbal-bench: every benchmark of the project in one executable (docs/benchmarks.md says how to run it).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bm_*.cpp)
add_executable(coverbal-bench ${bench_sources})
# The benchmarks time module functions (headers in src/), offline rendering among them.
target_link_libraries(coverbal-bench PRIVATE coverbal_writers coverbal_internal benchmark::benchmark
  benchmark::benchmark_main)
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(coverbal-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(coverbal-bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(coverbal-bench PRIVATE COVERBAL_HAVE_KDL=1)
endif()
target_compile_definitions(coverbal-bench PRIVATE COVERBAL_SHARED_DIR="${COVERBAL_SHARED_DIR}"
  COVERBAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
