# Installs tracepick as a CMake package:
#   find_package(tracepick REQUIRED)                      -> tracepick::tracepick
#   find_package(tracepick REQUIRED COMPONENTS testing)   -> also tracepick::testing (needs GTest)
# Included at the end of the top-level CMakeLists.txt, after every target is defined.

include(CMakePackageConfigHelpers)

set(TRACEPICK_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/tracepick")

# ------------------------------------------------------------------ libraries
set(_tracepick_install_targets tracepick)
if(TARGET tracepick_testing)
  list(APPEND _tracepick_install_targets tracepick_testing)
  set(TRACEPICK_HAS_TESTING TRUE)
else()
  set(TRACEPICK_HAS_TESTING FALSE)
endif()

install(TARGETS ${_tracepick_install_targets}
  EXPORT tracepickTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

# Optional component libraries (tracepick::bullet, ::synthetic, ::fcn, ::hardware, ::diagrams), each in
# its own export set, so a consumer needs Bullet, libtorch or libmodbus/Aravis only when it asks
# for that component.
set(TRACEPICK_COMPONENT_LIBRARIES)
foreach(_comp IN ITEMS bullet synthetic fcn hardware diagrams)
  if(TARGET tracepick_${_comp})
    set_target_properties(tracepick_${_comp} PROPERTIES EXPORT_NAME ${_comp})
    install(TARGETS tracepick_${_comp}
      EXPORT tracepick_${_comp}Targets
      ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
    install(EXPORT tracepick_${_comp}Targets
      NAMESPACE tracepick::
      DESTINATION "${TRACEPICK_INSTALL_CMAKEDIR}")
    list(APPEND TRACEPICK_COMPONENT_LIBRARIES ${_comp})
  endif()
endforeach()

# -------------------------------------------------------------------- headers
# Every *.h under these source folders (those that exist), with its folder layout, goes to
# include/tracepick/<folder>/..., matching the "tracepick/<folder>/<file>.h" includes.
# Add new library folders here.
set(TRACEPICK_PUBLIC_HEADER_DIRS
  common
  systems
  plants
  perception
  diagrams)

foreach(_dir IN LISTS TRACEPICK_PUBLIC_HEADER_DIRS)
  if(NOT IS_DIRECTORY "${PROJECT_SOURCE_DIR}/${_dir}")
    continue()
  endif()
  file(GLOB_RECURSE _headers CONFIGURE_DEPENDS
    RELATIVE "${PROJECT_SOURCE_DIR}"
    "${PROJECT_SOURCE_DIR}/${_dir}/*.h")
  foreach(_header IN LISTS _headers)
    # Skip test-only code, anything inside a build folder or hidden folder, and private *_impl.h
    # headers (they include third-party headers such as torch that users need not have).
    if(_header MATCHES "(^|/)(test|tests|build[^/]*|\\.[^/]*)/" OR _header MATCHES "_impl\\.h$")
      continue()
    endif()
    if(IS_ABSOLUTE "${_header}" OR _header MATCHES "^\\.\\./")
      continue()
    endif()
    get_filename_component(_subdir "${_header}" DIRECTORY)
    install(FILES "${PROJECT_SOURCE_DIR}/${_header}"
      DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tracepick/${_subdir}")
  endforeach()
endforeach()

# ------------------------------------------------------------ package files
install(EXPORT tracepickTargets
  NAMESPACE tracepick::
  DESTINATION "${TRACEPICK_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/tracepickConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/tracepickConfig.cmake"
  INSTALL_DESTINATION "${TRACEPICK_INSTALL_CMAKEDIR}")

write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/tracepickConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)

install(FILES
  "${PROJECT_BINARY_DIR}/tracepickConfig.cmake"
  "${PROJECT_BINARY_DIR}/tracepickConfigVersion.cmake"
  DESTINATION "${TRACEPICK_INSTALL_CMAKEDIR}")
