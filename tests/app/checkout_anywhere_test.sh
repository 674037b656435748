#!/bin/sh
# cliphud run from a copy in a folder only its owner may enter (mktemp -d makes it 0700, as a
# home folder often is) whose path has a space, on files beside it: it works, and what it says
# about a broken file is one line naming the file as given.
set -eu
cliphud=$1
route=$2
top=$(mktemp -d)
trap 'rm -rf "$top"' EXIT
here="$top/my checkout"
mkdir "$here"
cp "$cliphud" "$here/cliphud"
cp "$route" "$here/my route.json"
cd "$here"

./cliphud render --frames 1 --size 32x18 --path "$here/my route.json" --out "$here/out frames" \
    2>"$here/err"
test -s "$here/out frames/frame_00000.png" || { cat "$here/err"; echo "no frame written"; exit 1; }

printf '{\n  "keys": [}\n' >"$here/bad route.json"
rc=0
./cliphud render --frames 1 --size 32x18 --path "bad route.json" --out "$here/o" 2>"$here/err" || rc=$?
expected='cliphud: error: bad route.json: not valid JSON at line 2, column 12: expected a value (an object, array, string, number, true, false or null), found '"'}'"
if [ "$rc" -ne 3 ] || [ "$(cat "$here/err")" != "$expected" ]; then
    echo "exit $rc, stderr:"
    cat "$here/err"
    echo "expected exit 3 and: $expected"
    exit 1
fi
echo ok
