# sphcore: the SPH solver. Physics in physics/ (header-only, host and device), the CPU backend in solver/.
add_library(coast_sph STATIC
  solver/sim_config.cpp
  solver/cell_list.cpp
  solver/force_evaluator.cpp
  solver/case_loader.cpp
  solver/run_log.cpp
  solver/part_writer.cpp
  solver/run_summary_csv.cpp
  solver/run_parts_csv.cpp
  solver/simulation.cpp
  solver/cpu_backend.cpp
  solver/boundary_motion.cpp
  solver/wave_paddle_csv.cpp
  solver/awas_paddle.cpp
  solver/gauges.cpp
  solver/damping_zones.cpp
  solver/floating_bodies.cpp
  solver/floating_output.cpp
  solver/initialize_normals.cpp
  analysis/flow_metrics.cpp
  app/sphcore_options.cpp
)
target_include_directories(coast_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coast_sph PUBLIC coast_common OpenMP::OpenMP_CXX)
target_compile_options(coast_sph PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-O3>)

if(COAST_HAVE_CUDA)
  # The CUDA backend: the same physics headers, launched as kernels. CUB (sort, scans) ships with CUDA.
  add_library(coast_sph_cuda STATIC cuda/gpu_backend.cu)
  target_include_directories(coast_sph_cuda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(coast_sph_cuda PUBLIC coast_common)
  target_compile_options(coast_sph_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math --expt-relaxed-constexpr -lineinfo>)
  set_target_properties(coast_sph_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(coast_sph PUBLIC coast_sph_cuda)
else()
  target_sources(coast_sph PRIVATE solver/gpu_backend_stub.cpp)
endif()

add_executable(sphcore app/sphcore_main.cpp app/omp_wait_policy.cpp)
target_link_libraries(sphcore PRIVATE coast_sph)
