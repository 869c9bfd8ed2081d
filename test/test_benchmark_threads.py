#!/usr/bin/env python3
"""scripts/benchmark_threads: a run of one seed writes a journal per core (one thread pinned to it) and one of two
threads; its report compares each seed's faster and slower core with two threads (journals written here, so the
figures are known). Writes a JUnit report to the path given as first argument."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


class BenchmarkThreads(unittest.TestCase):
    SCRIPT = os.path.join(ROOT, "scripts", "benchmark_threads")

    def setUp(self):
        self.out = tempfile.mkdtemp(prefix="benchmark_threads_")

    def tearDown(self):
        shutil.rmtree(self.out, ignore_errors=True)

    def journal(self, name, runs):
        os.makedirs(os.path.join(self.out, name))
        with open(os.path.join(self.out, name, "runs.jsonl"), "w") as f:
            for scene, planner, mode, seed, time, solved in runs:
                f.write(json.dumps({"scene": scene, "planner": planner, "mode": mode, "seed": seed, "time": time,
                                    "solved": solved, "graph_states": 10 * seed}) + "\n")

    def report(self, *extra):
        return subprocess.run([sys.executable, self.SCRIPT, "--report", "--seeds", "3", "--out", self.out] +
                              list(extra), capture_output=True, text=True, timeout=60)

    def test_report_takes_each_seeds_faster_and_slower_core(self):
        # chain_2 RRT baseline, per seed (core 0, core 1): (0.2, 0.3), (0.4, 0.2), (0.3, unsolved: the limit 10 s)
        # mean 0.25, 0.3, 5.15 -> median 0.3; faster 0.2, 0.2, 0.3 -> 0.2; slower 0.3, 0.4, 10 -> 0.4; two threads 0.12
        row = ("chain_2", "RRT", "baseline")
        guided = ("chain_2", "RRT", "knowledge")
        self.journal("T1_cpu0", [row + (1, 0.2, True), row + (2, 0.4, True), row + (3, 0.3, True),
                                 guided + (1, 0.05, True)])
        self.journal("T1_cpu1", [row + (1, 0.3, True), row + (2, 0.2, True), row + (3, 0.9, False),
                                 guided + (1, 0.06, True)])
        self.journal("T2", [row + (1, 0.1, True), row + (2, 0.12, True), row + (3, 0.2, True),
                            guided + (1, 0.04, True), row + (4, 0.01, True)])  # seed 4: no 1-thread runs
        result = self.report()
        self.assertEqual(result.returncode, 0, result.stderr)
        # the interval of a row's speed-up: from its seeds drawn again; one seed's is its speed-up alone
        baseline = re.search(r"\| chain_2 \| RRT \| baseline \| 3 \| 0\.300 \(0\.200 / 0\.400\) \| 0\.120 \| "
                             r"2\.50x \(1\.67x / 3\.33x\) \(met\) \| ([0-9.]+)x-([0-9.]+)x \| 20 / 20 \|", result.stdout)
        self.assertIsNotNone(baseline, result.stdout)
        low, high = float(baseline.group(1)), float(baseline.group(2))
        self.assertLessEqual(low, 2.5)
        self.assertGreaterEqual(high, 2.5)
        self.assertLess(low, high, "three seeds of different speed-ups (2.5, 2.5, 25.75) give an interval")
        self.assertIn("| chain_2 | RRT | knowledge | 1 | 0.055 (0.050 / 0.060) | 0.040 | 1.38x (1.25x / 1.50x) | "
                      "1.38x-1.38x | 10 / 10 |", result.stdout)
        self.assertIn("exceeds 0.1 s: 1; 2 threads at least 1.7x faster on 1 of them (against each seed's mean of "
                      "the cores; against its faster core on 0, its slower on 1)", result.stdout)
        # the slower over the faster core per seed: 1.5, 2, 33 -> median 2
        self.assertIn("took 2.00 times as long as its faster", result.stdout)
        self.assertIn("two threads can be at most 1.50x as fast", result.stdout)

    def test_a_short_row_within_its_interval_is_counted_as_such(self):
        # weak_push EST baseline: seeds 1-3 at 1.5x, seed 4 at 3x; weak_push PDST baseline: every seed at 1.5x
        noisy = ("weak_push", "EST", "baseline")
        steady = ("weak_push", "PDST", "baseline")
        one = [noisy + (s, 0.3, True) for s in range(1, 5)] + [steady + (s, 0.3, True) for s in range(1, 5)]
        self.journal("T1_cpu0", one)
        self.journal("T1_cpu1", one)
        self.journal("T2", [noisy + (s, 0.2, True) for s in range(1, 4)] + [noisy + (4, 0.1, True)] +
                     [steady + (s, 0.2, True) for s in range(1, 5)])
        result = self.report("--seeds", "4")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("| weak_push | PDST | baseline | 4 | 0.300 (0.300 / 0.300) | 0.200 | 1.50x (1.50x / 1.50x) "
                      "(short) | 1.50x-1.50x |", result.stdout)
        self.assertRegex(result.stdout, r"\| weak_push \| EST \| baseline \| 4 \| [^|]+ \| 0\.200 \| 1\.50x "
                                        r"\(1\.50x / 1\.50x\) \(short\) \| 1\.50x-(1\.[7-9]\d|2\.\d\d|3\.00)x \|")
        self.assertIn("on 0 of them (against each seed's mean of the cores; against its faster core on 0, its "
                      "slower on 0); of the 2 short, 1 hold 1.7x within their 90 % interval.", result.stdout)

    def test_report_without_journals_names_the_folder(self):
        result = self.report()
        self.assertEqual(result.returncode, 2)
        self.assertIn(self.out, result.stderr)

    def test_a_run_writes_a_journal_per_core_and_one_of_two_threads(self):
        result = subprocess.run([sys.executable, self.SCRIPT, "--scenes", "paper_room", "--planners", "KPIECE1",
                                 "--seeds", "1", "--time-limit", "2", "--parallel-modes", "auto", "--out", self.out],
                                capture_output=True, text=True, timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        cores = sorted(os.sched_getaffinity(0))
        self.assertEqual(sorted(os.listdir(self.out)), sorted(["T1_cpu%d" % c for c in cores] + ["T2"]))
        for core in cores:
            with open(os.path.join(self.out, "T1_cpu%d" % core, "runs.jsonl")) as f:
                runs = [json.loads(line) for line in f]
            self.assertEqual(sorted(r["mode"] for r in runs), ["baseline", "knowledge"])
            self.assertEqual({(r["cpu"], r["threads"]) for r in runs}, {(core, 1)})
        with open(os.path.join(self.out, "T2", "runs.jsonl")) as f:
            self.assertEqual({json.loads(line)["threads"] for line in f}, {2})


if __name__ == "__main__":
    # rosunit writes the JUnit report catkin_test_results reads (the path is the first argument)
    rosunit.unitrun("ontological_planner", "benchmark_threads", BenchmarkThreads,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
