# Install rules and the Debian package (docs/install.md). Included last by the top-level CMakeLists.txt.
#   cmake --install build --prefix /opt/starcal     (or DESTDIR=... cmake --install build)
#   cd build && cpack -G DEB                         -> starcal_<version>_<arch>.deb
# Layout (relative to the prefix, so the tree can be moved): bin/starcal, bin/starcal-cli,
# bin/starcal-simdevice, bin/starcal-live; share/starcal/catalog/bsc5.csv, found by
# sky::resolveCatalogPath as <exe dir>/../share/starcal/catalog/bsc5.csv; the .desktop file,
# the SVG icon, the AppStream metainfo and the man pages in their freedesktop/FHS places.
include(GNUInstallDirs)

set(_starcal_bins starcal-cli starcal-simdevice starcal-live)
if(TARGET starcal)
  list(APPEND _starcal_bins starcal)
endif()
install(TARGETS ${_starcal_bins} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT starcal)
install(FILES ${PROJECT_SOURCE_DIR}/resources/catalog/bsc5.csv
        DESTINATION ${CMAKE_INSTALL_DATADIR}/starcal/catalog COMPONENT starcal)

set(_desk ${PROJECT_SOURCE_DIR}/resources/desktop)
set(STARCAL_APP_ID io.github.starcal.StarCal)
if(TARGET starcal)
  install(FILES ${_desk}/${STARCAL_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT starcal)
  install(FILES ${_desk}/${STARCAL_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT starcal)
  install(FILES ${_desk}/starcal.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
          RENAME ${STARCAL_APP_ID}.svg COMPONENT starcal)
endif()
set(_man ${PROJECT_SOURCE_DIR}/resources/man)
install(FILES ${_man}/starcal-cli.1 ${_man}/starcal-simdevice.1 ${_man}/starcal.1
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT starcal)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT starcal)

# The Debian package. Dependencies come from dpkg-shlibdeps (the Qt 6, QCustomPlot and ERFA
# libraries the binaries link); the CJK font for the Chinese UI is a recommendation.
set(CPACK_PACKAGE_NAME starcal)
set(CPACK_PACKAGE_VENDOR "StarCal")
set(CPACK_PACKAGE_CONTACT "StarCal maintainers <starcal@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SINS and star sensor calibration workbench")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY starcal)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-wqy-microhei")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Calibrates the installation of a star sensor on a strapdown inertial navigation system\ntogether with the IMU errors (Xu et al. 2022): simulation, replay of recordings and a live\nlink, with a verdict and a PDF calibration certificate. Command line (starcal-cli), workbench\n(starcal) and a simulated device (starcal-simdevice).")
include(CPack)
