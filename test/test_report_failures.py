#!/usr/bin/env python3
"""test/report_failures.py: from a folder of JUnit files it prints each failed and erroneous test case with the end
of its message, and nothing when all passed. Writes a JUnit report to the path given as first argument."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosunit

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "report_failures.py")

PASSED = """<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="0" failures="0" tests="1"><testcase classname="a.B" name="test_fine" time="0.1"/></testsuite>
"""
FAILED = """<?xml version="1.0" encoding="utf-8"?>
<testsuite errors="1" failures="1" tests="3">
  <testcase classname="__main__.Namespaces" name="test_fine" time="0.1"/>
  <testcase classname="__main__.Namespaces" name="test_frames" time="30.2">
    <failure message="AssertionError" type="AssertionError">Traceback (most recent call last):
  File "test_namespaces.py", line 70, in test_frames
    self.assertTrue(anchored)
AssertionError: no anchored body of robot2 on /tf_static</failure>
  </testcase>
  <testcase classname="__main__.Namespaces" name="test_plan" time="1.0"><error message="KeyError: 'robot1'"/></testcase>
</testsuite>
"""


class ReportFailures(unittest.TestCase):
    def setUp(self):
        self.results = tempfile.mkdtemp(prefix="report_failures_")
        os.makedirs(os.path.join(self.results, "pkg"))

    def tearDown(self):
        shutil.rmtree(self.results, ignore_errors=True)

    def write(self, name, text):
        with open(os.path.join(self.results, "pkg", name), "w") as f:
            f.write(text)

    def report(self, *extra):
        run = subprocess.run([sys.executable, SCRIPT, self.results] + list(extra), capture_output=True, text=True,
                             timeout=30)
        self.assertEqual(run.returncode, 0, run.stderr)
        return run.stdout

    def test_all_passed_prints_nothing(self):
        self.write("rosunit-fine.xml", PASSED)
        self.assertEqual(self.report(), "")

    def test_each_failure_and_error_with_the_end_of_its_message(self):
        self.write("rosunit-fine.xml", PASSED)
        self.write("rosunit-namespaces.xml", FAILED)
        lines = self.report("--lines", "2").splitlines()
        self.assertEqual(lines, [
            "FAILURE: pkg/rosunit-namespaces.xml __main__.Namespaces.test_frames",
            "        self.assertTrue(anchored)",
            "    AssertionError: no anchored body of robot2 on /tf_static",
            "ERROR: pkg/rosunit-namespaces.xml __main__.Namespaces.test_plan",
            "    KeyError: 'robot1'"])

    def test_an_unreadable_file_is_named(self):
        self.write("gtest-cut.xml", "<testsuite><testcase")
        self.assertIn("UNREADABLE: pkg/gtest-cut.xml", self.report())


if __name__ == "__main__":
    rosunit.unitrun("ontological_planner", "report_failures", ReportFailures,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
