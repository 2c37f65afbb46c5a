# install_test.cmake — `cmake --install` into a fresh prefix, the prefix moved elsewhere,
# and the installed sds920 run from a third folder: `reproduce idp` types the memo's
# transcript from the installed data alone. Nothing is copied from the source tree.
# cmake -DBUILD=... -DSOURCE=... -DWORK=... -P install_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/elsewhere)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${log}")
endif()
file(RENAME ${WORK}/prefix ${WORK}/moved)  # nothing may point back to where it was installed
set(P ${WORK}/moved)
foreach(f bin/sds920 share/sds920/listings/main.f share/sds920/listings/procedures/idp-start.op
          share/sds920/listings/data/appendix-e.dat share/sds920/fortran/runtime/fp.s
          share/sds920/model/data/appendix-e.deck share/sds920/examples/demo.sim)
  if(NOT EXISTS ${P}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# No source-tree path compiled in (the old SDS_SOURCE_DIR / SDS_SHARED_DIR strings).
file(STRINGS ${P}/bin/sds920 paths REGEX "^(${SOURCE}|${SOURCE}/.*\\.(deck|sim)|.*/shared)$")
if(paths)
  message(FATAL_ERROR "paths compiled into the installed sds920: ${paths}")
endif()

set(clean ${CMAKE_COMMAND} -E env --unset=SDS920_DATA --unset=SDS920_SHARED)
execute_process(COMMAND ${clean} ${P}/bin/sds920 reproduce idp --quiet --out out
                WORKING_DIRECTORY ${WORK}/elsewhere RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed sds920 reproduce idp: status ${rc}\n${err}")
endif()
file(READ ${WORK}/elsewhere/out/typewriter.txt tty)
foreach(line "  725.16990" "2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102"
             "P/    0.000050    0.300    0.524   10472.3   60.000   14.120  150.000  0.000050"
             "P/    0.000100    0.300    1.047   10472.3   60.000   14.120  150.000  0.000050"
             "COMP OUTL    2.1188   97.9233   24.3533  150.0000" "ODP    3.1312   -0.1078  143.2962" " 1666 RPM")
  string(FIND "${tty}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "installed sds920 reproduce idp: missing \"${line}\" in\n${tty}")
  endif()
endforeach()

# It reads the installed copy: without the installed main.f it cannot build the program,
# and says where it looked.
file(RENAME ${P}/share/sds920/listings/main.f ${P}/share/sds920/listings/main.f.away)
execute_process(COMMAND ${clean} ${P}/bin/sds920 reproduce idp --quiet --out out2
                WORKING_DIRECTORY ${WORK}/elsewhere RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(RENAME ${P}/share/sds920/listings/main.f.away ${P}/share/sds920/listings/main.f)
string(FIND "${err}" "${P}/share/sds920/listings/main.f: cannot read" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "without its main.f the installed sds920 should say so (status ${rc}):\n${err}")
endif()

# ../shared is not installed: timing-probe says what is missing and how to give it.
execute_process(COMMAND ${clean} ${P}/bin/sds920 timing-probe
                WORKING_DIRECTORY ${WORK}/elsewhere RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
string(FIND "${err}" "sds-software/decks/fortran" at1)
string(FIND "${err}" "SDS920_SHARED" at2)
if(rc EQUAL 0 OR at1 EQUAL -1 OR at2 EQUAL -1)
  message(FATAL_ERROR "installed timing-probe without ../shared (status ${rc}):\n${err}")
endif()
# --data and SDS920_DATA point elsewhere: an empty folder is refused with the reason.
execute_process(COMMAND ${CMAKE_COMMAND} -E env SDS920_DATA=${WORK}/elsewhere ${P}/bin/sds920 reproduce idp --quiet
                WORKING_DIRECTORY ${WORK}/elsewhere RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
string(FIND "${err}" "no data in ${WORK}/elsewhere (SDS920_DATA)" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "SDS920_DATA=an empty folder (status ${rc}):\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "installed, moved, run from elsewhere: reproduce idp typed the memo's transcript")
