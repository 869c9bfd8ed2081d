#!/usr/bin/env python3
"""rostest: faults and shutdown of the two nodes, each started here as its own process.

- SIGINT or SIGTERM stops the reasoner within 1 s, exit 0, also in the middle of a query (which is
  answered with an error);
- a reasoner killed during a plan is reported by the planner within 2 s, in both modes, as such;
- SIGINT or SIGTERM stops the planner within 1 s in the middle of a plan, whose request is answered;
- a request to a planner whose reasoner is already gone is refused at once, naming the reasoner.
The planner plans in test/scenes/faults/walled_in, where the robot is walled in: every plan runs to
its time limit unless something stops it.
"""
import os
import signal
import subprocess
import threading
import time
import unittest

import rospkg
import rospy
import rostest

from ontological_planner.srv import DetermineGoalRegion, LoadScene, ObjectClassification, Plan, PrologQuery

PACKAGE = rospkg.RosPack().get_path("ontological_planner")


def start_reasoner(name, time_limit):
    process = subprocess.Popen(
        ["rosrun", "ontological_planner", "reasoner_node", "__name:=" + name,
         "_module_dir:=%s/reasoner" % PACKAGE, "_scene:=%s/scenes/paper_room/scene.yaml" % PACKAGE,
         "_query_time_limit:=%s" % time_limit],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rospy.wait_for_service("/%s/load_scene" % name, timeout=60)  # the last service the node advertises
    return process


def start_planner(name, reasoner):
    process = subprocess.Popen(
        ["rosrun", "ontological_planner", "planner_node", "__name:=" + name, "_reasoner:=/" + reasoner,
         "_scenes_dir:=%s/test/scenes/faults" % PACKAGE, "_default_scene:=walled_in", "_replay:=false",
         "_reasoner_check_period:=0.5"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rospy.wait_for_service("/%s/plan" % name, timeout=60)
    return process


def exit_seconds(process, sig):
    start = time.monotonic()
    process.send_signal(sig)
    code = process.wait(timeout=30)
    return time.monotonic() - start, code


class InBackground:
    """Calls a service in a thread; result() waits for it and gives (response or exception, seconds)."""

    def __init__(self, call):
        self.start = time.monotonic()
        self.outcome = None
        self.seconds = None
        self.thread = threading.Thread(target=self.run, args=(call,))
        self.thread.start()

    def run(self, call):
        try:
            self.outcome = call()
        except Exception as e:  # the test looks at what came back
            self.outcome = e
        self.seconds = time.monotonic() - self.start

    def result(self, timeout=60):
        self.thread.join(timeout)
        return self.outcome, self.seconds


class NodeFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_faults")

    def test_reasoner_stops_within_a_second_on_each_signal(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            reasoner = start_reasoner("idle_reasoner", 1.0)
            seconds, code = exit_seconds(reasoner, sig)
            print("idle reasoner: exit %d %.2f s after signal %d" % (code, seconds, sig))
            self.assertLess(seconds, 1.0, "signal %d" % sig)
            self.assertEqual(code, 0, "signal %d" % sig)

    def test_reasoner_answers_right_after_start(self):
        # the scene's initial world is read at start: no ~update_world (or formulate_ontology) needed
        reasoner = start_reasoner("fresh_reasoner", 1.0)
        occupants = rospy.ServiceProxy("/fresh_reasoner/determine_goal_region", DetermineGoalRegion)(object="")
        self.assertTrue(occupants.ok, occupants.message)
        self.assertEqual(occupants.objects, ["car"])
        # another scene with its world, through ~load_scene
        corridor = "%s/scenes/corridor/scene.yaml" % PACKAGE
        loaded = rospy.ServiceProxy("/fresh_reasoner/load_scene", LoadScene)(scene_file=corridor, owl_file="")
        self.assertTrue(loaded.ok, loaded.message)
        self.assertEqual(loaded.scene, "corridor")
        fixed = rospy.ServiceProxy("/fresh_reasoner/object_classification", ObjectClassification)(
            object="wall_east", object_type="", manip_type="")
        self.assertEqual([c.object_type for c in fixed.solutions], ["fixed"])
        # OWL only: the world is forgotten, and the message says which service sets it
        owl_only = rospy.ServiceProxy("/fresh_reasoner/load_scene", LoadScene)(
            scene_file="", owl_file="%s/scenes/paper_room/paper_room.owl" % PACKAGE)
        self.assertTrue(owl_only.ok, owl_only.message)
        missing = rospy.ServiceProxy("/fresh_reasoner/determine_goal_region", DetermineGoalRegion)(object="")
        self.assertFalse(missing.ok)
        self.assertIn("update_world", missing.message)
        broken = rospy.ServiceProxy("/fresh_reasoner/load_scene", LoadScene)(
            scene_file="%s/test/scenes/bad/nan_pose.yaml" % PACKAGE, owl_file="")
        self.assertFalse(broken.ok)
        self.assertIn("nan_pose.yaml", broken.message)
        exit_seconds(reasoner, signal.SIGINT)

    def test_reasoner_interrupts_a_query_and_answers_it(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            reasoner = start_reasoner("busy_reasoner", 30.0)  # the loop below would run 30 s
            query = rospy.ServiceProxy("/busy_reasoner/query", PrologQuery)
            pending = InBackground(lambda: query(mode=0, id="loop", query="catch((repeat, fail), _, true)"))
            time.sleep(0.5)
            seconds, code = exit_seconds(reasoner, sig)
            answer, _ = pending.result()
            print("busy reasoner: exit %d %.2f s after signal %d, the query answered %r" % (code, seconds, sig, answer))
            self.assertLess(seconds, 1.0)
            self.assertEqual(code, 0)
            self.assertFalse(answer.ok, answer)
            self.assertIn("shutting down", answer.message)

    def plan_in_background(self, planner, knowledge):
        plan = rospy.ServiceProxy("/%s/plan" % planner, Plan)
        return InBackground(lambda: plan(scene="", planner="KPIECE1", time_limit=30.0, seed=1,
                                         use_knowledge=knowledge))

    def test_killed_reasoner_is_reported_within_two_seconds(self):
        for knowledge in (False, True):
            reasoner = start_reasoner("doomed_reasoner", 1.0)
            planner = start_planner("orphan_planner", "doomed_reasoner")
            pending = self.plan_in_background("orphan_planner", knowledge)
            time.sleep(2.0)
            reasoner.kill()
            killed = time.monotonic()
            response, _ = pending.result()
            reported = time.monotonic() - killed
            print("knowledge=%s: reasoner killed, plan answered %.2f s later: %s" % (knowledge, reported,
                                                                                   response.message))
            self.assertLess(reported, 2.0, "knowledge=%s" % knowledge)
            self.assertFalse(response.success)
            self.assertTrue("reasoner" in response.message and
                            ("gone" in response.message or "failed" in response.message), response.message)
            seconds, code = exit_seconds(planner, signal.SIGTERM)
            self.assertLess(seconds, 1.0)
            reasoner.wait()

    def test_reasoner_gone_before_the_request(self):
        reasoner = start_reasoner("vanished_reasoner", 1.0)
        planner = start_planner("lonely_planner", "vanished_reasoner")
        reasoner.send_signal(signal.SIGTERM)
        reasoner.wait(timeout=30)
        start = time.monotonic()
        response = rospy.ServiceProxy("/lonely_planner/plan", Plan)(
            scene="", planner="KPIECE1", time_limit=10.0, seed=1, use_knowledge=True)
        print("reasoner gone before the request: answered in %.2f s: %s" % (time.monotonic() - start,
                                                                          response.message))
        self.assertLess(time.monotonic() - start, 5.0)
        self.assertFalse(response.success)
        self.assertIn("vanished_reasoner", response.message)
        exit_seconds(planner, signal.SIGINT)

    def test_planner_stops_within_a_second_and_answers(self):
        reasoner = start_reasoner("steady_reasoner", 1.0)
        for sig in (signal.SIGINT, signal.SIGTERM):
            planner = start_planner("busy_planner", "steady_reasoner")
            pending = self.plan_in_background("busy_planner", False)
            time.sleep(2.0)
            seconds, code = exit_seconds(planner, sig)
            response, _ = pending.result()
            print("busy planner: exit %d %.2f s after signal %d: %s" % (code, seconds, sig, response.message))
            self.assertLess(seconds, 1.0)
            self.assertEqual(code, 0)
            self.assertFalse(response.success)
            self.assertIn("shutting down", response.message)
        reasoner.send_signal(signal.SIGINT)
        reasoner.wait()


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "node_faults", NodeFaults)
