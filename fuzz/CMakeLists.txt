# libFuzzer targets (SDS_FUZZ=ON, clang): one per reader of user input (docs/FUZZING.md).
# tools/fuzz.sh seeds their corpora from the repository's inputs and runs them; the
# files in fuzz/regressions/TARGET/ (inputs that once crashed or hung) run as CTests.
set(SDS_FUZZ_TARGETS)
function(sds_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} sds_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(SDS_FUZZ_TARGETS ${SDS_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

sds_fuzz_target(fortran fortran_compile.cpp sds_fortran)
sds_fuzz_target(asm assembler.cpp sds_loader)
sds_fuzz_target(object object_reader.cpp sds_loader)
sds_fuzz_target(image image_reader.cpp sds_loader)
sds_fuzz_target(tape tape_reader.cpp sds_loader)
sds_fuzz_target(cbn cbn_reader.cpp sds_loader)
sds_fuzz_target(digitek digitek_reader.cpp sds_loader)
sds_fuzz_target(link linker.cpp sds_loader)
sds_fuzz_target(console console_script.cpp sds_machine)
sds_fuzz_target(operator operator_procedure.cpp sds_machine)
sds_fuzz_target(cpu cpu.cpp sds_machine)
# The deck reader alone (model/deck.cpp and the size-limited file reader it uses), not
# the model and its Cairo plots.
sds_fuzz_target(deck model_deck.cpp)
target_sources(fuzz_deck PRIVATE ${PROJECT_SOURCE_DIR}/model/deck.cpp ${PROJECT_SOURCE_DIR}/emulator/input_file.cpp)

add_custom_target(fuzz_all DEPENDS ${SDS_FUZZ_TARGETS})

enable_testing()
foreach(t ${SDS_FUZZ_TARGETS})
  string(REGEX REPLACE "^fuzz_" "" name ${t})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(IS_DIRECTORY ${dir})
    add_test(NAME fuzz_regressions_${name} COMMAND ${t} -timeout=10 -runs=0 ${dir})
  endif()
endforeach()
