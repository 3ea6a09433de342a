# Mote as a package a host consumes: find_package(mote) from an installed
# prefix, add_subdirectory, or FetchContent from a local path.
#
# Every library is one component with its own export set, so a host asking
# for `core` alone finds only glm and Threads, not assimp or libepoxy.
# Libraries are static and position-independent, so they also link into
# shared objects (the Python module, a game's plugin).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MOTE_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mote)
set_property(GLOBAL PROPERTY mote_package_components "")

# The version in one place: project(VERSION) becomes <mote/version.hpp>.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in ${PROJECT_BINARY_DIR}/include/mote/version.hpp @ONLY)

# mote_package_library(<target> <component> [HEADERS <dir-or-files>...]):
# the library exported as mote::<component>, its public headers (paths
# under include/mote/) installed with it.
function(mote_package_library target component)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "HEADERS")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(NOT MOTE_INSTALL)
    return()
  endif()
  install(TARGETS ${target} EXPORT mote-${component}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(EXPORT mote-${component}-targets NAMESPACE mote:: DESTINATION ${MOTE_CONFIG_DIR}
          COMPONENT development)
  foreach(header IN LISTS arg_HEADERS)
    set(path ${PROJECT_SOURCE_DIR}/include/mote/${header})
    get_filename_component(folder ${CMAKE_INSTALL_INCLUDEDIR}/mote/${header} DIRECTORY)
    install(FILES ${path} DESTINATION ${folder} COMPONENT development)
  endforeach()
  set_property(GLOBAL APPEND PROPERTY mote_package_components ${component})
endfunction()

# The package files, the tools and the Debian package, once every library
# has been added.
function(mote_install_package)
  if(NOT MOTE_INSTALL)
    return()
  endif()
  install(FILES ${PROJECT_BINARY_DIR}/include/mote/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mote
          COMPONENT development)
  get_property(MOTE_PACKAGE_COMPONENTS GLOBAL PROPERTY mote_package_components)
  configure_package_config_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/moteConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/moteConfig.cmake INSTALL_DESTINATION ${MOTE_CONFIG_DIR})
  # 0.x: a minor release may change the API, so 0.1 accepts 0.1.y only.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/moteConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/moteConfig.cmake ${PROJECT_BINARY_DIR}/moteConfigVersion.cmake
          DESTINATION ${MOTE_CONFIG_DIR} COMPONENT development)

  foreach(tool mote mote-editor)
    if(TARGET ${tool})
      install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
    endif()
  endforeach()
  # What the tools and a host start from: the example scenes, the presets and
  # the schemas for a text editor's completion.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/presets ${PROJECT_SOURCE_DIR}/schema
          DESTINATION ${CMAKE_INSTALL_DATADIR}/mote COMPONENT tools)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT development)

  include(MoteDebianPackage)
endfunction()
