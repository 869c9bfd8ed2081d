#!/usr/bin/env python3
"""rostest: 3,000 grammar-fuzzed queries (ontological_planner.query_fuzz) against the reasoner node.

Asserts that the node never dies, that no call is answered later than the time limit + 1 s, and that
no query changed what the reasoner answers (the world, the configuration). Prints the counts and
the node's resident memory; the memory target is measured by the soak of `make benchmark`.
"""
import subprocess
import unittest

import rospkg
import rospy
import rostest

from ontological_planner.query_fuzz import FuzzRun, resident_kb

QUERIES = 3000


class ReasonerFuzz(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reasoner_fuzz")
        scene = rospkg.RosPack().get_path("ontological_planner") + "/scenes/paper_room/scene.yaml"
        subprocess.run(["rosrun", "ontological_planner", "formulate_ontology", "_scene:=" + scene,
                        "_wait_timeout:=30"], check=True, stdout=subprocess.DEVNULL)

    def test_fuzz_neither_kills_nor_hangs_nor_rewrites(self):
        limit = rospy.get_param("/reasoner/query_time_limit")
        run = FuzzRun("/reasoner", seed=7)
        self.assertEqual(run.time_limit, limit)
        occupants = run.goal_occupants()
        self.assertEqual(occupants, ["car"])
        rss_before = resident_kb(run.pid)
        alive = run.run(QUERIES)
        rss_after = resident_kb(run.pid) if alive else 0
        print("fuzz: %s, slowest %.2f s, RSS %d -> %d kB" % (run.counts, run.slowest[0], rss_before, rss_after))
        self.assertTrue(alive, "the reasoner died at %r" % run.crash)
        self.assertEqual(run.counts["hangs"], 0, "\n".join(run.hang_examples))
        self.assertEqual(run.goal_occupants(), occupants, "a query changed the world")
        self.assertEqual(rospy.get_param("/reasoner/query_time_limit"), limit)
        # every kind of answer was exercised
        for kind in ("answered", "refused", "failed"):
            self.assertGreater(run.counts[kind], 0, kind)
        self.assertTrue(run.limit_holds(), "a query reconfigured the time limit")


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "reasoner_fuzz", ReasonerFuzz)
