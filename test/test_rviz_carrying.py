#!/usr/bin/env python3
"""rostest: the planner's rviz output for a plan that carries a body (test/rviz_carrying.test, scene niche)."""
import os
import sys
import time
import unittest

import rospy
import rostest
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_rviz_output import Recorder, by_ns, rviz_warnings  # noqa: E402  (the rules rviz applies, one copy)

from ontological_planner.srv import Plan  # noqa: E402

NICHE_MOUTH_X = 1.6  # the niche runs east from here, 0.66 m wide around y = 0.6


class RvizCarrying(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz_carrying")
        cls.scene = Recorder("/planner/scene_markers", MarkerArray)
        rospy.wait_for_service("/planner/plan", timeout=60)
        assert cls.scene.wait(1), "no scene markers before the first plan"
        cls.before_plan = cls.scene.messages[-1][1]
        cls.plan_start = time.monotonic()
        plan = rospy.ServiceProxy("/planner/plan", Plan)
        for seed in (1, 2, 4):  # the knowledge-guided KPIECE1 solves 10 of 10 seeds on this machine
            cls.response = plan(scene="", planner="KPIECE1", time_limit=10.0, seed=seed, use_knowledge=True)
            if cls.response.success:
                break
        replay = (cls.response.robot_path.poses[-1].header.stamp - cls.response.robot_path.header.stamp).to_sec()
        time.sleep(replay + 1.5)

    def test_grasp_regions_are_drawn_with_their_validity(self):
        labels = by_ns(self.before_plan, "grasp_region_labels")
        regions = by_ns(self.before_plan, "grasp_regions")
        self.assertEqual(sorted(m.text for m in labels.values()),
                         ["grasp crate_1_nx", "grasp crate_1_ny", "grasp crate_1_px", "grasp crate_1_py"])
        valid = sorted(labels[i].text for i, m in regions.items() if m.color.g > m.color.r)
        self.assertEqual(valid, ["grasp crate_1_nx"], "only the face towards the mouth has room for the robot")

    def test_place_regions_lie_outside_the_niche(self):
        cells = by_ns(self.before_plan, "place_regions")[0]
        self.assertGreater(len(cells.points), 50)
        for p in cells.points:
            self.assertFalse(p.x > NICHE_MOUTH_X - 0.1 and abs(p.y - 0.6) < 0.5, (p.x, p.y))

    def test_the_carried_crate_is_drawn_held(self):
        self.assertTrue(self.response.success, self.response.message)
        held = [a for a in self.scene.since(self.plan_start)
                if any(m.text == "crate_1 (held)" for m in by_ns(a, "body_labels").values())]
        self.assertGreater(len(held), 5, "the replay shows the crate held while it is carried")
        crate = [m for m in by_ns(held[0], "body_labels").values() if m.text == "crate_1 (held)"][0]
        crate_body = by_ns(held[0], "bodies")[crate.id]
        self.assertGreater(crate_body.color.r, crate_body.color.g)  # the held colour, not the movable blue
        last = by_ns(held[-1], "bodies")[crate.id]
        self.assertLess(last.pose.position.x, crate_body.pose.position.x - 0.3, "carried out of the niche")

    def test_no_marker_puts_a_display_in_warning(self):
        checked = 0
        for array in self.scene.since(0.0):
            for marker in array.markers:
                self.assertEqual(rviz_warnings(marker), [], "%s/%d" % (marker.ns, marker.id))
                checked += 1
        self.assertGreater(checked, 100)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "rviz_carrying", RvizCarrying)
