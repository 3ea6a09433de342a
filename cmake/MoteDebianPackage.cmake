# `cpack` in the build folder makes mote_<version>_<arch>.deb: the libraries,
# headers and CMake package (component development), `mote` and
# `mote-editor` with the example scenes (component tools), in one package
# under /usr. Its dependencies are Debian 12's packages of what the
# libraries and tools link, and the -dev packages a host's find_package(mote)
# needs.
set(CPACK_PACKAGE_NAME mote)
set(CPACK_PACKAGE_VENDOR "Mote developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time 3D particle physics engine for games")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Mote developers <mote@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/mote")
# The runtime libraries come from dpkg-shlibdeps (what the binaries really
# link); the -dev packages are what find_package(mote) looks for.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libglm-dev, nlohmann-json3-dev, libassimp-dev, libepoxy-dev, libstb-dev, pkg-config")
include(CPack)
