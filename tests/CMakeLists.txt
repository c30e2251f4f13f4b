# ctest: the C API tests (tests/c/*.c, as C99 and again as C++14) and the C++ facade tests
# (tests/cpp/*.cpp), each linked with octoslam::octoslam and run as `TEST SCRATCH_DIR`.
# OCTOSLAM_SANITIZE builds them with ASan + UBSan (any report fails the test);
# OCTOSLAM_VALGRIND adds each C test once more, built without sanitizers, under valgrind.
# A C++ test that includes <octoslam/octomap.hpp> or <octoslam/pcl.hpp> also links
# liboctomap or PCL.
set(OCTOSLAM_TEST_WARNINGS -Wall -Wextra -Werror)
set(OCTOSLAM_TEST_SANITIZERS
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(OCTOSLAM_TEST_SANITIZER_ENV
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

find_package(Threads REQUIRED)  # the thread-safety tests start threads themselves
if(OCTOSLAM_VALGRIND)
    find_program(OCTOSLAM_VALGRIND_EXECUTABLE valgrind)
    if(NOT OCTOSLAM_VALGRIND_EXECUTABLE)
        message(FATAL_ERROR "OCTOSLAM_VALGRIND is on but valgrind is missing (apt-get install valgrind)")
    endif()
endif()

# Adds executable `name` from `source` with `standard` (c_std_99 / cxx_std_14) as a ctest that
# runs in its own scratch directory (also its argument). octoslam's headers are user headers
# here (see ../CMakeLists.txt), so their warnings count; Eigen's, octomap's and PCL's do not.
function(octoslam_add_api_test name source standard sanitize)
    add_executable(${name} "${source}")
    target_compile_features(${name} PRIVATE ${standard})
    set_target_properties(${name} PROPERTIES C_EXTENSIONS OFF CXX_EXTENSIONS OFF)
    target_compile_options(${name} PRIVATE ${OCTOSLAM_TEST_WARNINGS})
    target_link_libraries(${name} PRIVATE octoslam::octoslam Threads::Threads m)  # m: <math.h>
    if(sanitize)
        target_compile_options(${name} PRIVATE ${OCTOSLAM_TEST_SANITIZERS})
        target_link_options(${name} PRIVATE ${OCTOSLAM_TEST_SANITIZERS})
        # Eigen picks its heap allocator by __SANITIZE_ADDRESS__ (handmade aligned malloc under
        # ASan, plain malloc otherwise). The library is built without ASan, so a matrix it
        # allocates and the test frees would cross allocators; keep the library's choice.
        target_compile_definitions(${name} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
    set(scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch/${name}")
    file(MAKE_DIRECTORY "${scratch}")
    add_test(NAME ${name} COMMAND ${name} "${scratch}" WORKING_DIRECTORY "${scratch}")
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "${OCTOSLAM_TEST_SANITIZER_ENV}" TIMEOUT 600)
endfunction()

# Links liboctomap / PCL into a test whose source includes the matching adapter header.
function(octoslam_link_adapters name source)
    file(STRINGS "${source}" uses_octomap REGEX "#include [<\"]octoslam/octomap\\.hpp")
    file(STRINGS "${source}" uses_pcl REGEX "#include [<\"]octoslam/pcl\\.hpp")
    if(uses_octomap)
        find_package(octomap REQUIRED)
        target_include_directories(${name} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
        target_link_libraries(${name} PRIVATE ${OCTOMAP_LIBRARIES})
    endif()
    if(uses_pcl)
        find_package(PCL REQUIRED COMPONENTS common io)
        target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
        target_link_libraries(${name} PRIVATE ${PCL_LIBRARIES})
    endif()
    target_compile_definitions(${name} PRIVATE
        "OCTOSLAM_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
endfunction()

file(GLOB _octoslam_c_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/c/*.c")
foreach(src IN LISTS _octoslam_c_tests)
    get_filename_component(stem "${src}" NAME_WE)
    octoslam_add_api_test(c_${stem} "${src}" c_std_99 ${OCTOSLAM_SANITIZE})
    # The same file as C++14 (the header must build as both).
    configure_file("${src}" "${CMAKE_CURRENT_BINARY_DIR}/as_cxx/${stem}.cpp" COPYONLY)
    octoslam_add_api_test(c_${stem}_as_cxx "${CMAKE_CURRENT_BINARY_DIR}/as_cxx/${stem}.cpp"
                          cxx_std_14 ${OCTOSLAM_SANITIZE})
    target_include_directories(c_${stem}_as_cxx PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/c")
    target_compile_options(c_${stem} PRIVATE -Wpedantic)
    target_compile_options(c_${stem}_as_cxx PRIVATE -Wpedantic)
    if(OCTOSLAM_VALGRIND)
        octoslam_add_api_test(c_${stem}_plain "${src}" c_std_99 OFF)
        set(scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch/c_${stem}_valgrind")
        file(MAKE_DIRECTORY "${scratch}")
        add_test(NAME c_${stem}_valgrind
                 COMMAND "${OCTOSLAM_VALGRIND_EXECUTABLE}" --error-exitcode=1 --leak-check=full
                         --errors-for-leak-kinds=definite,indirect --track-origins=yes
                         $<TARGET_FILE:c_${stem}_plain> "${scratch}")
        set_tests_properties(c_${stem}_valgrind PROPERTIES TIMEOUT 1800)
    endif()
endforeach()

if(OCTOSLAM_CXX)
    file(GLOB _octoslam_cxx_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp")
    foreach(src IN LISTS _octoslam_cxx_tests)
        get_filename_component(stem "${src}" NAME_WE)
        octoslam_add_api_test(cpp_${stem} "${src}" cxx_std_14 ${OCTOSLAM_SANITIZE})
        octoslam_link_adapters(cpp_${stem} "${src}")
        target_include_directories(cpp_${stem} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cpp")
    endforeach()
endif()
