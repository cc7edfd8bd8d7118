# gencase: case definition XML -> Case.xml + Case.bi4 (+ VTK).
add_library(coast_gencase STATIC
  src/lattice.cpp
  src/transform.cpp
  src/expression.cpp
  src/variable_commands.cpp
  src/def_reader.cpp
  src/constants_def.cpp
  src/case_definition.cpp
  src/shape_collector.cpp
  src/shape_bounds.cpp
  src/draw_box.cpp
  src/draw_sphere.cpp
  src/draw_cylinder.cpp
  src/free_particles.cpp
  src/thin_walls.cpp
  src/face_mask.cpp
  src/triangle_mesh.cpp
  src/ply_reader.cpp
  src/vtk_mesh_reader.cpp
  src/draw_mesh.cpp
  src/mesh_command_support.cpp
  src/draw_pyramid.cpp
  src/draw_extrude.cpp
  src/draw_line.cpp
  src/round_shape_mesh.cpp
  src/fill_box.cpp
  src/command_runner.cpp
  src/bound_types.cpp
  src/particle_set.cpp
  src/block_orientation.cpp
  src/density.cpp
  src/initials.cpp
  src/motion_def.cpp
  src/special_def.cpp
  src/floating_bodies.cpp
  src/material_properties.cpp
  src/case_xml_output.cpp
  src/case_bi4_output.cpp
  src/particle_vtk.cpp
  src/mk_cells.cpp
  src/schema_check.cpp
  src/normals_def.cpp
  src/bound_normals.cpp
  src/case_generator.cpp
  src/gencase_app.cpp
)
target_include_directories(coast_gencase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coast_gencase PUBLIC coast_common)
target_link_libraries(coast_gencase PRIVATE OpenMP::OpenMP_CXX)  # mesh columns in parallel

# Inside/outside tests of meshes (prisms, STL files) use CGAL (Debian's libcgal-dev, header-only).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(coast_gencase PRIVATE CGAL::CGAL)
  target_compile_definitions(coast_gencase PRIVATE COAST_GENCASE_HAVE_CGAL)
else()
  message(STATUS "gencase: CGAL not found; mesh shapes (drawprism, drawtriangles, drawfilestl) are disabled")
endif()

add_executable(gencase src/main.cpp)
target_link_libraries(gencase PRIVATE coast_gencase)

# Schema validation of definitions (-validate) uses libxml2 when it is available.
find_package(LibXml2 QUIET)
if(LibXml2_FOUND)
  target_link_libraries(coast_gencase PRIVATE LibXml2::LibXml2)
  target_compile_definitions(coast_gencase PRIVATE COAST_GENCASE_HAVE_LIBXML2)
endif()
set_source_files_properties(src/schema_check.cpp PROPERTIES
  COMPILE_DEFINITIONS "COAST_GENCASE_XSD=\"${PROJECT_SOURCE_DIR}/xml_schemas/gencase_def.xsd\"")
