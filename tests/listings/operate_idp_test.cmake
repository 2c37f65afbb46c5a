# operate_idp_test.cmake — `sds920 operate --memo listings/procedures/idp-start.op` types,
# byte for byte, the transcript of `sds920 reproduce idp` (both play the same procedure).
# cmake -DSDS920=... -DSOURCE=... -DWORK=... -P operate_idp_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${SDS920} operate --memo --transcript ${WORK}/operate.txt
                        ${SOURCE}/listings/procedures/idp-start.op
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sds920 operate ended with status ${rc}:\n${log}")
endif()
execute_process(COMMAND ${SDS920} reproduce idp --quiet --out ${WORK}/reproduce
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sds920 reproduce idp ended with status ${rc}:\n${log}")
endif()
file(READ ${WORK}/operate.txt operate)
file(READ ${WORK}/reproduce/typewriter.txt reproduce)
if(NOT operate STREQUAL reproduce)
  message(FATAL_ERROR "the transcripts differ:\n--- operate\n${operate}\n--- reproduce idp\n${reproduce}")
endif()
foreach(line "  725.16990" "2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102"
             "COMP OUTL    2.1188   97.9233   24.3533  150.0000" " 1666 RPM")
  string(FIND "${operate}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the transcript: ${line}")
  endif()
endforeach()
string(LENGTH "${operate}" n)
message(STATUS "operate and reproduce idp: the same ${n} characters")
