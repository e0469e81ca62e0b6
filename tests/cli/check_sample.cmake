# Regenerates the bundled sample and compares it with the committed file.
execute_process(COMMAND ${GENERATOR} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generator failed: ${rc}")
endif()
file(READ ${OUT} got)
file(READ ${EXPECTED} want)
if(NOT got STREQUAL want)
  message(FATAL_ERROR "resources/samples/vase.ngc differs from the generator's output; "
                      "regenerate it with: build/bin/splinepost_make_sample resources/samples/vase.ngc")
endif()
