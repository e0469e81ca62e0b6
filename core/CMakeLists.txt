# The engine: C++17 + Eigen (+ nlohmann-json, assimp). No Qt.
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
add_library(splinepost_core STATIC
  util/error.cpp
  util/file_io.cpp
  util/huge_pages.cpp
  util/json_text.cpp
  geometry/polynomial.cpp
  geometry/quadratic_bezier.cpp
  geometry/quadratic_bspline.cpp
  geometry/nurbs.cpp
  geometry/douglas_peucker.cpp
  gcode/line_parser.cpp
  gcode/control_flow.cpp
  gcode/code_table.cpp
  gcode/siemens_poly.cpp
  gcode/reader.cpp
  gcode/reader_codes.cpp
  gcode/reader_compensation.cpp
  gcode/reader_compensated_blocks.cpp
  gcode/reader_cycles.cpp
  gcode/reader_lines.cpp
  gcode/reader_motion.cpp
  gcode/reader_offsets.cpp
  gcode/reader_splines.cpp
  gcode/reader_subroutines.cpp
  gcode/tool_table.cpp
  fitting/fit_options.cpp
  fitting/curvature.cpp
  fitting/bspline_interpolation.cpp
  fitting/deviation.cpp
  fitting/feature_points.cpp
  fitting/span_chain.cpp
  fitting/arc_chain.cpp
  fitting/corner_blend.cpp
  fitting/breaking_points.cpp
  fitting/element_joiner.cpp
  fitting/fit_program.cpp
  fitting/fitter.cpp
  machine/machine_profile.cpp
  planning/vlc.cpp
  planning/integration_curve.cpp
  planning/path_piece.cpp
  planning/planner.cpp
  planning/switching_points.cpp
  planning/extremal_curves.cpp
  planning/passes.cpp
  planning/profile_arc.cpp
  planning/chain_lookahead.cpp
  interpolation/interpolator.cpp
  export/path_json.cpp
  export/setpoints_csv.cpp
  export/dialect.cpp
  export/fanuc.cpp
  export/linuxcnc.cpp
  export/g01.cpp
  export/grbl.cpp
  export/printer.cpp
  export/siemens.cpp
  export/gcode_writer.cpp
  export/fanuc_check.cpp
  mesh/mesh_import.cpp
  mesh/drop_cutter.cpp
  mesh/raster.cpp
  pipeline/pipeline.cpp
  pipeline/option_table.cpp
  pipeline/verify.cpp
  pipeline/inspection.cpp
  pipeline/render_output.cpp
  pipeline/representation.cpp
)
target_include_directories(splinepost_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(splinepost_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp Threads::Threads
  PRIVATE splinepost_warnings)
# The engine's own sources also keep clear of shadowed names (its headers are used by the GUI,
# which is built without it: Qt's own headers are not clean).
target_compile_options(splinepost_core PRIVATE -Wshadow)
target_compile_definitions(splinepost_core PUBLIC SPLINEPOST_VERSION="${PROJECT_VERSION}")
