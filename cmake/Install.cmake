# `cmake --install` and the exported CMake package: find_package(fleetplan) gives
# fleetplan::planner and fleetplan::dispatcher (the module bundles), every library behind them,
# the `fleetplan` executable and the headers (docs/embedding.md).
#
# The top-level CMakeLists.txt includes this file once, anywhere after project():
#   include(cmake/Install.cmake)
# Nothing else needs to call it: at the end of the top-level directory it walks planner/ and
# dispatcher/ and installs every library target found there (and the project's targets they
# link to, such as fleetplan_warnings), so a new folder's library is installed without a
# change here. Until the top-level file has the line, configure with
#   -DCMAKE_PROJECT_INCLUDE=<repo>/cmake/Install.cmake   (what .ci/consumer does).
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FLEETPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fleetplan)
set(FLEETPLAN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fleetplan)

# The targets defined in `dir` and below it.
function(_fleetplan_targets_below dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _fleetplan_targets_below(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# `targets` plus every non-imported project target they link to, transitively; an exported
# static library must have its private link targets (fleetplan_warnings) in the export too.
function(_fleetplan_link_closure out)
  set(closure ${ARGN})
  set(todo ${ARGN})
  while(todo)
    list(POP_FRONT todo target)
    set(links "")
    foreach(property IN ITEMS LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(value ${target} ${property})
      if(value)
        list(APPEND links ${value})
      endif()
    endforeach()
    foreach(link IN LISTS links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      if(NOT TARGET "${link}" OR "${link}" IN_LIST closure)
        continue()
      endif()
      get_target_property(imported ${link} IMPORTED)
      get_target_property(aliased ${link} ALIASED_TARGET)
      if(aliased)
        set(link ${aliased})
        if(link IN_LIST closure)
          continue()
        endif()
      elseif(imported)
        continue()
      endif()
      list(APPEND closure ${link})
      list(APPEND todo ${link})
    endforeach()
  endwhile()
  set(${out} ${closure} PARENT_SCOPE)
endfunction()

function(fleetplan_install)
  set(libraries "")
  foreach(module IN ITEMS planner dispatcher)
    _fleetplan_targets_below(${PROJECT_SOURCE_DIR}/${module} found)
    foreach(target IN LISTS found)
      get_target_property(type ${target} TYPE)
      if(type MATCHES "^(STATIC|SHARED|MODULE|INTERFACE)_LIBRARY$")
        list(APPEND libraries ${target})
      endif()
    endforeach()
  endforeach()
  _fleetplan_link_closure(libraries ${libraries})

  set_target_properties(fleetplan_planner PROPERTIES EXPORT_NAME planner)
  set_target_properties(fleetplan_dispatcher PROPERTIES EXPORT_NAME dispatcher)
  foreach(bundle IN ITEMS fleetplan_planner fleetplan_dispatcher)
    target_include_directories(${bundle}
                               INTERFACE $<INSTALL_INTERFACE:${FLEETPLAN_INSTALL_INCLUDEDIR}>)
  endforeach()

  install(TARGETS ${libraries}
          EXPORT fleetplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${FLEETPLAN_INSTALL_INCLUDEDIR})
  if(TARGET fleetplan)
    install(TARGETS fleetplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  # Headers keep their repository paths: #include "planner/api/solve.h". The CLI's are private.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/planner ${PROJECT_SOURCE_DIR}/dispatcher
          DESTINATION ${FLEETPLAN_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "app" EXCLUDE)
  install(EXPORT fleetplanTargets
          NAMESPACE fleetplan::
          DESTINATION ${FLEETPLAN_INSTALL_CMAKEDIR})

  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fleetplanConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/fleetplanConfig.cmake
                                INSTALL_DESTINATION ${FLEETPLAN_INSTALL_CMAKEDIR}
                                PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/fleetplanConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION}
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/fleetplanConfig.cmake
                ${PROJECT_BINARY_DIR}/fleetplanConfigVersion.cmake
          DESTINATION ${FLEETPLAN_INSTALL_CMAKEDIR})
  list(LENGTH libraries count)
  message(STATUS "fleetplan: ${count} library targets installed and exported")
endfunction()

# Runs when the top-level directory is done, i.e. once every folder has defined its library.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fleetplan_install)
