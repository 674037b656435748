#!/usr/bin/env python3
"""Tell LeakSanitizer's own crash at exit from a test that failed.

LeakSanitizer stops every thread with a tracer before it scans for leaks; now and then that
tracer segfaults ("Tracer caught signal 11", google/sanitizers#1353), after the test has
passed and before any leak is looked for. That says nothing about the code under test.

Reads ctest's Testing/Temporary folder (LastTestsFailed.log for which tests failed, LastTest.log
for what each printed) and exits 0 when every failed test is such a crash after a passing body
(printing their names), 1 when any failed test failed in another way or printed nothing that
can be found, 2 when nothing failed or the folder cannot be read. dev.sh runs the tests of
exit 0 once more; a leak, a sanitizer report or a failed assertion is never run again.
"""

import os
import re
import sys

TRACER = "Tracer caught signal"
FATAL = "LeakSanitizer has encountered a fatal error"
BODY_PASSED = re.compile(r"^\[  PASSED  \] ", re.M)
# Anything a sanitizer or a failed assertion prints: a crash of the tracer must come alone.
OTHER_FAILURE = re.compile(
    r"ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer)"
    r"|runtime error:|^\[  FAILED  \] ",
    re.M,
)
BLOCK = re.compile(
    r"^\d+/\d+ Testing: (?P<name>.+?)\n.*?^Output:\n-+\n(?P<output>.*?)^<end of output>\n",
    re.M | re.S,
)


def outputs(log):
    """Each test's output in LastTest.log, by name."""
    return {block.group("name"): block.group("output") for block in BLOCK.finditer(log)}


def failed_names(failed_log):
    """The names in LastTestsFailed.log, whose lines are NUMBER:NAME."""
    return [line.split(":", 1)[1] for line in failed_log.splitlines() if ":" in line]


def classify(failed, printed):
    """Returns (tracer_crashes, other_failures): the failed tests of each kind."""
    crashes, others = [], []
    for name in failed:
        output = printed.get(name, "")
        crashed = TRACER in output and FATAL in output and BODY_PASSED.search(output)
        if crashed and not OTHER_FAILURE.search(output):
            crashes.append(name)
        else:
            others.append(name)
    return crashes, others


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def main(argv):
    if len(argv) != 2:
        print("usage: lsan_tracer_crashes.py BUILD/Testing/Temporary", file=sys.stderr)
        return 2
    folder = argv[1]
    try:
        failed_log = read(os.path.join(folder, "LastTestsFailed.log"))
    except FileNotFoundError:
        return 2  # ctest writes no list when nothing failed
    try:
        log = read(os.path.join(folder, "LastTest.log"))
    except OSError as e:
        print(f"lsan_tracer_crashes: cannot read {e.filename}: {e.strerror}", file=sys.stderr)
        return 2
    crashes, others = classify(failed_names(failed_log), outputs(log))
    if others:
        return 1
    if not crashes:
        return 2
    print("\n".join(crashes))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
