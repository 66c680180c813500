# All packaging settings live here (style guide habit 14): what is installed, then the CPack
# variables, then include(CPack). `cpack -G DEB` in the build folder writes
# loft_<version>_amd64.deb; packaging/check-deb.sh builds, validates, installs and removes it.
#
# Layout under the prefix (/usr in the package):
#   bin/loft, bin/loft-cli
#   share/loft/resources/{motors,examples}    found by the programs relative to their own folder
#                                             (bin/../share/loft/resources), never the source tree
#   share/applications/org.loft.Loft.desktop, share/metainfo/org.loft.Loft.metainfo.xml,
#   share/icons/hicolor/scalable/apps/org.loft.Loft.svg, share/mime/packages/org.loft.Loft.xml
#   share/man/man1/loft.1.gz, loft-cli.1.gz    from the programs' --help by help2man
#   share/doc/loft/copyright                  the GPL-3.0-or-later text (LICENSE)
include(GNUInstallDirs)

install(DIRECTORY "${CMAKE_SOURCE_DIR}/resources/" DESTINATION ${CMAKE_INSTALL_DATADIR}/loft/resources)
install(FILES "${CMAKE_SOURCE_DIR}/packaging/org.loft.Loft.desktop" DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file("${CMAKE_SOURCE_DIR}/packaging/org.loft.Loft.metainfo.xml.in"
               "${CMAKE_BINARY_DIR}/packaging/org.loft.Loft.metainfo.xml" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/packaging/org.loft.Loft.metainfo.xml" DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES "${CMAKE_SOURCE_DIR}/packaging/org.loft.Loft.svg"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES "${CMAKE_SOURCE_DIR}/packaging/org.loft.Loft.mime.xml"
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME org.loft.Loft.xml)
install(FILES "${CMAKE_SOURCE_DIR}/LICENSE" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/loft RENAME copyright)

# Man pages, generated from each program's --help (help2man comes from packaging/deps.sh).
find_program(LOFT_HELP2MAN help2man)
if(LOFT_HELP2MAN)
  set(man_programs loft-cli)
  if(TARGET loft)
    list(APPEND man_programs loft)
  endif()
  set(man_pages "")
  foreach(program ${man_programs})
    set(page "${CMAKE_BINARY_DIR}/man/${program}.1.gz")
    add_custom_command(OUTPUT "${page}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_BINARY_DIR}/man"
      COMMAND "${CMAKE_SOURCE_DIR}/packaging/make-manpage.sh" "$<TARGET_FILE:${program}>" "${page}"
      DEPENDS ${program} "${CMAKE_SOURCE_DIR}/packaging/make-manpage.sh"
              "${CMAKE_SOURCE_DIR}/packaging/man/${program}.h2m"
      COMMENT "Man page ${program}(1)")
    list(APPEND man_pages "${page}")
  endforeach()
  add_custom_target(manpages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: the man pages are not built (packaging/deps.sh installs it)")
endif()

set(CPACK_PACKAGE_NAME "loft")
set(CPACK_PACKAGE_VENDOR "Loft developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
# The Maintainer field: the project has no public address yet, so none is invented.
set(CPACK_PACKAGE_CONTACT "Loft developers")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "${PROJECT_DESCRIPTION}
 Loft builds a rocket from a tree of parts, shows its stability margin as it is
 edited, imports motor thrust curves and simulates the flight in six degrees of
 freedom, with Monte Carlo landing dispersion. It opens OpenRocket designs. The
 package holds the desktop program (loft), the command-line program (loft-cli),
 the bundled motor library and example designs.")

include(CPack)
