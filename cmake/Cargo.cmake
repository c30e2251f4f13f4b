# Cargo.cmake -- builds the octoslam crate with cargo and stages its libraries for CMake.
#
# Entry point: octoslam_cargo_build(). It adds
#   octoslam_cargo        custom target that runs `cargo rustc --lib` every build (cargo itself
#                         decides whether anything changed) and stages the outputs;
#   octoslam::static      IMPORTED STATIC  lib/liboctoslam.a
#   octoslam::shared      IMPORTED SHARED  lib/liboctoslam.so.<version> (soname liboctoslam.so.0)
# under ${OCTOSLAM_STAGE_DIR} (default ${CMAKE_BINARY_DIR}/lib), with the soname symlinks.
#
# Build type -> cargo profile: Debug -> dev (target/debug); Release, RelWithDebInfo,
# MinSizeRel (and an empty build type) -> release (target/release).
# Cargo's target directory is ${OCTOSLAM_CARGO_TARGET_DIR} (default: inside the build dir).
#
# The shared library is linked with cmake/octoslam.map as an extra version script: rustc's own
# script exports only the `extern "C"` functions, which would hide the C++ facade's symbols
# (octoslam::OcTree::..., the typeinfo of octoslam::Error) compiled into the same library.
# The crate is compiled with Rust's v0 symbol mangling (`_R...`) so that its own functions,
# which legacy mangling spells `_ZN8octoslam...` like C++, stay out of that export list.

set(OCTOSLAM_CARGO_TARGET_DIR "${CMAKE_BINARY_DIR}/cargo" CACHE PATH
    "cargo's target directory (CARGO_TARGET_DIR) for the octoslam crate")
set(OCTOSLAM_CARGO_FLAGS "" CACHE STRING
    "Extra arguments for cargo, e.g. --offline or -j1 (a ;-list)")
set(OCTOSLAM_STAGE_DIR "${CMAKE_BINARY_DIR}/lib")

find_program(OCTOSLAM_CARGO cargo HINTS "$ENV{CARGO_HOME}/bin" "$ENV{HOME}/.cargo/bin")
if(NOT OCTOSLAM_CARGO)
    message(FATAL_ERROR "cargo not found: install Rust (https://rustup.rs) or set OCTOSLAM_CARGO")
endif()

# Profile of a build type, as the profile name cargo takes and the directory it writes.
function(_octoslam_cargo_profile build_type out_dir)
    if(build_type STREQUAL "Debug")
        set(${out_dir} "debug" PARENT_SCOPE)
    else()
        set(${out_dir} "release" PARENT_SCOPE)
    endif()
endfunction()

# The cargo command line for this build (features, profile, version script).
function(_octoslam_cargo_command out)
    set(features "")
    if(OCTOSLAM_CXX)
        set(features --features cxx)
    endif()
    if(CMAKE_CONFIGURATION_TYPES)
        set(profile "$<$<NOT:$<CONFIG:Debug>>:--release>")
    else()
        _octoslam_cargo_profile("${CMAKE_BUILD_TYPE}" dir)
        set(profile "")
        if(dir STREQUAL "release")
            set(profile --release)
        endif()
    endif()
    set(${out}
        "${CMAKE_COMMAND}" -E env "CARGO_TARGET_DIR=${OCTOSLAM_CARGO_TARGET_DIR}"
        "${OCTOSLAM_CARGO}" rustc -p octoslam --lib --locked ${profile} ${features}
        --manifest-path "${PROJECT_SOURCE_DIR}/Cargo.toml" ${OCTOSLAM_CARGO_FLAGS}
        -- -C symbol-mangling-version=v0
        -C "link-arg=-Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/octoslam.map"
        PARENT_SCOPE)
endfunction()

# Runs cargo, stages liboctoslam.{a,so.VERSION} and the soname links, defines the imported
# targets octoslam::static and octoslam::shared.
function(octoslam_cargo_build)
    _octoslam_cargo_command(cargo_cmd)
    if(CMAKE_CONFIGURATION_TYPES)
        set(out "${OCTOSLAM_CARGO_TARGET_DIR}/$<IF:$<CONFIG:Debug>,debug,release>")
    else()
        _octoslam_cargo_profile("${CMAKE_BUILD_TYPE}" dir)
        set(out "${OCTOSLAM_CARGO_TARGET_DIR}/${dir}")
    endif()
    set(stage "${OCTOSLAM_STAGE_DIR}")
    set(real "liboctoslam.so.${PROJECT_VERSION}")
    set(soname "liboctoslam.so.${OCTOSLAM_SOVERSION}")
    add_custom_target(octoslam_cargo ALL
        COMMAND ${cargo_cmd}
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${stage}"
        COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${out}/liboctoslam.a" "${stage}/"
        COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${out}/liboctoslam.so" "${stage}/${real}"
        COMMAND "${CMAKE_COMMAND}" -E create_symlink "${real}" "${stage}/${soname}"
        COMMAND "${CMAKE_COMMAND}" -E create_symlink "${soname}" "${stage}/liboctoslam.so"
        BYPRODUCTS "${stage}/liboctoslam.a" "${stage}/${real}" "${stage}/${soname}"
                   "${stage}/liboctoslam.so"
        WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
        COMMENT "cargo: building the octoslam crate (${OCTOSLAM_CARGO_TARGET_DIR})"
        USES_TERMINAL VERBATIM)

    add_library(octoslam::static STATIC IMPORTED GLOBAL)
    set_target_properties(octoslam::static PROPERTIES
        IMPORTED_LOCATION "${stage}/liboctoslam.a")
    add_library(octoslam::shared SHARED IMPORTED GLOBAL)
    set_target_properties(octoslam::shared PROPERTIES
        IMPORTED_LOCATION "${stage}/${real}"
        IMPORTED_SONAME "${soname}")
    foreach(lib octoslam::static octoslam::shared)
        add_dependencies(${lib} octoslam_cargo)
    endforeach()
endfunction()
