# Test layout mirrors the source tree:
#   tests/core/<domain>/test_*.cpp  links loft_<domain> (and the extras below), label "core"
#   tests/architecture/test_*.cpp   checks core/'s include layers,  label "core"
#   tests/cli/test_*.cpp            runs loft-cli,        label "cli"
#   tests/ui/**/test_*.cpp          links loft_ui,        label "ui" (offscreen)
#   tests/validation/test_*.cpp     flies ../shared,      label "validation"
# A file whose name ends in _slow.cpp also gets the label "slow".
# Every test is a QTest executable; tests read shared data from LOFT_SHARED_DIR.

function(loft_add_test source label link)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE ${link} Qt6::Test)
  loft_link_without_lto(${name})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_compile_definitions(${name} PRIVATE
    LOFT_SHARED_DIR="${LOFT_SHARED_DIR}"
    LOFT_RESOURCES_DIR="${LOFT_RESOURCES_DIR}"
    LOFT_CLI_PATH="$<TARGET_FILE:loft-cli>"
    LOFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set(labels ${label})
  if(name MATCHES "_slow$")
    list(APPEND labels slow)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}"
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# What a domain's tests need beyond the domain: reading their designs from .loft files (io),
# flying them (sim; ork's fly each configuration), and the samples CSV whose bytes show a Monte Carlo run independent of its
# thread count (report); calibration's read their designs (io).
set(test_extras_montecarlo loft_io loft_report)
set(test_extras_files loft_sim)
set(test_extras_calibration loft_io)
# The .ork import's configurations are checked by flying them, and carried through a .loft.
set(test_extras_ork loft_sim loft_io)

file(GLOB core_domains LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/core/*")
foreach(dir ${core_domains})
  if(IS_DIRECTORY "${dir}")
    get_filename_component(domain "${dir}" NAME)
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/test_*.cpp")
    foreach(src ${sources})
      loft_add_test("${src}" core "loft_${domain};${test_extras_${domain}}")
    endforeach()
  endif()
endforeach()

loft_add_test("${CMAKE_CURRENT_SOURCE_DIR}/architecture/test_include_layers.cpp" core loft_util)
target_sources(test_include_layers PRIVATE architecture/IncludeLayers.cpp)
target_compile_definitions(test_include_layers PRIVATE LOFT_DOMAIN_TABLE="${LOFT_DOMAIN_TABLE}")

file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp")
foreach(src ${cli_tests})
  loft_add_test("${src}" cli loft_core)
  get_filename_component(name "${src}" NAME_WE)
  add_dependencies(${name} loft-cli)
endforeach()

file(GLOB validation_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.cpp")
foreach(src ${validation_tests})
  loft_add_test("${src}" validation loft_core)
  # The measured flights are flown by running loft-cli on the committed designs.
  get_filename_component(name "${src}" NAME_WE)
  add_dependencies(${name} loft-cli)
endforeach()

if(TARGET loft_ui)
  # tests/ui/ mirrors ui/'s folders.
  file(GLOB_RECURSE ui_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp")
  foreach(src ${ui_tests})
    loft_add_test("${src}" ui loft_ui)
    # They measure event-loop stalls and cancel latency: keep other tests off the cores meanwhile.
    get_filename_component(name "${src}" NAME_WE)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()

# Cancellation latency is measured here too.
if(TEST test_monte_carlo)
  set_tests_properties(test_monte_carlo PROPERTIES RUN_SERIAL TRUE)
endif()

# Architecture check: no file under core/ includes a Qt header.
add_test(NAME core_has_no_qt
  COMMAND sh -c "! grep -rlE '#include *<(Q[A-Za-z]+|Qt[A-Za-z]*/)' '${CMAKE_SOURCE_DIR}/core'")
set_tests_properties(core_has_no_qt PROPERTIES LABELS core)
