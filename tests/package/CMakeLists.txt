# The package as its consumers see it, under ctest (OCTOSLAM_TEST_PACKAGE); check.sh does each:
#   package_install          cmake --install into a scratch prefix (the fixture of the others)
#   package_installed        headers, both libraries, the soname links, the CMake package and
#                            octoslam.pc are installed; the installed library's soname, exports
#   package_version_file     find_package(octoslam MAJOR.MINOR) succeeds, 9.9 fails
#   example_TAG_NAME         examples/NAME configured and built through find_package(octoslam)
#                            from the build tree (TAG build), the prefix (install) and, with
#                            octoslam_USE_STATIC, the prefix's static library (static)
#   examples_TAG_run         the examples of TAG run and write their maps
#   examples_TAG_links       build / install: they load liboctoslam.so.0 from there; static:
#                            they need no liboctoslam.so
#   package_pkg_config       programs built with `pkg-config --cflags --libs octoslam` (shared,
#                            --static, C++ with Eigen) run and write the same map
#   package_maps             every map the examples wrote is byte-identical to liboctomap's for
#                            the same scan, and Debian's compare_octrees reports KLD 0
if(NOT OCTOSLAM_CXX)
    message(FATAL_ERROR "OCTOSLAM_TEST_PACKAGE needs OCTOSLAM_CXX (the examples use the facade)")
endif()
foreach(tool readelf nm c++filt ldd pkg-config convert_octree compare_octrees)
    string(MAKE_C_IDENTIFIER "OCTOSLAM_TOOL_${tool}" var)
    find_program(${var} ${tool})
    if(NOT ${var})
        message(FATAL_ERROR "OCTOSLAM_TEST_PACKAGE: ${tool} is missing "
                            "(binutils, pkg-config, octomap-tools)")
    endif()
endforeach()

set(check "${OCTOSLAM_PACKAGE_CHECK}")
set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(prefix "${work}/prefix")
set(libdir "${prefix}/${CMAKE_INSTALL_LIBDIR}")

# octoslam_package_check(NAME [SETUP fixture] [REQUIRES fixtures...] ARGS args...): a ctest
# entry running `check.sh ARGS...`.
function(octoslam_package_check name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "SETUP" "REQUIRES;ARGS")
    add_test(NAME ${name} COMMAND "${check}" ${arg_ARGS})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
    if(arg_REQUIRES)
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${arg_REQUIRES}")
    endif()
    if(arg_SETUP)
        set_tests_properties(${name} PROPERTIES FIXTURES_SETUP "${arg_SETUP}")
    endif()
endfunction()

octoslam_package_check(package_install SETUP installed
    ARGS install "${PROJECT_BINARY_DIR}" "${prefix}")
octoslam_package_check(package_installed REQUIRES installed
    ARGS installed "${prefix}" "${CMAKE_INSTALL_LIBDIR}" "${PROJECT_VERSION}")
octoslam_package_check(package_version_file REQUIRES installed
    ARGS version-file "${prefix}" "${PROJECT_VERSION}" "${work}")

# The examples of `tag` (build, install, static): built, run, and where they load octoslam from.
function(octoslam_package_examples tag where static requires)
    set(names c_octree cpp_eigen cpp_pcl cpp_octomap)
    if(static)
        set(names c_octree cpp_octomap)
    endif()
    foreach(name IN LISTS names)
        octoslam_package_check(example_${tag}_${name} SETUP examples_${tag} REQUIRES ${requires}
            ARGS example ${name} ${tag} "${where}" ${static} "${PROJECT_SOURCE_DIR}" "${work}")
    endforeach()
    octoslam_package_check(examples_${tag}_run SETUP maps_${tag} REQUIRES examples_${tag}
        ARGS run-examples ${tag} "${work}")
    if(static)
        octoslam_package_check(examples_${tag}_links REQUIRES examples_${tag}
            ARGS static "${work}")
    else()
        octoslam_package_check(examples_${tag}_links REQUIRES examples_${tag}
            ARGS linked-from ${tag} "${where}" "${work}")
    endif()
endfunction()

octoslam_package_examples(build "${PROJECT_BINARY_DIR}" OFF "")
octoslam_package_examples(install "${prefix}" OFF installed)
octoslam_package_examples(static "${prefix}" ON installed)

octoslam_package_check(package_pkg_config REQUIRES installed
    ARGS pkg-config "${libdir}" "${PROJECT_VERSION}" "${PROJECT_SOURCE_DIR}" "${work}")
octoslam_package_check(package_maps REQUIRES maps_build maps_install maps_static
    ARGS maps 10 "${work}")
