# Desktop integration, the man page, install rules and the Debian package (CPack).
include(GNUInstallDirs)

set(app_id org.splinepost.SplinePost)
set(gen ${CMAKE_CURRENT_BINARY_DIR})

# Icons: the SVG, and PNGs rendered from it at build time.
find_program(RSVG_CONVERT rsvg-convert REQUIRED)
set(icon_pngs "")
foreach(size 48 64 128 256)
  set(png ${gen}/icons/${size}x${size}/splinepost.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/icons/${size}x${size}
    COMMAND ${RSVG_CONVERT} -w ${size} -h ${size} ${CMAKE_CURRENT_SOURCE_DIR}/splinepost.svg -o ${png}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/splinepost.svg VERBATIM)
  list(APPEND icon_pngs ${png})
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# The man page: its option list is written from the option table (core/pipeline/option_table.h).
add_executable(splinepost_make_manpage make_manpage.cpp)
target_link_libraries(splinepost_make_manpage PRIVATE splinepost_core splinepost_warnings)
add_custom_command(OUTPUT ${gen}/splinepost.1
  COMMAND splinepost_make_manpage ${CMAKE_CURRENT_SOURCE_DIR}/splinepost.1.in ${gen}/splinepost.1
  DEPENDS splinepost_make_manpage ${CMAKE_CURRENT_SOURCE_DIR}/splinepost.1.in VERBATIM)

# Compressed man page and changelog, as Debian wants them (gzip -9n: reproducible).
find_program(GZIP gzip REQUIRED)
add_custom_command(OUTPUT ${gen}/splinepost.1.gz
  COMMAND ${GZIP} -9n -c ${gen}/splinepost.1 > ${gen}/splinepost.1.gz
  DEPENDS ${gen}/splinepost.1)
add_custom_command(OUTPUT ${gen}/changelog.gz
  COMMAND ${GZIP} -9n -c ${CMAKE_CURRENT_SOURCE_DIR}/changelog > ${gen}/changelog.gz
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/changelog)
add_custom_target(splinepost_packaging_files ALL DEPENDS ${icon_pngs} ${gen}/splinepost.1.gz ${gen}/changelog.gz)

install(FILES splinepost.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${gen}/splinepost.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES copyright ${gen}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/splinepost)
install(FILES ${PROJECT_SOURCE_DIR}/resources/samples/vase.ngc DESTINATION ${CMAKE_INSTALL_DATADIR}/splinepost/samples)

# The Debian package: `cd build && cpack -G DEB`.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME splinepost)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The SplinePost developers")
set(CPACK_PACKAGE_CONTACT "The SplinePost developers <dev@splinepost.org>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The SplinePost developers <dev@splinepost.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "fit CNC G01 programs with quadratic B-splines, plan feedrates")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "SplinePost is a CAM post-processor for CNC milling. It fits the micro line
segments of G01 programs (or a raster toolpath made from a mesh) with
quadratic B-splines within a two-sided tolerance, plans the time-optimal
feedrate under per-axis acceleration bounds and interpolates it at the
machine's sampling period. It exports Fanuc G06.2 NURBS, LinuxCNC G5.1, G01,
a JSON path or a setpoint stream, in a Qt window or as a batch command.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://splinepost.org/")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES "/build/;/\\\\.git/")
include(CPack)
