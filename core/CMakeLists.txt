# core/ is split into one static library per domain folder, so that a domain and its tests
# build without the rest. Nothing here may link Qt (the CTest core_has_no_qt checks it).
#
# loft_add_domain(<folder> [DEPS <other domains or targets>...])
#   builds every *.cpp under core/<folder>/ into loft_<folder>.
#
# The DEPS below are the one statement of core's layers: a domain may include the headers of
# the domains it links, directly or through another, and of no other. They are written to
# <build>/core/domain-table.txt, which the CTest test_include_layers
# (tests/architecture) checks every #include "..." of core/ against.
set_property(GLOBAL PROPERTY LOFT_DOMAIN_TABLE "")
function(loft_add_domain folder)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(domains "")
  foreach(dep ${ARG_DEPS})
    if(dep MATCHES "^loft_(.+)$")
      list(APPEND domains "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  list(JOIN domains " " domains)
  set_property(GLOBAL APPEND_STRING PROPERTY LOFT_DOMAIN_TABLE "${folder}: ${domains}\n")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  set(target loft_${folder})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    if(LOFT_LTO_ACTIVE)  # see LOFT_LTO in the top-level CMakeLists.txt
      target_compile_options(${target} PRIVATE -flto=auto -ffat-lto-objects)
    endif()
    loft_optimize_with_profile(${target})  # see LOFT_PGO in the top-level CMakeLists.txt
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

loft_add_domain(util)
loft_add_domain(motor      DEPS loft_util pugixml::pugixml)
target_compile_definitions(loft_motor PRIVATE LOFT_RESOURCES_DIR="${LOFT_RESOURCES_DIR}")
loft_add_domain(atmosphere DEPS loft_util)
loft_add_domain(model      DEPS loft_util Eigen3::Eigen)
loft_add_domain(aero       DEPS loft_model)
find_package(PkgConfig REQUIRED)
# Weather model files (ERA5, GFS) are NetCDF, read with Debian's libnetcdf (pkg-config netcdf).
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
loft_add_domain(weather    DEPS loft_atmosphere PkgConfig::NETCDF)
# A design's weather file is one of the references resolveDesign reads.
loft_add_domain(sim        DEPS loft_aero loft_motor loft_atmosphere loft_weather Eigen3::Eigen)
# The .loft format: reading a design does not link the physics.
loft_add_domain(io         DEPS loft_model pugixml::pugixml)
loft_add_domain(montecarlo DEPS loft_sim Threads::Threads)
# Flight and Monte Carlo reports (XML, describing the design as the .loft does), the time series
# and the samples CSV.
loft_add_domain(report     DEPS loft_montecarlo loft_io pugixml::pugixml)
# OpenRocket import reads ZIP containers with libzip and gzip with zlib (both from Debian).
# pkg-config rather than libzip's CMake package: Debian's libzip-targets.cmake also demands the
# zipcmp/zipmerge tools, which libzip-dev does not install.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
loft_add_domain(ork        DEPS loft_model loft_motor pugixml::pugixml ZLIB::ZLIB PkgConfig::LIBZIP)
# Saving as .ork turns a weather file's profile into the wind and site air OpenRocket holds.
loft_add_domain(files      DEPS loft_ork loft_io loft_weather)
# Measured flights: altimeter and GPS logs (CSV) read into SI samples from liftoff.
loft_add_domain(flightlog  DEPS loft_util)
# A simulated flight beside a measured one, and the fit of a design's factors to a log.
loft_add_domain(calibration DEPS loft_flightlog loft_sim Eigen3::Eigen)

get_property(domain_table GLOBAL PROPERTY LOFT_DOMAIN_TABLE)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/domain-table.txt"
  "# core/ domains and the domains each links (core/CMakeLists.txt); written by CMake\n${domain_table}")
set(LOFT_DOMAIN_TABLE "${CMAKE_CURRENT_BINARY_DIR}/domain-table.txt" PARENT_SCOPE)

add_library(loft_core INTERFACE)
target_link_libraries(loft_core INTERFACE loft_files loft_ork loft_report loft_montecarlo loft_io loft_sim loft_weather loft_calibration)
# LOFT_VERSION: the project's version (top-level project()), the one home of that fact for
# loft-cli --version, loft --version and Help > About.
target_compile_definitions(loft_core INTERFACE
  LOFT_RESOURCES_DIR="${LOFT_RESOURCES_DIR}"
  LOFT_VERSION="${PROJECT_VERSION}")
