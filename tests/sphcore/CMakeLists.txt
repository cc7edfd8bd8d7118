add_executable(sphcore_tests kernel_test.cpp eos_test.cpp shepard_test.cpp piston_solitary_test.cpp sps_test.cpp
               neighbour_visit_test.cpp exclusion_rule_test.cpp fluid_pair_test.cpp traversal_model_test.cpp
               mdbc_test.cpp wave_paddle_test.cpp floating_body_test.cpp beach_case_test.cpp
               damping_test.cpp)
target_link_libraries(sphcore_tests PRIVATE coast_sph coast_test_support GTest::gtest_main)
target_include_directories(sphcore_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # bench/traversal_model.h
add_dependencies(sphcore_tests traversal_model)  # its command line is tested too
gtest_discover_tests(sphcore_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${COAST_TEST_ENVIRONMENT} TIMEOUT 300)

# Whole runs of the CPU solver (minutes on two cores).
add_executable(sphcore_run_tests solver_case_test.cpp reference_run_test.cpp motion_test.cpp gauges_test.cpp
               floating_test.cpp)
target_compile_definitions(sphcore_run_tests PRIVATE COAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sphcore_run_tests gencase)  # the hard cases build their case with it
target_link_libraries(sphcore_run_tests PRIVATE coast_sph coast_test_support GTest::gtest_main)
gtest_discover_tests(sphcore_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${COAST_TEST_ENVIRONMENT} TIMEOUT 1200 LABELS long)

# CPU against GPU; reports itself skipped without a CUDA device. Built only with CUDA.
if(COAST_HAVE_CUDA)
  find_package(CUDAToolkit REQUIRED)
  add_executable(sphcore_gpu_tests gpu_agreement_test.cpp)
  target_link_libraries(sphcore_gpu_tests PRIVATE coast_sph coast_test_support GTest::gtest_main CUDA::cudart_static)
  gtest_discover_tests(sphcore_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${COAST_TEST_ENVIRONMENT} TIMEOUT 1200)
endif()

# sphcore's command line through the binary, on a tiny case (seconds).
add_executable(sphcore_cli_tests sphcore_cli_test.cpp)
target_link_libraries(sphcore_cli_tests PRIVATE coast_sph coast_test_support GTest::gtest_main)
target_include_directories(sphcore_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/sphcore/app)
add_dependencies(sphcore_cli_tests sphcore)
gtest_discover_tests(sphcore_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${COAST_TEST_ENVIRONMENT} TIMEOUT 300 LABELS cli)
