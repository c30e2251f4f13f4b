# Package.cmake -- the octoslam package for consumers: install rules (headers, the libraries
# with their soname links, the CMake package, octoslam.pc) and a second CMake package in the
# build tree, so find_package(octoslam CONFIG) works with CMAKE_PREFIX_PATH (or octoslam_DIR)
# set to either the install prefix or this build directory.
include(CMakePackageConfigHelpers)

set(OCTOSLAM_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/octoslam")
set(_octoslam_real "liboctoslam.so.${PROJECT_VERSION}")

# Installed package: paths relative to the prefix, so the install tree can move.
set(OCTOSLAM_CONFIG_INCLUDE_DIR "${CMAKE_INSTALL_INCLUDEDIR}")
set(OCTOSLAM_CONFIG_LIB_DIR "${CMAKE_INSTALL_LIBDIR}")
configure_package_config_file(cmake/octoslamConfig.cmake.in
    "${PROJECT_BINARY_DIR}/install-config/octoslamConfig.cmake"
    INSTALL_DESTINATION "${OCTOSLAM_CMAKE_DIR}"
    PATH_VARS OCTOSLAM_CONFIG_INCLUDE_DIR OCTOSLAM_CONFIG_LIB_DIR)

# Build-tree package: the source headers and the staged libraries.
set(OCTOSLAM_CONFIG_INCLUDE_DIR "${PROJECT_SOURCE_DIR}/include")
set(OCTOSLAM_CONFIG_LIB_DIR "${OCTOSLAM_STAGE_DIR}")
configure_package_config_file(cmake/octoslamConfig.cmake.in
    "${PROJECT_BINARY_DIR}/octoslamConfig.cmake"
    INSTALL_DESTINATION "${PROJECT_BINARY_DIR}" INSTALL_PREFIX "${PROJECT_BINARY_DIR}"
    PATH_VARS OCTOSLAM_CONFIG_INCLUDE_DIR OCTOSLAM_CONFIG_LIB_DIR)

# Semantic versioning below 1.0: a new minor version may break, so require the same minor.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/octoslamConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)

# pkg-config: relocatable (prefix from the .pc file's own directory).
file(RELATIVE_PATH OCTOSLAM_PC_PREFIX_FROM_PCDIR
     "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REPLACE ";" " -l" OCTOSLAM_PC_LIBS_PRIVATE "-l${OCTOSLAM_NATIVE_LIBS}")
set(OCTOSLAM_PC_REQUIRES "")
if(OCTOSLAM_CXX)
    set(OCTOSLAM_PC_REQUIRES "eigen3 >= 3.3")
endif()
configure_file(cmake/octoslam.pc.in "${PROJECT_BINARY_DIR}/octoslam.pc" @ONLY)

install(FILES include/octoslam.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(OCTOSLAM_CXX)
    install(FILES include/octoslam.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
    install(DIRECTORY include/octoslam DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
            FILES_MATCHING PATTERN "*.hpp")
endif()
install(FILES "${OCTOSLAM_STAGE_DIR}/liboctoslam.a"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES "${OCTOSLAM_STAGE_DIR}/${_octoslam_real}"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                    WORLD_READ WORLD_EXECUTE)
# The soname and development links are symlinks in the stage dir; install(FILES) keeps them so.
install(FILES "${OCTOSLAM_STAGE_DIR}/liboctoslam.so.${OCTOSLAM_SOVERSION}"
              "${OCTOSLAM_STAGE_DIR}/liboctoslam.so"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES "${PROJECT_BINARY_DIR}/install-config/octoslamConfig.cmake"
              "${PROJECT_BINARY_DIR}/octoslamConfigVersion.cmake"
        DESTINATION "${OCTOSLAM_CMAKE_DIR}")
install(FILES "${PROJECT_BINARY_DIR}/octoslam.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
