# loft-cli: every cmd_*.cpp registers one subcommand (see CommandRegistry.h).
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(loft-cli ${cli_sources})
target_link_libraries(loft-cli PRIVATE loft_core)
target_compile_options(loft-cli PRIVATE -Wall -Wextra)
loft_optimize_at_link(loft-cli)
loft_optimize_with_profile(loft-cli)
install(TARGETS loft-cli RUNTIME DESTINATION bin)
