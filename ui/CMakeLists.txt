# The Qt Widgets desktop application (the executable itself is in app/).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Charts Concurrent LinguistTools)

# Translations: compiled at build time and embedded; `cmake --build build --target splinepost_lupdate`
# refreshes the .ts files from the sources.
set(SPLINEPOST_TS ${PROJECT_SOURCE_DIR}/translations/splinepost_de.ts
                  ${PROJECT_SOURCE_DIR}/translations/splinepost_zh_CN.ts)
set_source_files_properties(${SPLINEPOST_TS} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR}/translations)
qt5_add_translation(SPLINEPOST_QM ${SPLINEPOST_TS})
set(qrc ${CMAKE_CURRENT_BINARY_DIR}/translations/splinepost_translations.qrc)
file(WRITE ${qrc}.in "<RCC><qresource prefix=\"/translations\">\n")
foreach(qm ${SPLINEPOST_QM})
  get_filename_component(name ${qm} NAME)
  file(APPEND ${qrc}.in "  <file>${name}</file>\n")
endforeach()
file(APPEND ${qrc}.in "</qresource></RCC>\n")
configure_file(${qrc}.in ${qrc} COPYONLY)
qt5_add_resources(SPLINEPOST_QM_RCC ${qrc})
set_source_files_properties(${SPLINEPOST_QM_RCC} PROPERTIES OBJECT_DEPENDS "${SPLINEPOST_QM}")
add_custom_target(splinepost_lupdate
  COMMAND Qt5::lupdate -no-obsolete -locations relative -I ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} -ts ${SPLINEPOST_TS}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating the .ts files from the sources")

add_library(splinepost_ui STATIC
  app_settings.cpp
  gui_main.cpp
  main_window.cpp
  models/pipeline_runner.cpp
  views/toolpath_view.cpp
  views/program_view.cpp
  panels/fitting_panel.cpp
  charts/decimate.cpp
  charts/plots_panel.cpp
  charts/overview_strip.cpp
  dialogs/machine_profile_dialog.cpp
  dialogs/export_dialog.cpp
  dialogs/input_errors_dialog.cpp
  ${SPLINEPOST_QM_RCC}
)
set_target_properties(splinepost_ui PROPERTIES AUTOMOC ON)
target_link_libraries(splinepost_ui
  PUBLIC splinepost_core Qt5::Widgets Qt5::Charts Qt5::Concurrent
  PRIVATE splinepost_warnings)
target_compile_definitions(splinepost_ui PRIVATE
  SPLINEPOST_SAMPLE_PATH="${PROJECT_SOURCE_DIR}/resources/samples/vase.ngc")
include(GNUInstallDirs)
install(FILES ${SPLINEPOST_QM} DESTINATION ${CMAKE_INSTALL_DATADIR}/splinepost/translations)
