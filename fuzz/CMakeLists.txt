# libFuzzer harnesses of the readers (GIRDLE_BUILD_FUZZ, clang only; scripts/fuzz.sh).
# The library is compiled with -fsanitize=fuzzer-no-link,address,undefined by the script.
set(girdle_fuzz_readers model_yaml osim storage angles markers_trc markers_csv measured_load study setup emg)
set(index 1)
foreach(reader ${girdle_fuzz_readers})
  add_executable(fuzz_${reader} fuzz_readers.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE GIRDLE_FUZZ_READER=${index})
  target_link_libraries(fuzz_${reader} PRIVATE girdle_lib)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
  math(EXPR index "${index} + 1")
endforeach()
