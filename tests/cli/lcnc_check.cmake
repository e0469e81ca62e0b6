# LinuxCNC 2.9's own planner and motion controller as a real client (not only its interpreter):
# every corpus program with its feeds raised to F10000, cut to a prefix of about PREFIX_SECONDS
# of planned machine time, is exported as --format linuxcnc and run on LinuxCNC headless in real
# time (HARNESS: ../shared/tools/linuxcnc/lcnc_cycle_time.sh). Any LinuxCNC error fails the test.
# The original prefix is run too, under G64 P0.01 (its own G61/G64 words removed), and so is the
# --optimize time export where it differs; neither export may run longer than the original
# (check_not_slower); the cycle times are printed: docs/linuxcnc.md's table comes from this output.
# Exits with 77 (skipped) where the harness, LinuxCNC or the corpus is missing.
if(NOT EXISTS "${HARNESS}")
  message("no LinuxCNC harness at ${HARNESS}: skipped")
  cmake_language(EXIT 77)
endif()
find_program(LINUXCNC_BIN linuxcnc)
find_program(MILLTASK milltask PATHS /usr/bin /usr/lib/linuxcnc/bin)
if(NOT LINUXCNC_BIN OR NOT MILLTASK)
  message("LinuxCNC not installed (Debian package linuxcnc-uspace): skipped")
  cmake_language(EXIT 77)
endif()
file(GLOB programs ${TESTDATA}/gcode_*/*.ngc ${TESTDATA}/gcode_*/*.nc ${TESTDATA}/gcode_*/*.gcode)
if(NOT programs)
  message("no G-code corpus at ${TESTDATA}: skipped")
  cmake_language(EXIT 77)
endif()
# The harness prints one JSON object: cycle_time_s, servo_cycles, and error (absent or null
# when the program ran to its end). time is empty where there is no such object.
function(harness_result json timeVar errorVar)
  string(JSON t ERROR_VARIABLE noTime GET "${json}" cycle_time_s)
  string(JSON c ERROR_VARIABLE noCycles GET "${json}" servo_cycles)
  if(noTime OR noCycles)
    set(${timeVar} "" PARENT_SCOPE)
    set(${errorVar} "no result" PARENT_SCOPE)
    return()
  endif()
  set(${timeVar}_cycles "${c}" PARENT_SCOPE)
  string(JSON e ERROR_VARIABLE noError GET "${json}" error)
  if(noError)
    set(e "")
  endif()
  set(${timeVar} "${t}" PARENT_SCOPE)
  set(${errorVar} "${e}" PARENT_SCOPE)
endfunction()
if(NOT PREFIX_SECONDS)
  set(PREFIX_SECONDS 10)
endif()
set(limits 2000 2000 1000 200 200 200)
# An export may not run longer on LinuxCNC than the original prefix does: by at most SLACK_PERMILLE
# thousandths, the run-to-run variation of the original's time (up to 13 servo periods on 11.17
# s, 1.2 per mille, measured on LHchips4) with room for a loaded machine. The cat's G5.1 export
# was 524 per mille slower, the locket's 132, before the representation took LinuxCNC's least
# move times into account in blocks too.
set(SLACK_PERMILLE 3)
function(check_not_slower name what cycles originalCycles)
  math(EXPR allowed "${originalCycles} + (${originalCycles} * ${SLACK_PERMILLE} + 999) / 1000")
  if(cycles GREATER allowed)
    set(failed "${failed}${name}: ${what} runs ${cycles} servo periods on LinuxCNC, the original ${originalCycles} (at most ${allowed})\n" PARENT_SCOPE)
  endif()
endfunction()
file(MAKE_DIRECTORY ${WORK_DIR})
set(failed "")
set(table "")
foreach(p ${programs})
  get_filename_component(name ${p} NAME)
  # The program at F10000, without stops for the operator (the harness would wait at M0/M1)
  # and tool changes (the harness has no tool table).
  set(fast ${WORK_DIR}/${name}.f10000.ngc)
  # The harness starts LinuxCNC with the tool at X0 Y0 Z0, and LinuxCNC runs a program that moves
  # before it sets an axis (the locket feeds from an unset Y) from there; the export never
  # assumes that place (its moves from an unset axis are written as they are). Both are timed
  # from the place stated (--start-at-zero): the same motion as LinuxCNC makes of the original.
  execute_process(COMMAND ${PREPARE} ${p} ${fast} --feed 10000 --no-operator --start-at-zero RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(APPEND failed "${name}: cannot prepare it (exit ${rc})\n")
    continue()
  endif()
  # Its prefix of about PREFIX_SECONDS of planned time (lines in proportion).
  execute_process(COMMAND ${SPLINEPOST} --cli -q ${fast} --report ${WORK_DIR}/${name}.report.json
                          --acc 2000,2000,1000 --feed 10000
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    string(APPEND failed "${name}: splinepost exit ${rc} on the F10000 program\n")
    continue()
  endif()
  file(READ ${WORK_DIR}/${name}.report.json report)
  string(JSON planned GET "${report}" plan cycle_time_s)
  string(JSON total GET "${report}" input lines)
  set(keep ${total})
  if(planned GREATER ${PREFIX_SECONDS})
    string(REGEX REPLACE "[.].*" "" whole "${planned}") # math() takes integers only
    math(EXPR keep "${total} * ${PREFIX_SECONDS} / (${whole} + 1)" OUTPUT_FORMAT DECIMAL)
    if(keep LESS 50)
      set(keep 50)
    endif()
  endif()
  set(prefix ${WORK_DIR}/${name}.prefix.ngc)
  execute_process(COMMAND ${PREPARE} ${p} ${prefix} --feed 10000 --no-operator --start-at-zero --lines ${keep})
  # The original prefix: a program LinuxCNC refuses itself says nothing about our export.
  execute_process(COMMAND ${HARNESS} ${prefix} ${limits} 0.01 --strip-blend
                  RESULT_VARIABLE orc OUTPUT_VARIABLE ojson ERROR_QUIET TIMEOUT 300)
  harness_result("${ojson}" otime oerr)
  if(otime STREQUAL "" OR NOT oerr STREQUAL "")
    message("${name}: LinuxCNC refuses the original prefix too (${oerr}); not counted")
    continue()
  endif()
  set(out ${WORK_DIR}/${name}.linuxcnc.ngc)
  execute_process(COMMAND ${SPLINEPOST} --cli -q ${prefix} -o ${out} --format linuxcnc
                          --acc 2000,2000,1000 --feed 10000 --report ${out}.report.json
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0)
    string(APPEND failed "${name}: splinepost exit ${rc}\n")
    continue()
  endif()
  execute_process(COMMAND ${HARNESS} ${out} ${limits} default
                  RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err TIMEOUT 300)
  harness_result("${json}" etime error)
  if(etime STREQUAL "")
    string(APPEND failed "${name}: the harness gave no result (exit ${rc}): ${error} ${err}\n")
    continue()
  endif()
  file(READ ${out}.report.json ereport)
  string(JSON blocksIn GET "${ereport}" input motion_blocks)
  string(JSON blocksOut GET "${ereport}" output blocks)
  string(JSON eplanned GET "${ereport}" plan cycle_time_s)
  if(NOT error STREQUAL "")
    string(APPEND failed "${name}: LinuxCNC stopped the export: ${error}\n")
  else()
    check_not_slower(${name} "the export" ${etime_cycles} ${otime_cycles})
  endif()
  set(line "${name}: ${keep} of ${total} lines, ${blocksIn} -> ${blocksOut} blocks; LinuxCNC original (G64 P0.01) ${otime} s, export ${etime} s; planned ${eplanned} s")
  # --optimize time, which on LinuxCNC writes the polyline where its least move times would
  # hold the fit's G5.1 spans back: run where it writes something else.
  set(tout ${WORK_DIR}/${name}.time.linuxcnc.ngc)
  execute_process(COMMAND ${SPLINEPOST} --cli -q ${prefix} -o ${tout} --format linuxcnc --optimize time
                          --acc 2000,2000,1000 --feed 10000 --report ${tout}.report.json
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0)
    string(APPEND failed "${name}: splinepost exit ${rc} with --optimize time\n")
  else()
    file(READ ${out} blocksText)
    file(READ ${tout} timeText)
    if(NOT blocksText STREQUAL timeText)
      execute_process(COMMAND ${HARNESS} ${tout} ${limits} default
                      RESULT_VARIABLE rc OUTPUT_VARIABLE tjson ERROR_VARIABLE err TIMEOUT 300)
      harness_result("${tjson}" ttime terror)
      file(READ ${tout}.report.json treport)
      string(JSON tblocks GET "${treport}" output blocks)
      if(ttime STREQUAL "")
        string(APPEND failed "${name}: the harness gave no result on the --optimize time export (exit ${rc}): ${err}\n")
      elseif(NOT terror STREQUAL "")
        string(APPEND failed "${name}: LinuxCNC stopped the --optimize time export: ${terror}\n")
      else()
        check_not_slower(${name} "the --optimize time export" ${ttime_cycles} ${otime_cycles})
      endif()
      string(APPEND line "; --optimize time ${tblocks} blocks, ${ttime} s")
    endif()
  endif()
  string(APPEND table "${line}\n")
  message("${line}")
endforeach()
message("--- summary\n${table}")
if(failed)
  message(FATAL_ERROR "${failed}")
endif()
