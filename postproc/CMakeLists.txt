# postproc: partvtk, measuretool, runup, isosurface, ..., tracerparts. Built by the postproc work.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOImage FiltersCore RenderingFreeType)
# (FiltersCore: vtkFlyingEdges3D and vtkContourFilter for isosurface; RenderingFreeType: text in the run-up plot)

# Shared by every post-processing tool: the data-folder reader, filters, interpolation and the writers.
add_library(coast_postproc STATIC
  lib/part_series.cpp
  lib/case_blocks.cpp
  lib/part_snapshot.cpp
  lib/part_prefetcher.cpp
  lib/tool_options.cpp
  lib/particle_filter.cpp
  lib/particle_fields.cpp
  lib/xml_vtk_writer.cpp
  lib/particle_csv_writer.cpp
  lib/output_set.cpp
  lib/progress.cpp
  lib/particle_energy.cpp
  lib/energy_csv_writer.cpp
  lib/partvtk_tool.cpp
  lib/sph_kernel.cpp
  lib/cell_grid.cpp
  lib/point_interpolator.cpp
  lib/point_bins.cpp
  lib/scatter_interpolator.cpp
  lib/parallel_tasks.cpp
  lib/measure_points.cpp
  lib/measure_vars.cpp
  lib/measure_csv_writer.cpp
  lib/percent_g.cpp
  lib/water_elevation.cpp
  lib/measuretool_tool.cpp
  lib/slope_plane.cpp
  lib/slope_particles.cpp
  lib/wet_front.cpp
  lib/raster_canvas.cpp
  lib/line_chart.cpp
  lib/runup_plot.cpp
  lib/held_maximum.cpp
  lib/runup_report.cpp
  lib/runup_tool.cpp
  lib/kernel_sum_grid.cpp
  lib/free_surface_mesh.cpp
  lib/surface_particle_vars.cpp
  lib/plane_slice.cpp
  lib/surface_slice.cpp
  lib/isosurface_tool.cpp
  lib/fluid_force.cpp
  lib/force_csv_writer.cpp
  lib/computeforces_tool.cpp
  lib/excluded_series.cpp
  lib/partout_csv_writer.cpp
  lib/partvtkout_tool.cpp
  lib/flow_boxes.cpp
  lib/zone_flow.cpp
  lib/flow_csv_writer.cpp
  lib/flowtool_tool.cpp
  lib/rigid_fit.cpp
  lib/body_motion.cpp
  lib/boundaryvtk_tool.cpp
  lib/tracer_selection.cpp
  lib/tracer_history.cpp
  lib/tracer_tails.cpp
  lib/tracer_vtk_writer.cpp
  lib/trajectory_csv_writer.cpp
  lib/tracerparts_tool.cpp
)
# The scatter's kernel loop is a vector loop only where sqrt needs no errno and the kernel's select may be
# evaluated on both sides; neither changes a result's bits. No fused multiply-add either, so that its x86-64-v3
# and baseline loops give the same bits.
set_source_files_properties(lib/scatter_interpolator.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
# The kernel formulas are the solver's (header-only sphcore/physics).
target_include_directories(coast_postproc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib ${PROJECT_SOURCE_DIR}/sphcore)
target_link_libraries(coast_postproc PUBLIC coast_common PRIVATE ${VTK_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX)

add_executable(partvtk partvtk/main.cpp)
target_link_libraries(partvtk PRIVATE coast_postproc)

add_executable(measuretool measuretool/main.cpp)
target_link_libraries(measuretool PRIVATE coast_postproc)

add_executable(runup runup/main.cpp)
target_link_libraries(runup PRIVATE coast_postproc)

add_executable(isosurface isosurface/main.cpp)
target_link_libraries(isosurface PRIVATE coast_postproc)

add_executable(computeforces computeforces/main.cpp)
target_link_libraries(computeforces PRIVATE coast_postproc)

add_executable(partvtkout partvtkout/main.cpp)
target_link_libraries(partvtkout PRIVATE coast_postproc)

add_executable(flowtool flowtool/main.cpp)
target_link_libraries(flowtool PRIVATE coast_postproc)

add_executable(boundaryvtk boundaryvtk/main.cpp)
target_link_libraries(boundaryvtk PRIVATE coast_postproc)

add_executable(tracerparts tracerparts/main.cpp)
target_link_libraries(tracerparts PRIVATE coast_postproc)
