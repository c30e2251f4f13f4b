#!/usr/bin/env bash
# The CMake package's checks, one per ctest entry (tests/package/CMakeLists.txt adds them):
#
#   check.sh install BUILD PREFIX              cmake --install BUILD into a fresh PREFIX
#   check.sh library LIBDIR VERSION            soname liboctoslam.so.0, exported C and C++ symbols
#   check.sh installed PREFIX LIBDIR VERSION   installed headers, libraries + links, package files
#   check.sh version-file PREFIX VERSION WORK  find_package(octoslam MAJOR.MINOR) works, 9.9 fails
#   check.sh example NAME TAG PREFIX_PATH USE_STATIC SRC WORK
#                                              configure + build examples/NAME via find_package
#   check.sh run-examples TAG WORK             run the examples built for TAG (maps in WORK/run/TAG)
#   check.sh linked-from TAG DIR WORK          TAG's examples load liboctoslam.so.0 from DIR
#   check.sh static WORK                       the static examples need no liboctoslam.so
#   check.sh pkg-config LIBDIR VERSION SRC WORK  pkg-config flags build C (shared, static), C++
#   check.sh maps MIN WORK                     the .bt files equal liboctomap's (cmp), KLD 0
#   check.sh snippets SRC                      README copies of the examples are the files
#
# Each prints what it checked and exits non-zero with "FAILED: ..." on the first failure.
# Needs readelf, nm, c++filt, cc, c++, pkg-config, cmake, and octomap-tools' convert_octree and
# compare_octrees.
set -euo pipefail

fail() { echo "FAILED: $*" >&2; exit 1; }

# install BUILD PREFIX
install_package() {
    rm -rf "$2"
    cmake --install "$1" --prefix "$2" || fail "cmake --install $1 --prefix $2"
}

# library LIBDIR VERSION: soname and exports of LIBDIR/liboctoslam.so.VERSION.
check_library() {
    local real="liboctoslam.so.$2" so syms want
    so="$(readelf -d "$1/$real" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')"
    [ "$so" = "liboctoslam.so.0" ] || fail "soname of $real is '$so', not liboctoslam.so.0"
    echo "soname: $so"
    # The C ABI and the C++ facade (functions, and Error's typeinfo so consumers can catch it).
    syms="$(nm -D --defined-only "$1/$real" | c++filt)"
    for want in " octoslam_octree_new" " octoslam_version" "octoslam::OcTree::OcTree(double)" \
        "octoslam::Slam::process(" "typeinfo for octoslam::Error"; do
        grep -qF -- "$want" <<<"$syms" || fail "$real does not export '$want'"
    done
    echo "exports: $(grep -c ' octoslam_' <<<"$syms") C functions," \
        "$(grep -c 'octoslam::' <<<"$syms") C++ symbols"
}

# installed PREFIX LIBDIR VERSION
check_installed() {
    local prefix="$1" lib="$1/$2" real="liboctoslam.so.$3" f
    for f in include/octoslam.h include/octoslam.hpp include/octoslam/octomap.hpp \
        include/octoslam/pcl.hpp "$2/liboctoslam.a" "$2/$real" \
        "$2/cmake/octoslam/octoslamConfig.cmake" \
        "$2/cmake/octoslam/octoslamConfigVersion.cmake" "$2/pkgconfig/octoslam.pc"; do
        [ -f "$prefix/$f" ] || fail "not installed: $f"
    done
    [ "$(readlink "$lib/liboctoslam.so.0")" = "$real" ] \
        || fail "liboctoslam.so.0 is not a link to $real"
    [ "$(readlink "$lib/liboctoslam.so")" = "liboctoslam.so.0" ] \
        || fail "liboctoslam.so is not a link to liboctoslam.so.0"
    echo "installed: headers, liboctoslam.a, $real + links, CMake package, octoslam.pc"
    check_library "$lib" "$3"
}

# probe_version PREFIX VERSION DIR: whether find_package(octoslam VERSION) succeeds.
probe_version() {
    mkdir -p "$3"
    printf '%s\n' 'cmake_minimum_required(VERSION 3.16)' 'project(p LANGUAGES NONE)' \
        "find_package(octoslam $2 CONFIG REQUIRED)" >"$3/CMakeLists.txt"
    cmake -S "$3" -B "$3/build" -DCMAKE_PREFIX_PATH="$1" >/dev/null 2>&1
}

# version-file PREFIX VERSION WORK
check_version_file() {
    local minor="${2%.*}"
    rm -rf "$3/version-probe"
    probe_version "$1" "$minor" "$3/version-probe/$minor" \
        || fail "find_package(octoslam $minor) failed"
    ! probe_version "$1" 9.9 "$3/version-probe/9.9" \
        || fail "find_package(octoslam 9.9) succeeded: version file ignored"
    echo "version file: $minor accepted, 9.9 refused"
}

# example NAME TAG PREFIX_PATH USE_STATIC SRC WORK: a separate CMake project via find_package.
build_example() {
    local dir="$6/examples/$2/$1"
    rm -rf "$dir"
    mkdir -p "$dir"
    cmake -S "$5/examples/$1" -B "$dir" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$3" -Doctoslam_USE_STATIC="$4" >"$dir.log" 2>&1 \
        || { cat "$dir.log"; fail "configure examples/$1 ($2)"; }
    grep -q "^octoslam_DIR:PATH=$3" "$dir/CMakeCache.txt" \
        || fail "examples/$1 ($2) found another octoslam: $(grep '^octoslam_DIR' "$dir/CMakeCache.txt")"
    cmake --build "$dir" -j 1 >>"$dir.log" 2>&1 \
        || { cat "$dir.log"; fail "build examples/$1 ($2)"; }
    echo "built examples/$1 ($2)"
}

# run-examples TAG WORK: every example built for TAG writes its map into WORK/run/TAG.
run_examples() {
    local bin="$2/examples/$1" run="$2/run/$1"
    rm -rf "$run"
    mkdir -p "$run"
    "$bin/c_octree/c_octree" "$run/c_octree.bt" || fail "c_octree ($1)"
    if [ -x "$bin/cpp_octomap/cpp_octomap" ]; then
        "$bin/cpp_octomap/cpp_octomap" "$run" || fail "cpp_octomap ($1)"
        "$bin/cpp_octomap/octomap_reference" "$run" || fail "octomap_reference ($1)"
    fi
    if [ -x "$bin/cpp_eigen/cpp_eigen" ]; then
        (cd "$run" && "$bin/cpp_eigen/cpp_eigen") || fail "cpp_eigen ($1)"
        convert_octree "$run/room.bt" "$run/room.ot" >/dev/null 2>&1 \
            || fail "convert_octree cannot read cpp_eigen's room.bt ($1)"
        "$bin/cpp_pcl/cpp_pcl" "$run/cpp_pcl.bt" || fail "cpp_pcl ($1)"
    fi
    echo "ran the examples ($1): $(cd "$run" && echo *.bt)"
}

# linked-from TAG DIR WORK: the examples load liboctoslam.so.0 from DIR.
check_linked_from() {
    local exe="$3/examples/$1/c_octree/c_octree" found
    readelf -d "$exe" | grep -q 'NEEDED.*\[liboctoslam.so.0\]' \
        || fail "$exe does not need liboctoslam.so.0"
    found="$(ldd "$exe" | sed -n 's/.*liboctoslam.so.0 => \([^ ]*\).*/\1/p')"
    case "$found" in "$2"/*) ;; *) fail "$exe ($1) loads liboctoslam from '$found', not $2" ;; esac
    echo "examples ($1) load $found"
}

# static WORK
check_static() {
    local exe
    for exe in "$1"/examples/static/{c_octree/c_octree,cpp_octomap/cpp_octomap}; do
        [ -e "$exe" ] || continue
        ! readelf -d "$exe" | grep -q 'liboctoslam' || fail "$exe (static) needs liboctoslam.so"
    done
    echo "static examples: no liboctoslam.so dependency"
}

# pkg-config LIBDIR VERSION SRC WORK
check_pkg_config() {
    local flags inc out="$4/pkg-config" libs
    rm -rf "$out"
    mkdir -p "$out"
    export PKG_CONFIG_PATH="$1/pkgconfig"
    flags="$(pkg-config --cflags --libs octoslam)" || fail "pkg-config --cflags --libs octoslam"
    echo "pkg-config --cflags --libs octoslam: $flags"
    [ "$(pkg-config --modversion octoslam)" = "$2" ] || fail "pkg-config version is not $2"
    inc="$(pkg-config --variable=includedir octoslam)"
    [ -f "$inc/octoslam.h" ] || fail "pkg-config includedir $inc has no octoslam.h"
    # shellcheck disable=SC2086 # flags are words
    cc -std=c99 -Wall -Werror "$3/examples/c_octree/main.c" $flags -Wl,-rpath,"$1" \
        -o "$out/c_shared" || fail "cc with pkg-config flags"
    "$out/c_shared" "$out/c_shared.bt" || fail "c_octree built with pkg-config (shared)"
    libs="$(pkg-config --static --libs-only-l octoslam | sed 's/-loctoslam//')"
    # shellcheck disable=SC2086
    cc -std=c99 "$3/examples/c_octree/main.c" $(pkg-config --cflags octoslam) \
        "$1/liboctoslam.a" $libs -o "$out/c_static" || fail "cc with pkg-config --static flags"
    "$out/c_static" "$out/c_static.bt" || fail "c_octree built with pkg-config (static)"
    # shellcheck disable=SC2086
    c++ -std=c++14 "$3/examples/cpp_eigen/main.cpp" $flags -Wl,-rpath,"$1" -o "$out/cpp_eigen" \
        || fail "c++ with pkg-config flags (C++ facade + eigen3)"
    (cd "$out" && ./cpp_eigen >/dev/null) || fail "cpp_eigen built with pkg-config"
    cmp "$out/c_shared.bt" "$out/c_static.bt" \
        || fail "shared and static builds wrote different maps"
    echo "pkg-config: C (shared, static) and C++ programs built and ran"
}

# kld_of A.bt REF.ot: compare_octrees' KLD line for A against the reference.
kld_of() {
    convert_octree "$1" "${1%.bt}.ot" >/dev/null 2>&1 || fail "convert_octree $1"
    compare_octrees "${1%.bt}.ot" "$2" 2>/dev/null | sed -n 's/^KLD: *//p' | head -n1
}

# maps MIN WORK: every map the examples wrote against liboctomap's for the same scan.
check_maps() {
    local run ref f kld n=0
    for run in "$2"/run/*; do
        ref="$run/reference.bt"
        [ -f "$ref" ] || fail "no reference.bt in $run"
        convert_octree "$ref" "$run/reference.ot" >/dev/null 2>&1 || fail "convert_octree $ref"
        for f in "$run"/c_octree.bt "$run"/facade.bt "$run"/converted.bt "$run"/cpp_pcl.bt; do
            [ -f "$f" ] || continue
            cmp "$f" "$ref" || fail "$f differs from liboctomap's $ref"
            kld="$(kld_of "$f" "$run/reference.ot")"
            [ "$kld" = "0" ] \
                || fail "compare_octrees $(basename "$f") reference.ot: KLD '$kld', want 0"
            n=$((n + 1))
        done
    done
    [ "$n" -ge "$1" ] || fail "only $n maps compared, want $1"
    echo "$n maps byte-identical to liboctomap's, KLD 0 by compare_octrees"
}

# snippet MD FILE: the code block under the heading of MD that names (`examples/FILE`).
snippet() {
    awk -v f="(\`examples/$2\`)" '/^#+ / && index($0, f) { on = 1; next }
        on && /^```/ { if (inside) exit; inside = 1; next }
        on && inside { print }' "$1"
}

# snippets SRC: the copies of the examples in examples/README.md and README.md are the files.
check_snippets() {
    local md f
    for md in examples/README.md README.md; do
        for f in c_octree/main.c cpp_eigen/main.cpp cpp_eigen/CMakeLists.txt; do
            diff -u "$1/examples/$f" <(snippet "$1/$md" "$f") \
                || fail "$md's copy of examples/$f is stale"
        done
    done
    echo "README.md and examples/README.md show the example files verbatim"
}

command="${1:-}"
shift || true
case "$command" in
    install) install_package "$@" ;;
    library) check_library "$@" ;;
    installed) check_installed "$@" ;;
    version-file) check_version_file "$@" ;;
    example) build_example "$@" ;;
    run-examples) run_examples "$@" ;;
    linked-from) check_linked_from "$@" ;;
    static) check_static "$@" ;;
    pkg-config) check_pkg_config "$@" ;;
    maps) check_maps "$@" ;;
    snippets) check_snippets "$@" ;;
    *) fail "unknown check '$command' (see the top of $0)" ;;
esac
