# The Debian package: built with CPack from the build tree, then checked by lintian (no errors),
# and its contents listed against what `cmake --install` must put in place.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CPACK} -G DEB -B ${WORK_DIR} --config ${BUILD_DIR}/CPackConfig.cmake
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack failed:\n${out}${err}")
endif()
file(GLOB debs ${WORK_DIR}/*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one .deb in ${WORK_DIR}, found ${n}")
endif()
execute_process(COMMAND ${LINTIAN} --fail-on error ${debs} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "lintian:\n${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lintian reports errors:\n${out}${err}")
endif()
execute_process(COMMAND dpkg-deb -c ${debs} OUTPUT_VARIABLE listing)
foreach(f ./usr/bin/splinepost
          ./usr/share/applications/org.splinepost.SplinePost.desktop
          ./usr/share/metainfo/org.splinepost.SplinePost.metainfo.xml
          ./usr/share/icons/hicolor/scalable/apps/splinepost.svg
          ./usr/share/icons/hicolor/48x48/apps/splinepost.png
          ./usr/share/icons/hicolor/256x256/apps/splinepost.png
          ./usr/share/man/man1/splinepost.1.gz
          ./usr/share/splinepost/translations/splinepost_de.qm
          ./usr/share/splinepost/translations/splinepost_zh_CN.qm
          ./usr/share/splinepost/samples/vase.ngc
          ./usr/share/doc/splinepost/copyright)
  string(FIND "${listing}" "${f}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${f} is not in the package:\n${listing}")
  endif()
endforeach()
execute_process(COMMAND dpkg-deb -f ${debs} Depends OUTPUT_VARIABLE depends)
message(STATUS "Depends: ${depends}")
if(NOT depends MATCHES "libqt5widgets5" OR NOT depends MATCHES "libassimp")
  message(FATAL_ERROR "shlibdeps did not fill Depends: ${depends}")
endif()
