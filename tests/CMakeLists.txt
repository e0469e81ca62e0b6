find_package(GTest REQUIRED)
include(GoogleTest)

add_library(splinepost_testgen STATIC tools/program_generator.cpp tools/control_flow_generator.cpp tools/offset_generator.cpp tools/subprogram_generator.cpp
            tools/compensation_generator.cpp tools/mesh_generator.cpp)
target_include_directories(splinepost_testgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(splinepost_testgen PUBLIC Eigen3::Eigen)
target_link_libraries(splinepost_testgen PRIVATE splinepost_warnings)

# The tests' own reference implementations: the numerical planner the closed-form one is
# checked against (reachability analysis).
add_library(splinepost_oracle STATIC support/reachability.cpp)
target_include_directories(splinepost_oracle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(splinepost_oracle PUBLIC splinepost_core)
target_link_libraries(splinepost_oracle PRIVATE splinepost_warnings)

add_executable(splinepost_json_compare tools/json_compare.cpp)
target_link_libraries(splinepost_json_compare PRIVATE nlohmann_json::nlohmann_json splinepost_warnings)

add_executable(splinepost_make_sample tools/make_sample.cpp)

add_executable(splinepost_prepare_program tools/prepare_program.cpp)
target_link_libraries(splinepost_prepare_program PRIVATE splinepost_warnings)
target_link_libraries(splinepost_make_sample PRIVATE splinepost_testgen splinepost_warnings)

add_executable(splinepost_core_tests
  core/test_main.cpp
  core/util/test_error.cpp
  core/util/test_expected.cpp
  core/util/test_file_io.cpp
  core/util/test_huge_pages.cpp
  core/util/test_number_text.cpp
  core/util/test_parallel.cpp
  core/util/test_json_text.cpp
  core/geometry/test_polynomial.cpp
  core/geometry/test_quadratic_bezier.cpp
  core/geometry/test_quadratic_bspline.cpp
  core/geometry/test_douglas_peucker.cpp
  core/geometry/test_nurbs.cpp
  core/gcode/test_reader.cpp
  core/gcode/test_control_flow.cpp
  core/gcode/test_line_parser.cpp
  core/gcode/test_code_table.cpp
  core/gcode/test_siemens_poly.cpp
  core/gcode/test_compensation.cpp
  core/gcode/test_tool_table.cpp
  core/fitting/test_curvature.cpp
  core/fitting/test_feature_points.cpp
  core/fitting/test_bspline_interpolation.cpp
  core/fitting/test_deviation.cpp
  core/fitting/test_span_chain.cpp
  core/fitting/test_arc_chain.cpp
  core/fitting/test_corner_blend.cpp
  core/fitting/test_breaking_points.cpp
  core/fitting/test_element_joiner.cpp
  core/fitting/test_fitter.cpp
  core/fitting/test_fit_program.cpp
  core/fitting/test_fit_options.cpp
  core/machine/test_machine_profile.cpp
  core/planning/test_reachability.cpp
  core/planning/test_vlc.cpp
  core/planning/test_integration_curve.cpp
  core/planning/test_first_change.cpp
  core/planning/test_switching_points.cpp
  core/planning/test_extremal_curves.cpp
  core/planning/test_path_piece.cpp
  core/planning/test_profile_arc.cpp
  core/planning/test_passes.cpp
  core/planning/test_chain_lookahead.cpp
  core/planning/test_planner.cpp
  core/interpolation/test_interpolator.cpp
  core/export/test_gcode_writer.cpp
  core/export/test_unknown_start.cpp
  core/export/test_fanuc_check.cpp
  core/export/test_dialect.cpp
  core/export/test_fanuc.cpp
  core/export/test_g01.cpp
  core/export/test_grbl.cpp
  core/export/test_linuxcnc.cpp
  core/export/test_printer.cpp
  core/export/test_siemens.cpp
  core/export/test_setpoints_csv.cpp
  core/export/test_path_json.cpp
  core/mesh/test_drop_cutter.cpp
  core/mesh/test_mesh_import.cpp
  core/mesh/test_raster.cpp
  core/mesh/test_mesh.cpp
  core/pipeline/test_option_table.cpp
  core/pipeline/test_inspection.cpp
  core/pipeline/test_pipeline.cpp
  core/pipeline/test_representation.cpp
  core/pipeline/test_render_output.cpp
  core/pipeline/test_verify.cpp
  core/test_corpus.cpp
)
target_link_libraries(splinepost_core_tests PRIVATE splinepost_core splinepost_testgen splinepost_oracle GTest::gtest
                      splinepost_warnings)
# Real programs written by others live beside the project; tests skip with a message without them.
target_compile_definitions(splinepost_core_tests PRIVATE
  SPLINEPOST_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/../shared/testdata"
  SPLINEPOST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(splinepost_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core TIMEOUT 600)

# The reader against LinuxCNC's interpreter, program by program. rs274 keeps its tool table in a
# file every rs274 process maps (LinuxCNC 2.9's tooldata mmap), so two at once spoil each other's
# tools ("tool 2 not found", bus errors): every test that runs rs274 holds the lock `rs274`.
add_executable(splinepost_conformance_tests core/test_main.cpp core/gcode/test_conformance.cpp)
target_link_libraries(splinepost_conformance_tests PRIVATE splinepost_core splinepost_testgen GTest::gtest
                      splinepost_warnings)
target_compile_definitions(splinepost_conformance_tests PRIVATE
  SPLINEPOST_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/../shared/testdata")
gtest_discover_tests(splinepost_conformance_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS core TIMEOUT 600 RESOURCE_LOCK rs274)

# The bundled sample is generated: regenerating it must give the committed file.
add_test(NAME sample_is_generated
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:splinepost_make_sample>
          -DEXPECTED=${PROJECT_SOURCE_DIR}/resources/samples/vase.ngc
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/vase.regenerated.ngc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_sample.cmake)
set_tests_properties(sample_is_generated PROPERTIES LABELS cli)

# The man page's option list and --help name the same options.
add_test(NAME man_page_lists_the_help_options
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DMAN_PAGE=${PROJECT_BINARY_DIR}/packaging/splinepost.1
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_options_check.cmake)
set_tests_properties(man_page_lists_the_help_options PROPERTIES LABELS cli)

# The CLI's heap on huge pages: the user's tunable reported, the same export either way.
add_test(NAME cli_heap_on_huge_pages
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DINPUT=${PROJECT_SOURCE_DIR}/resources/samples/vase.ngc
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/heap_check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/heap_check.cmake)
set_tests_properties(cli_heap_on_huge_pages PROPERTIES LABELS cli)

# CLI golden tests: tests/cli/<case>/{args, input..., expected_exit, expected_stdout?,
# expected_stderr?, expected_output?}.
file(GLOB cli_cases LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cli/*)
foreach(case_dir ${cli_cases})
  if(IS_DIRECTORY ${case_dir} AND EXISTS ${case_dir}/args)
    get_filename_component(case ${case_dir} NAME)
    add_test(NAME cli_${case}
      COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost> -DCASE_DIR=${case_dir}
              -DJSON_COMPARE=$<TARGET_FILE:splinepost_json_compare>
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${case}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.cmake)
    set_tests_properties(cli_${case} PROPERTIES LABELS cli)
  endif()
endforeach()

# LinuxCNC's rs274 reads our linuxcnc exports of the corpus (skipped without rs274 or corpus).
add_test(NAME rs274_reads_linuxcnc_exports
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DTESTDATA=${PROJECT_SOURCE_DIR}/../shared/testdata
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/rs274
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/rs274_check.cmake)
set_tests_properties(rs274_reads_linuxcnc_exports PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 900
                     RESOURCE_LOCK rs274)

# Programs that start where the tool's position is not known: the exports move as they do until
# every axis is set (rs274's canon moves and --verify; skipped without rs274).
add_test(NAME rs274_unknown_start_moves_as_written
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DCASES=${CMAKE_CURRENT_SOURCE_DIR}/cli/unknown_start
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/unknown_start
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/unknown_start_check.cmake)
set_tests_properties(rs274_unknown_start_moves_as_written PROPERTIES LABELS cli SKIP_RETURN_CODE 77
                     RESOURCE_LOCK rs274)

# What the CLI writes and never overwrites: collisions, FIFOs, devices, symlinks, modes,
# read-only files, standard output, and runs ended by signals (a scratch folder of copies).
add_test(NAME cli_outputs_never_overwrite
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs_check.sh $<TARGET_FILE:splinepost>
          ${PROJECT_SOURCE_DIR}/resources/samples/vase.ngc ${CMAKE_CURRENT_BINARY_DIR}/outputs_check)
set_tests_properties(cli_outputs_never_overwrite PROPERTIES LABELS cli TIMEOUT 300)

# The dialects no controller in the tests runs read back within the tolerance on the corpus and
# the prints (printer_* folders, too large for the sanitizer build's budget; the output does not
# change there).
if(_asan_at EQUAL -1)
  add_test(NAME formats_read_back_on_the_corpus
    COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
            -DTESTDATA=${PROJECT_SOURCE_DIR}/../shared/testdata
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/formats
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/formats_check.cmake)
  set_tests_properties(formats_read_back_on_the_corpus PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# LinuxCNC's own planner and motion controller run our linuxcnc exports of the corpus at F10000
# (../shared/tools/linuxcnc, in real time, one at a time; skipped without LinuxCNC or corpus).
# Not in the sanitizer build: it tests the output, which does not change there.
add_test(NAME lcnc_runs_linuxcnc_exports
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DPREPARE=$<TARGET_FILE:splinepost_prepare_program>
          -DTESTDATA=${PROJECT_SOURCE_DIR}/../shared/testdata
          -DHARNESS=${PROJECT_SOURCE_DIR}/../shared/tools/linuxcnc/lcnc_cycle_time.sh
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/lcnc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lcnc_check.cmake)
set_tests_properties(lcnc_runs_linuxcnc_exports PROPERTIES LABELS lcnc SKIP_RETURN_CODE 77 TIMEOUT 900
  RUN_SERIAL TRUE)

# The same controller on a program cut with cutter radius compensation, as written and as
# exported with the harness's tool table (the compensated path, without G41/G42).
add_test(NAME lcnc_runs_compensated_export
  COMMAND ${CMAKE_COMMAND} -DSPLINEPOST=$<TARGET_FILE:splinepost>
          -DHARNESS=${PROJECT_SOURCE_DIR}/../shared/tools/linuxcnc/lcnc_cycle_time.sh
          -DCASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cli/compensation
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/lcnc_compensation
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/lcnc_compensation_check.cmake)
set_tests_properties(lcnc_runs_compensated_export PROPERTIES LABELS lcnc SKIP_RETURN_CODE 77 TIMEOUT 300
  RUN_SERIAL TRUE)

if(SPLINEPOST_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The desktop application (Qt Test, labelled gui): under Xvfb, since the 3D view needs OpenGL.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test LinguistTools)
add_executable(splinepost_gui_tests ui/test_gui.cpp)
set_target_properties(splinepost_gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(splinepost_gui_tests PRIVATE splinepost_ui splinepost_testgen Qt5::Test splinepost_warnings)
target_compile_definitions(splinepost_gui_tests PRIVATE SPLINEPOST_EXECUTABLE="$<TARGET_FILE:splinepost>")
add_dependencies(splinepost_gui_tests splinepost)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # xvfb-run -a looks for a free display from its start number up, then starts Xvfb: two runs
  # starting together (two build trees testing at once) can pick the same one and one fails.
  # Each build tree starts its search at its own number.
  string(MD5 _build_hash "${CMAKE_BINARY_DIR}")
  string(SUBSTRING "${_build_hash}" 0 3 _build_hash)
  math(EXPR _xvfb_start "100 + 0x${_build_hash} % 800" OUTPUT_FORMAT DECIMAL)
  add_test(NAME gui_tests COMMAND ${XVFB_RUN} -a -n ${_xvfb_start} -s "-screen 0 1600x1000x24"
           $<TARGET_FILE:splinepost_gui_tests>)
else()
  add_test(NAME gui_tests COMMAND ${CMAKE_COMMAND} -E echo "xvfb-run not found: GUI tests skipped")
  set_tests_properties(gui_tests PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
# In the sanitizer build, leak detection is off for the GUI: Mesa's OpenGL driver is unloaded
# before LeakSanitizer looks, so its allocations show as "<unknown module>" and cannot be
# suppressed by name. Address and undefined-behaviour checks stay on.
set_tests_properties(gui_tests PROPERTIES LABELS gui TIMEOUT 900
  ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/gui_config;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/gui_runtime;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
add_test(NAME translations_complete
  COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt5::lupdate> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations_check -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/translations_check.cmake)
set_tests_properties(translations_complete PROPERTIES LABELS gui)

# Packaging: the desktop file, the AppStream metainfo and the Debian package (lintian).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
find_program(LINTIAN lintian)
if(DESKTOP_FILE_VALIDATE)
  add_test(NAME desktop_file_valid
    COMMAND ${DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/packaging/org.splinepost.SplinePost.desktop)
  set_tests_properties(desktop_file_valid PROPERTIES LABELS packaging)
endif()
if(APPSTREAMCLI)
  add_test(NAME appstream_valid
    COMMAND ${APPSTREAMCLI} validate --no-net ${PROJECT_SOURCE_DIR}/packaging/org.splinepost.SplinePost.metainfo.xml)
  set_tests_properties(appstream_valid PROPERTIES LABELS packaging)
endif()
if(LINTIAN)
  add_test(NAME debian_package_lintian
    COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DLINTIAN=${LINTIAN} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/package_check.cmake)
  set_tests_properties(debian_package_lintian PROPERTIES LABELS packaging TIMEOUT 900 RUN_SERIAL TRUE)
endif()

add_subdirectory(fuzz)
