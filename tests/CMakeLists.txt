# ctest, the only builder of the C and C++ tests:
#   c_NAME           tests/c/NAME.c as C99 against the shared library (-Wpedantic)
#   c_NAME_as_cxx    the same file as C++14 (the header must build as both)
#   c_NAME_static    the same file as C99 against the static library
#   c_NAME_plain     (OCTOSLAM_VALGRIND) C99 against the shared library, without sanitizers
#   c_NAME_valgrind  (OCTOSLAM_VALGRIND) c_NAME_plain under valgrind
#   cpp_NAME         tests/cpp/NAME.cpp (the C++ facade, OCTOSLAM_CXX) against the shared library
#   cpp_NAME_static  the same against the static library
#   package_library  soname and exported C / C++ symbols of the shared library (package/check.sh)
#   package_readme_snippets  the examples shown in README.md and examples/README.md are the files
# and with OCTOSLAM_TEST_PACKAGE the install, find_package, pkg-config and liboctomap checks of
# package/CMakeLists.txt. Each test program is linked with octoslam's library and run as
# `TEST SCRATCH_DIR` by run-api-test.sh, which wants exit 0 and "all checks passed".
# OCTOSLAM_SANITIZE builds them with ASan + UBSan (any report fails the test). A C++ test that
# includes <octoslam/octomap.hpp> or <octoslam/pcl.hpp> also links liboctomap or PCL.
set(OCTOSLAM_TEST_WARNINGS -Wall -Wextra -Werror)
set(OCTOSLAM_TEST_SANITIZERS
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(OCTOSLAM_TEST_SANITIZER_ENV
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
set(OCTOSLAM_RUN_API_TEST "${CMAKE_CURRENT_SOURCE_DIR}/run-api-test.sh")

find_package(Threads REQUIRED)  # the thread-safety tests start threads themselves
if(OCTOSLAM_VALGRIND)
    find_program(OCTOSLAM_VALGRIND_EXECUTABLE valgrind)
    if(NOT OCTOSLAM_VALGRIND_EXECUTABLE)
        message(FATAL_ERROR "OCTOSLAM_VALGRIND is on but valgrind is missing (apt-get install valgrind)")
    endif()
endif()

# octoslam::octoslam with the static library instead of the shared one.
add_library(octoslam_test_static INTERFACE)
target_include_directories(octoslam_test_static INTERFACE "${PROJECT_SOURCE_DIR}/include")
target_link_libraries(octoslam_test_static INTERFACE octoslam::static)
if(OCTOSLAM_CXX)
    target_link_libraries(octoslam_test_static INTERFACE Eigen3::Eigen)
endif()

# A scratch directory for test `name`, in `out`.
function(octoslam_test_scratch name out)
    set(scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch/${name}")
    file(MAKE_DIRECTORY "${scratch}")
    set(${out} "${scratch}" PARENT_SCOPE)
endfunction()

# Adds executable `name` from `source` with `standard` (c_std_99 / cxx_std_14), linked with
# `library` (octoslam::octoslam or octoslam_test_static), as a ctest that runs in its own
# scratch directory (also its argument). octoslam's headers are user headers here (see
# ../CMakeLists.txt), so their warnings count; Eigen's, octomap's and PCL's do not.
function(octoslam_add_api_test name source standard sanitize library)
    add_executable(${name} "${source}")
    target_compile_features(${name} PRIVATE ${standard})
    set_target_properties(${name} PROPERTIES C_EXTENSIONS OFF CXX_EXTENSIONS OFF)
    target_compile_options(${name} PRIVATE ${OCTOSLAM_TEST_WARNINGS})
    target_link_libraries(${name} PRIVATE ${library} Threads::Threads m)  # m: <math.h>
    if(sanitize)
        target_compile_options(${name} PRIVATE ${OCTOSLAM_TEST_SANITIZERS})
        target_link_options(${name} PRIVATE ${OCTOSLAM_TEST_SANITIZERS})
        # Eigen picks its heap allocator by __SANITIZE_ADDRESS__ (handmade aligned malloc under
        # ASan, plain malloc otherwise). The library is built without ASan, so a matrix it
        # allocates and the test frees would cross allocators; keep the library's choice.
        target_compile_definitions(${name} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
    octoslam_test_scratch(${name} scratch)
    add_test(NAME ${name} COMMAND "${OCTOSLAM_RUN_API_TEST}" $<TARGET_FILE:${name}> "${scratch}"
             WORKING_DIRECTORY "${scratch}")
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "${OCTOSLAM_TEST_SANITIZER_ENV}" TIMEOUT 600)
endfunction()

# Whether `source` includes <octoslam/octomap.hpp> (`uses_octomap`) / <octoslam/pcl.hpp>.
function(octoslam_adapters_of source)
    file(STRINGS "${source}" octomap REGEX "#include [<\"]octoslam/octomap\\.hpp")
    file(STRINGS "${source}" pcl REGEX "#include [<\"]octoslam/pcl\\.hpp")
    set(uses_octomap "${octomap}" PARENT_SCOPE)
    set(uses_pcl "${pcl}" PARENT_SCOPE)
endfunction()

# Links liboctomap / PCL (found once, below) into a test whose source includes the matching
# adapter header.
function(octoslam_link_adapters name source)
    octoslam_adapters_of("${source}")
    if(uses_octomap)
        target_include_directories(${name} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
        target_link_libraries(${name} PRIVATE ${OCTOMAP_LIBRARIES})
    endif()
    if(uses_pcl)
        target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
        target_link_libraries(${name} PRIVATE ${PCL_LIBRARIES})
    endif()
    target_compile_definitions(${name} PRIVATE
        "OCTOSLAM_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
endfunction()

# c_STEM_plain and c_STEM_valgrind: tests/c/STEM.c as C99 without sanitizers (with fewer
# scans), run as it is and under valgrind.
function(octoslam_add_valgrind_test stem src)
    octoslam_add_api_test(c_${stem}_plain "${src}" c_std_99 OFF octoslam::octoslam)
    # Valgrind runs a scan ~50x slower: the SLAM tests drive 20 scans there instead of 60
    # (tests/c/slam_room.h), the same paths through the library.
    target_compile_definitions(c_${stem}_plain PRIVATE SCANS=20)
    octoslam_test_scratch(c_${stem}_valgrind scratch)
    add_test(NAME c_${stem}_valgrind
             COMMAND "${OCTOSLAM_RUN_API_TEST}" "${OCTOSLAM_VALGRIND_EXECUTABLE}"
                     --error-exitcode=1 --leak-check=full
                     --errors-for-leak-kinds=definite,indirect --track-origins=yes
                     $<TARGET_FILE:c_${stem}_plain> "${scratch}"
             WORKING_DIRECTORY "${scratch}")
    set_tests_properties(c_${stem}_valgrind PROPERTIES TIMEOUT 1800)
endfunction()

file(GLOB _octoslam_c_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/c/*.c")
foreach(src IN LISTS _octoslam_c_tests)
    get_filename_component(stem "${src}" NAME_WE)
    octoslam_add_api_test(c_${stem} "${src}" c_std_99 ${OCTOSLAM_SANITIZE} octoslam::octoslam)
    octoslam_add_api_test(c_${stem}_static "${src}" c_std_99 ${OCTOSLAM_SANITIZE}
                          octoslam_test_static)
    # The same file as C++14 (the header must build as both).
    configure_file("${src}" "${CMAKE_CURRENT_BINARY_DIR}/as_cxx/${stem}.cpp" COPYONLY)
    octoslam_add_api_test(c_${stem}_as_cxx "${CMAKE_CURRENT_BINARY_DIR}/as_cxx/${stem}.cpp"
                          cxx_std_14 ${OCTOSLAM_SANITIZE} octoslam::octoslam)
    target_include_directories(c_${stem}_as_cxx PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/c")
    foreach(variant c_${stem} c_${stem}_static c_${stem}_as_cxx)
        target_compile_options(${variant} PRIVATE -Wpedantic)
    endforeach()
    if(OCTOSLAM_VALGRIND)
        octoslam_add_valgrind_test(${stem} "${src}")
    endif()
endforeach()

if(OCTOSLAM_CXX)
    file(GLOB _octoslam_cxx_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp")
    foreach(src IN LISTS _octoslam_cxx_tests)
        octoslam_adapters_of("${src}")
        if(uses_octomap AND NOT octomap_FOUND)
            find_package(octomap REQUIRED)
        endif()
        if(uses_pcl AND NOT PCL_FOUND)
            find_package(PCL REQUIRED COMPONENTS common io)
        endif()
    endforeach()
    foreach(src IN LISTS _octoslam_cxx_tests)
        get_filename_component(stem "${src}" NAME_WE)
        foreach(variant cpp_${stem} cpp_${stem}_static)
            if(variant MATCHES "_static$")
                set(library octoslam_test_static)
            else()
                set(library octoslam::octoslam)
            endif()
            octoslam_add_api_test(${variant} "${src}" cxx_std_14 ${OCTOSLAM_SANITIZE} ${library})
            octoslam_link_adapters(${variant} "${src}")
            target_include_directories(${variant} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cpp")
        endforeach()
    endforeach()
endif()

set(OCTOSLAM_PACKAGE_CHECK "${CMAKE_CURRENT_SOURCE_DIR}/package/check.sh")
add_test(NAME package_library
         COMMAND "${OCTOSLAM_PACKAGE_CHECK}" library "${OCTOSLAM_STAGE_DIR}" "${PROJECT_VERSION}")
add_test(NAME package_readme_snippets
         COMMAND "${OCTOSLAM_PACKAGE_CHECK}" snippets "${PROJECT_SOURCE_DIR}")
if(OCTOSLAM_TEST_PACKAGE)
    add_subdirectory(package)
endif()
