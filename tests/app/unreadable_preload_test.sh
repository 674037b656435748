#!/bin/sh
# MissingPieces.FilesWithoutReadPermission once more, with a library preloaded from a folder
# only its owner may enter, as LD_PRELOAD names one in a checkout under a 0700 home folder: the
# test drops to nobody and must still see cliphud's one line only. Root only (exit 77 skips):
# the test drops privileges only there.
set -eu
test_app=$1
library=$2
if [ "$(id -u)" -ne 0 ]; then
    echo "not root: the test runs cliphud as the same user"
    exit 77
fi
private=$(mktemp -d /tmp/cliphud-private.XXXXXX)
trap 'rm -rf "$private"' EXIT
chmod 700 "$private"
# The hide_library does nothing unless CLIPHUD_TEST_HIDE_LIBRARY names a library.
cp "$library" "$private/libpreloaded.so"
LD_PRELOAD="$private/libpreloaded.so${LD_PRELOAD:+ $LD_PRELOAD}" \
    "$test_app" --gtest_filter=MissingPieces.FilesWithoutReadPermission
