# loft: the desktop app. A thin main over loft_ui (all behaviour lives in the library, where the
# UI tests reach it).
add_executable(loft main.cpp)
target_link_libraries(loft PRIVATE loft_ui)
target_compile_options(loft PRIVATE -Wall -Wextra)
loft_optimize_at_link(loft)
install(TARGETS loft RUNTIME DESTINATION bin)
