#!/usr/bin/env bash
# cliphud's Quick start commands (see README.md):
#   ./dev.sh view   install what is missing, build, open the viewer on the default scene
#                   (with no display: render the default view headless and say where)
#   ./dev.sh test   install what is missing, build (Release and ASan+UBSan), run every test,
#                   then each libFuzzer target for CLIPHUD_FUZZ_SECONDS (default 40) from
#                   the fixed seed CLIPHUD_FUZZ_SEED (default 1)
#   ./dev.sh fuzz [SECONDS]   only the libFuzzer targets (clang), each for SECONDS (300),
#                   from a random seed unless CLIPHUD_FUZZ_SEED is set
#   ./dev.sh install   only install what is missing: the Debian packages below and the Node
#                   tools the tests use (the Khronos glTF validator, into build/node)
# All are fast when nothing changed: packages are checked with dpkg, builds are incremental.
set -euo pipefail
cd "$(dirname "$0")"

# Debian 12 packages the build, the tests and the viewer need (assimp-testmodels: third-party
# glTF files the import tests load; gnuplot-nox: the plot of `cliphud bench ssr`; xdotool: key
# taps at the viewer under Xvfb; clang, llvm and libclang-rt-dev: the libFuzzer build and
# readable sanitizer stacks; libdraco-dev and libmeshoptimizer-dev: the decoders of glTF
# files with KHR_draco_mesh_compression and EXT_meshopt_compression geometry; nodejs: runs the
# Khronos glTF validator on assets/scenes/, see install_node_tools; libprotobuf-dev and
# protobuf-compiler: ASAM OSI messages, app/tracking/osi/proto; python3-protobuf: the OSI test
# sender scripts/osi_sender.py).
PACKAGES=(
    cmake g++ make pkgconf
    libglfw3-dev libglm-dev libimgui-dev libtinygltf-dev libepoxy-dev libstb-dev
    nlohmann-json3-dev libgtest-dev googletest libbenchmark-dev
    libdraco-dev libmeshoptimizer-dev
    libprotobuf-dev protobuf-compiler python3-protobuf
    libegl-dev libegl1 libegl-mesa0 libgl1 libglx-mesa0 libgl1-mesa-dri
    xvfb xauth gnuplot-nox xdotool
    assimp-testmodels
    clang llvm libclang-rt-dev
    nodejs
    libwebsocketpp-dev libasio-dev # the Foxglove WebSocket client: header-only, on standalone Asio
)

log() { printf 'dev.sh: %s\n' "$*" >&2; }

install_missing() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' ||
            missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    log "installing ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    "${sudo[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
        "${missing[@]}" >/dev/null
}

# The npm packages of scripts/node (the glTF validator, pinned by its package-lock.json) into
# build/node/node_modules, where scripts/validate_gltf.mjs and its CTest look. Debian's npm is
# a package of its own, but a NodeSource nodejs carries npm and conflicts with it: so npm is
# installed only where no npm is found.
install_node_tools() {
    local dir=build/node
    if [ -f "$dir/node_modules/.package-lock.json" ] &&
        cmp -s scripts/node/package-lock.json "$dir/package-lock.json"; then
        return 0
    fi
    if ! command -v npm >/dev/null; then
        log "installing npm"
        local sudo=()
        [ "$(id -u)" -eq 0 ] || sudo=(sudo)
        "${sudo[@]}" apt-get update -qq
        DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
            npm >/dev/null
    fi
    log "installing the Node tools of scripts/node into $dir"
    mkdir -p "$dir"
    cp scripts/node/package.json scripts/node/package-lock.json "$dir/"
    npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error >/dev/null
}

# build DIR [cmake options...]: configure once, then build incrementally.
build() {
    local dir=$1
    shift
    if [ ! -f "$dir/CMakeCache.txt" ]; then
        cmake -S . -B "$dir" "$@" >/dev/null
    fi
    cmake --build "$dir" -j"$(nproc)"
}

# fuzz SECONDS [SEED]: builds the libFuzzer targets (clang, build/fuzz) and runs each for
# SECONDS, starting from its corpus in tests/fuzz/corpus/; what a run finds goes to build/fuzz
# only. SEED 0 lets libFuzzer pick one; the test run fixes it, so a run on a slower machine
# explores a prefix of what a faster one does instead of a different random walk.
fuzz() {
    local seconds=$1 seed=${2:-0} dir=build/fuzz status=0
    if [ ! -f "$dir/CMakeCache.txt" ]; then
        CC=clang CXX=clang++ cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
            -DCLIPHUD_FUZZ=ON -DCLIPHUD_BUILD_TESTS=OFF >/dev/null
    fi
    if ! cmake --build "$dir" -j"$(nproc)" --target fuzz >"$dir/build.log" 2>&1; then
        tail -n 40 "$dir/build.log" >&2
        log "the fuzz build failed (log: $dir/build.log)"
        return 1
    fi
    for exe in "$dir"/tests/fuzz/fuzz_*; do
        local name=${exe##*/fuzz_}
        mkdir -p "$dir/found/$name" "$dir/artifacts"
        log "fuzzing $name for ${seconds} s"
        if ! "$exe" -max_total_time="$seconds" -seed="$seed" -rss_limit_mb=2048 -timeout=10 \
            -artifact_prefix="$dir/artifacts/$name-" "$dir/found/$name" \
            "tests/fuzz/corpus/$name" >"$dir/$name.log" 2>&1; then
            tail -n 60 "$dir/$name.log" >&2
            log "fuzz_$name failed; the input is in $dir/artifacts/ (add it to the corpus once fixed)"
            status=1
        fi
    done
    return $status
}

jobs=$(nproc)

case "${1:-}" in
view)
    shift
    install_missing
    build build/release -DCMAKE_BUILD_TYPE=Release | grep -v '^\[' || true
    if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
        exec build/release/app/cliphud view "$@"
    fi
    out=out/quickstart
    log "no display found (DISPLAY is not set): rendering the default view headless instead"
    build/release/app/cliphud render --out "$out" --frames 1 "$@"
    log "open $(pwd)/$out/frame_00000.png to see it"
    ;;
test)
    install_missing
    install_node_tools
    build build/release -DCMAKE_BUILD_TYPE=Release | grep -v '^\[' || true
    build build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLIPHUD_SANITIZE=ON | grep -v '^\[' || true
    status=0
    log "tests, Release build"
    ctest --test-dir build/release -j"$jobs" --output-on-failure || status=1
    log "tests, AddressSanitizer + UndefinedBehaviorSanitizer build"
    # keep_libraries_loaded: see tests/support/keep_libraries_loaded.c (no false leak reports).
    # LD_PRELOAD splits at spaces and colons, and every process of the run loads it, those a
    # test runs as another user too: so the library is loaded from a copy on a path without
    # either, that anyone may read, wherever the checkout lies and whatever its parents allow.
    preload=$(mktemp -d /tmp/cliphud-asan.XXXXXX)
    trap 'rm -rf "$preload"' EXIT
    chmod 755 "$preload"
    install -m 644 build/asan/tests/libkeep_libraries_loaded.so "$preload/"
    # The suppressions travel the same way: sanitizer options split at spaces and colons too.
    install -m 644 tests/lsan_mesa.supp "$preload/"
    # intercept_tls_get_addr=0: GCC 12's runtime takes some of glibc 2.36's dynamic TLS blocks
    # for those of glibc 2.19 and records ranges that do not exist ("DTLS 12 at 0x2368-..."),
    # and its leak scan then segfaults (google/sanitizers#1322). The blocks are heap memory that
    # the thread's TLS reaches, so the scan still sees what they point to (the suite runs
    # without a leak report with it).
    asan_ctest() {
        LD_PRELOAD=$preload/libkeep_libraries_loaded.so \
            LSAN_OPTIONS=suppressions=$preload/lsan_mesa.supp \
            ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:verify_asan_link_order=0:intercept_tls_get_addr=0 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
            ctest --test-dir build/asan -j"$jobs" --output-on-failure "$@"
    }
    # LeakSanitizer's tracer can also segfault at exit after a test passed for other reasons
    # (google/sanitizers#1353): that is the leak check failing to run, not the test failing.
    # Such tests run once more; where the tracer crashes again, the run says that their leak
    # check could not be made (ASan and UBSan did check them). Any other failure, a leak report
    # included, stands.
    if ! asan_ctest -LE benchmark; then
        if crashed=$(python3 scripts/lsan_tracer_crashes.py build/asan/Testing/Temporary); then
            log "LeakSanitizer's tracer crashed at exit after these passed; running them again:"
            printf '  %s\n' $crashed >&2
            if ! asan_ctest --rerun-failed; then
                if crashed=$(python3 scripts/lsan_tracer_crashes.py build/asan/Testing/Temporary); then
                    log "warning: no leak check for these: LeakSanitizer's tracer crashed at exit again:"
                    printf '  %s\n' $crashed >&2
                else
                    status=1
                fi
            fi
        else
            status=1
        fi
    fi
    log "fuzzing (libFuzzer + ASan/UBSan, clang)"
    fuzz "${CLIPHUD_FUZZ_SECONDS:-40}" "${CLIPHUD_FUZZ_SEED:-1}" || status=1
    exit $status
    ;;
install)
    install_missing
    install_node_tools
    ;;
fuzz)
    install_missing
    fuzz "${2:-300}" "${CLIPHUD_FUZZ_SEED:-0}"
    ;;
*)
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
