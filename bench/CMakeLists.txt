add_executable(dambreak_box dambreak_box.cpp)
target_link_libraries(dambreak_box PRIVATE coast_test_support)

# The GPU force pass's traversal replayed on a case's particles (lane work, warp instructions): see the file.
add_executable(traversal_model traversal_model.cpp)
target_link_libraries(traversal_model PRIVATE coast_sph)
