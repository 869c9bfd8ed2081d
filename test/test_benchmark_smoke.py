#!/usr/bin/env python3
"""CI smoke run of the benchmark suite: one scene, one planner, two seeds, short limit. Checks that the OMPL
benchmark log is written, and the database in ompl_benchmark_statistics' schema with every run and the
knowledge fields. Writes a JUnit report to the path given as first argument."""
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


class BenchmarkSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="benchmark_smoke_")
        cls.suite = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "benchmark_suite"),
                                  "--scenes", "paper_room", "--planners", "KPIECE1", "--seeds", "2",
                                  "--time-limit", "2", "--out", cls.out], capture_output=True, text=True, timeout=600)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_suite_exits_cleanly(self):
        self.assertEqual(self.suite.returncode, 0, self.suite.stderr)

    def test_ompl_log_and_database_hold_every_run(self):
        with open(os.path.join(self.out, "paper_room.log")) as log:
            self.assertEqual(log.read().count("\n.\n"), 2, "a block per planner configuration")
        database = sqlite3.connect(os.path.join(self.out, "benchmark.db"))
        planners = sorted(n for (n,) in database.execute("SELECT name FROM plannerConfigs"))
        self.assertEqual(planners, ["control_KPIECE1_baseline", "control_KPIECE1_knowledge"])
        rows = database.execute("SELECT p.name, r.time, r.solved, r.reasoner_queries FROM runs r "
                                "JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
        self.assertEqual(len(rows), 4)
        for name, time, solved, queries in rows:
            self.assertGreater(time, 0.0)
            self.assertEqual(queries > 0, name.endswith("knowledge"), name)
        (experiment, runcount), = database.execute("SELECT name, runcount FROM experiments").fetchall()
        self.assertEqual((experiment, runcount), ("paper_room", 2))

    def test_summary_lists_the_scene(self):
        with open(os.path.join(self.out, "summary.md")) as f:
            self.assertIn("| paper_room | KPIECE1 | 2 |", f.read())

    def test_resumes_without_rerunning(self):
        again = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "benchmark_suite"), "--scenes",
                                "paper_room", "--planners", "KPIECE1", "--seeds", "2", "--time-limit", "2",
                                "--out", self.out], capture_output=True, text=True, timeout=600)
        self.assertIn("0 runs to do, 4 already done", again.stderr)


if __name__ == "__main__":
    # rosunit writes the JUnit report catkin_test_results reads (the path is the first argument)
    rosunit.unitrun("ontological_planner", "benchmark_smoke", BenchmarkSmoke,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
