#!/usr/bin/env python3
"""scripts/lsan_tracer_crashes.py runs again only a test whose body passed and whose process
then lost LeakSanitizer's tracer; a leak, a sanitizer report or a failed test is never retried."""

import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "lsan_tracer_crashes.py")

PASSED_BODY = "[ RUN      ] {name}\n[       OK ] {name} (12 ms)\n[  PASSED  ] 1 test.\n"
TRACER_CRASH = (
    "Tracer caught signal 11: addr=0x2370 pc=0x7f4af0ce80f0 sp=0x7f4adb7a4d10\n"
    "==32115==LeakSanitizer has encountered a fatal error.\n"
    "==32115==HINT: LeakSanitizer does not work under ptrace (strace, gdb, etc)\n"
)
LEAK = (
    "==7==ERROR: LeakSanitizer: detected memory leaks\n\n"
    "Direct leak of 24 byte(s) in 1 object(s) allocated from:\n"
)


def block(index, name, output, result):
    return (
        f"{index}/9 Testing: {name}\n{index}/9 Test: {name}\n"
        f'Command: "/build/t" "--gtest_filter={name}"\nDirectory: /build\n'
        f'"{name}" start time: Dec 18 07:13 UTC\nOutput:\n'
        "----------------------------------------------------------\n"
        f"{output}<end of output>\nTest time =   1.76 sec\n"
        "----------------------------------------------------------\n"
        f'{result}\n"{name}" end time: Dec 18 07:13 UTC\n'
        "----------------------------------------------------------\n\n"
    )


def passed(index, name):
    return block(index, name, PASSED_BODY.format(name=name), "Test Passed.")


def crashed(index, name):
    return block(index, name, PASSED_BODY.format(name=name) + TRACER_CRASH, "Test Failed.")


class Classifier(unittest.TestCase):
    """Each case is a ctest Testing/Temporary folder: the log of every test and the failed list."""

    def run_on(self, log, failed):
        with tempfile.TemporaryDirectory() as folder:
            with open(os.path.join(folder, "LastTest.log"), "w") as f:
                f.write("Start testing: Dec 18 07:13 UTC\n" + "-" * 58 + "\n" + log)
            if failed is not None:
                with open(os.path.join(folder, "LastTestsFailed.log"), "w") as f:
                    f.write("".join(f"{i + 1}:{name}\n" for i, name in enumerate(failed)))
            return subprocess.run([sys.executable, SCRIPT, folder], capture_output=True,
                                  text=True)

    def test_tracer_crashes_after_passing_bodies_are_named_for_a_second_run(self):
        log = passed(1, "A.Fine") + crashed(2, "B.Crashed") + crashed(3, "C.Too")
        r = self.run_on(log, ["B.Crashed", "C.Too"])
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stdout.split(), ["B.Crashed", "C.Too"])

    def test_tests_that_passed_with_a_reason_are_not_failures(self):
        # ctest's result line for a skipped test, or one whose output must match, is not
        # "Test Passed."; only LastTestsFailed.log says which failed.
        skipped = block(2, "D.Skipped", "[  SKIPPED ] D.Skipped\n",
                        "Test Pass Reason:\nSkip regular expression found in output.")
        required = block(3, "soak_detects_leak", "live textures grew after warm-up\n",
                         "Test Pass Reason:\nRequired regular expression found.")
        r = self.run_on(crashed(1, "A.Crashed") + skipped + required, ["A.Crashed"])
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stdout.split(), ["A.Crashed"])

    def test_a_real_leak_beside_a_tracer_crash_is_not_retried(self):
        leaked = block(2, "B.Leaks", PASSED_BODY.format(name="B.Leaks") + LEAK, "Test Failed.")
        r = self.run_on(crashed(1, "A.Crashed") + leaked, ["A.Crashed", "B.Leaks"])
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stdout, "")

    def test_a_failed_assertion_followed_by_a_tracer_crash_is_not_retried(self):
        body = "[ RUN      ] A.X\n[  FAILED  ] A.X (3 ms)\n" + TRACER_CRASH
        r = self.run_on(block(1, "A.X", body, "Test Failed."), ["A.X"])
        self.assertEqual(r.returncode, 1)

    def test_a_tracer_crash_before_the_body_passed_is_not_retried(self):
        body = "[ RUN      ] A.X\n" + TRACER_CRASH
        r = self.run_on(block(1, "A.X", body, "Test Failed."), ["A.X"])
        self.assertEqual(r.returncode, 1)

    def test_a_sanitizer_report_is_not_retried(self):
        body = PASSED_BODY.format(name="A.X") + "t.cpp:3:5: runtime error: signed overflow\n"
        r = self.run_on(block(1, "A.X", body + TRACER_CRASH, "Test Failed."), ["A.X"])
        self.assertEqual(r.returncode, 1)

    def test_a_failed_test_without_output_in_the_log_is_not_retried(self):
        r = self.run_on(crashed(1, "A.Crashed"), ["A.Crashed", "B.NotRun"])
        self.assertEqual(r.returncode, 1)

    def test_nothing_failed_means_nothing_to_retry(self):
        self.assertEqual(self.run_on(passed(1, "A.Fine"), None).returncode, 2)
        self.assertEqual(self.run_on(passed(1, "A.Fine"), []).returncode, 2)

    def test_an_unreadable_log_is_one_line(self):
        with tempfile.TemporaryDirectory() as folder:
            with open(os.path.join(folder, "LastTestsFailed.log"), "w") as f:
                f.write("1:A.X\n")
            r = subprocess.run([sys.executable, SCRIPT, folder], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)
        self.assertIn("LastTest.log", r.stderr)


if __name__ == "__main__":
    unittest.main()
