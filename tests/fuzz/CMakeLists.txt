# libFuzzer targets, one per reader (README.md). Built only with -DLOFT_FUZZ=ON and clang;
# tests/fuzz/run.sh configures and runs them.
set(loft_fuzz_targets eng rse thrust_csv drag_table sounding wind_csv loft ork weather flight_log)
set(fuzz_link_flight_log loft_flightlog)
foreach(name ${loft_fuzz_targets})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  # A target links what its reader needs: the flight-log reader is its own small domain.
  if(DEFINED fuzz_link_${name})
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_link_${name}})
  else()
    target_link_libraries(fuzz_${name} PRIVATE loft_core)
  endif()
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all)
foreach(name ${loft_fuzz_targets})
  add_dependencies(fuzz_all fuzz_${name})
endforeach()
