# Fuzzing. The targets (fuzz_targets.cpp) run in every build over the seeds and the regressions
# (tests/fuzz/regressions/<target>/: every crash found becomes a file there). With
# -DSPLINEPOST_FUZZ=ON and clang (`cmake --preset fuzz`), libFuzzer executables are built too and
# CTest runs each a fixed number of times on a corpus seeded from tests/fuzz/seeds.
add_library(splinepost_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(splinepost_fuzz_targets PUBLIC splinepost_core PRIVATE splinepost_warnings)

add_executable(splinepost_fuzz_regressions regression_main.cpp)
target_link_libraries(splinepost_fuzz_regressions PRIVATE splinepost_fuzz_targets splinepost_warnings)

set(fuzz_seed_gcode ${CMAKE_CURRENT_SOURCE_DIR}/seeds/gcode ${PROJECT_SOURCE_DIR}/tests/cli
                    ${PROJECT_SOURCE_DIR}/resources/samples)
set(fuzz_seed_machine ${CMAKE_CURRENT_SOURCE_DIR}/seeds/machine)
set(fuzz_seed_path ${CMAKE_CURRENT_SOURCE_DIR}/seeds/path)
foreach(target gcode machine path)
  add_test(NAME fuzz_regressions_${target}
    COMMAND splinepost_fuzz_regressions ${target} ${fuzz_seed_${target}}
            ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set_tests_properties(fuzz_regressions_${target} PROPERTIES LABELS fuzz)
endforeach()

option(SPLINEPOST_FUZZ "Build the libFuzzer executables (needs clang)" OFF)
# Each fuzzer makes a fixed number of runs from a fixed seed (the G-code target, which also
# fits, writes every dialect and converts spline curves, costs several times the others per
# run; docs/development.md says how long each takes): the time is bounded, though the inputs
# reached can differ between checkouts (seed folders are read in directory order). For open-ended fuzzing run the executable by hand with
# -max_total_time.
set(SPLINEPOST_FUZZ_RUNS_gcode 150000 CACHE STRING "Runs of the G-code reader fuzzer under CTest")
set(SPLINEPOST_FUZZ_RUNS_machine 600000 CACHE STRING "Runs of the machine profile fuzzer under CTest")
set(SPLINEPOST_FUZZ_RUNS_path 600000 CACHE STRING "Runs of the path JSON fuzzer under CTest")
if(SPLINEPOST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPLINEPOST_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  foreach(target gcode machine path)
    if(target STREQUAL "gcode")
      set(fn gcodeReader)
    elseif(target STREQUAL "machine")
      set(fn machineProfile)
    else()
      set(fn pathJson)
    endif()
    add_executable(splinepost_fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(splinepost_fuzz_${target} PRIVATE SPLINEPOST_FUZZ_TARGET=${fn})
    target_link_libraries(splinepost_fuzz_${target} PRIVATE splinepost_fuzz_targets)
    target_link_options(splinepost_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${target})
    add_test(NAME fuzz_${target}_clean
      COMMAND ${CMAKE_COMMAND} -DDIR=${work}/corpus -P ${CMAKE_CURRENT_SOURCE_DIR}/clean_corpus.cmake)
    set_tests_properties(fuzz_${target}_clean PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_${target}_corpus)
    add_test(NAME fuzz_${target}
      COMMAND splinepost_fuzz_${target} -seed=1 -runs=${SPLINEPOST_FUZZ_RUNS_${target}} -timeout=10
              -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix=${work}/
              ${work}/corpus ${fuzz_seed_${target}} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 900 FIXTURES_REQUIRED fuzz_${target}_corpus)
  endforeach()
endif()
