#!/usr/bin/env python3
"""rostest: two demos in two namespaces under one master (test/namespaces.test), each planning its own scene
with its own reasoner; the command-line clients follow ROS_NAMESPACE."""
import os
import subprocess
import threading
import time
import unittest

import rospy
import rostest

from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from ontological_planner.prolog import Prolog
from ontological_planner.srv import DetermineGoalRegion, Plan

SCENES = {"robot1": ("paper_room", (1.2, 0.6)), "robot2": ("corridor", (1.9, 0.0))}


class Namespaces(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_namespaces")
        for ns in SCENES:
            rospy.wait_for_service("/%s/planner/plan" % ns, timeout=60)

    def test_each_planner_plans_its_own_scene_at_the_same_time(self):
        answers = {}

        failures = {}

        def plan(ns):
            try:
                answers[ns] = rospy.ServiceProxy("/%s/planner/plan" % ns, Plan)(
                    scene="", planner="KPIECE1", time_limit=10.0, seed=1, use_knowledge=True)
            except rospy.ServiceException as error:
                failures[ns] = str(error)

        threads = [threading.Thread(target=plan, args=(ns,)) for ns in SCENES]
        for t in threads:
            t.start()
        for t in threads:
            t.join(120)
        for ns, (scene, goal) in SCENES.items():
            self.assertIn(ns, answers, "%s: no answer to the plan request within 120 s: %s"
                          % (ns, failures.get(ns, "still waiting")))
            response = answers[ns]
            self.assertTrue(response.success, "%s: %s" % (ns, response.message))
            self.assertEqual((response.goal_x, response.goal_y), goal, ns)
            self.assertGreater(response.reasoner_queries, 0, ns)

    def test_each_reasoner_holds_its_own_scene(self):
        for ns, (scene, _) in SCENES.items():
            self.assertEqual(Prolog("/%s/reasoner" % ns).once("scene_loaded(S)"), {"S": scene})
            occupants = rospy.ServiceProxy("/%s/reasoner/determine_goal_region" % ns, DetermineGoalRegion)(object="")
            self.assertTrue(occupants.ok, occupants.message)

    def test_frames_carry_the_namespace(self):
        received = {}  # each planner latches its own /tf_static message: listen until both are in
        lock = threading.Lock()

        def on_frames(message):
            with lock:
                received.update({t.child_frame_id: t.header.frame_id for t in message.transforms})

        def frames_so_far():
            with lock:
                return dict(received)

        subscriber = rospy.Subscriber("/tf_static", TFMessage, on_frames)
        end = time.monotonic() + 60
        while time.monotonic() < end and not all(any(c.startswith(ns + "/") for c in frames_so_far())
                                                 for ns in SCENES):
            time.sleep(0.1)
        subscriber.unregister()
        frames = frames_so_far()
        for ns in SCENES:
            markers = rospy.wait_for_message("/%s/planner/scene_markers" % ns, MarkerArray, timeout=30)
            self.assertEqual({m.header.frame_id for m in markers.markers}, {ns + "/map"})
            anchored = [child for child, parent in frames.items() if child.startswith(ns + "/")]
            self.assertTrue(anchored, "no anchored body of %s on /tf_static: %s" % (ns, sorted(frames)))
            self.assertEqual({frames[child] for child in anchored}, {ns + "/map"})
        self.assertEqual([child for child in frames if "/" not in child], [], "a frame outside the namespaces")

    def test_clients_follow_ros_namespace(self):
        for ns, (scene, _) in SCENES.items():
            env = dict(os.environ, ROS_NAMESPACE=ns)
            query = subprocess.run(["rosrun", "ontological_planner", "query", "task_knowledge(R, G, F, S)"],
                                   capture_output=True, text=True, timeout=60, env=env)
            self.assertEqual(query.returncode, 0, query.stderr)
            self.assertIn("robot", query.stdout)
            plan = subprocess.run(["rosrun", "ontological_planner", "plan", "--planner", "RRT", "--seed", "2"],
                                  capture_output=True, text=True, timeout=120, env=env)
            self.assertEqual(plan.returncode, 0, plan.stdout + plan.stderr)
            self.assertIn("success True", plan.stdout)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "namespaces", Namespaces)
