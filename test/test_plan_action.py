#!/usr/bin/env python3
"""rostest: the planner node's ~plan action: the same request and answer as the ~plan service, feedback at
least twice a second, a cancel that stops planning within 0.2 s, a second goal queued with feedback saying
so, a cancelled queued goal, a full queue, and a service call refused while the action plans."""
import threading
import time
import unittest

import actionlib
import rospkg
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from ontological_planner.msg import PlanAction, PlanFeedback, PlanGoal, PlanResult
from ontological_planner.srv import Plan, PlanRequest, PlanResponse

WALLED_IN = rospkg.RosPack().get_path("ontological_planner") + "/test/scenes/faults/walled_in/scene.yaml"


def goal(scene="", planner="KPIECE1", seed=3, time_limit=10.0, knowledge=True):
    return PlanGoal(scene=scene, planner=planner, time_limit=time_limit, seed=seed, use_knowledge=knowledge)


class Watched:
    """One goal sent by its own client, with every feedback and the time it came."""

    def __init__(self, plan_goal):
        self.client = actionlib.SimpleActionClient("/planner/plan", PlanAction)
        assert self.client.wait_for_server(rospy.Duration(30)), "no /planner/plan action"
        self.feedback = []
        self.done_at = None
        self.done = threading.Event()
        self.client.send_goal(plan_goal, done_cb=self._done, feedback_cb=self._feedback)

    def _feedback(self, feedback):
        self.feedback.append((time.monotonic(), feedback))

    def _done(self, state, result):
        self.done_at = time.monotonic()
        self.done.set()

    def planning(self):
        return [f for _, f in self.feedback if f.state == "planning"]

    def wait_until(self, predicate, timeout=20.0):
        end = time.monotonic() + timeout
        while not predicate() and time.monotonic() < end:
            time.sleep(0.01)
        return predicate()

    def wait(self, timeout=60.0):
        assert self.done.wait(timeout), "no result within %s s" % timeout
        return self.client.get_state(), self.client.get_result()


class PlanActionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_plan_action")
        rospy.wait_for_service("/planner/plan", timeout=60)
        cls.service = rospy.ServiceProxy("/planner/plan", Plan)

    def test_goal_and_result_have_the_fields_of_the_service(self):
        self.assertEqual(PlanGoal._md5sum, PlanRequest._md5sum)
        self.assertEqual(PlanResult._md5sum, PlanResponse._md5sum)
        self.assertEqual(PlanGoal.__slots__, PlanRequest.__slots__)
        self.assertEqual(PlanResult.__slots__, PlanResponse.__slots__)

    def test_the_result_is_what_the_service_answers(self):
        answered = self.service(PlanRequest(scene="", planner="KPIECE1", time_limit=10.0, seed=3, use_knowledge=True))
        watched = Watched(goal(seed=3))
        state, result = watched.wait()
        self.assertTrue(answered.success, answered.message)
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.tree_states, answered.tree_states)  # the same seed grows the same tree
        self.assertEqual(len(result.robot_path.poses), len(answered.robot_path.poses))
        self.assertEqual(result.robot_path.poses[-1].pose, answered.robot_path.poses[-1].pose)
        self.assertEqual(result.body_names, answered.body_names)

    def test_feedback_comes_at_least_twice_a_second(self):
        watched = Watched(goal(scene=WALLED_IN, time_limit=2.0))
        state, result = watched.wait()
        self.assertEqual(state, GoalStatus.ABORTED, result.message)
        self.assertIn("no exact solution", result.message)
        times = [t for t, f in watched.feedback if f.state == "planning"]
        self.assertGreaterEqual(len(times), 4, "%d feedback messages in 2 s of planning" % len(times))
        gaps = [b - a for a, b in zip(times, times[1:])]
        self.assertLessEqual(max(gaps), 0.5, "feedback gaps %s" % gaps)
        planning = watched.planning()
        elapsed = [f.elapsed for f in planning]
        self.assertEqual(elapsed, sorted(elapsed))
        self.assertLessEqual(elapsed[-1], 2.2)
        states = [f.tree_states for f in planning]
        self.assertEqual(states, sorted(states))
        self.assertGreater(states[-1], 10)
        distances = [f.best_goal_distance for f in planning if f.best_goal_distance >= 0]
        self.assertTrue(distances)
        self.assertEqual(distances, sorted(distances, reverse=True))  # the best so far only gets better
        # the car on the goal of walled_in: the guidance leads to one of its push regions
        self.assertTrue(planning[-1].manipulation_step.startswith("push 'car' from car_"), planning[-1])

    def test_a_cancel_stops_the_plan_within_0_2_s(self):
        watched = Watched(goal(scene=WALLED_IN, time_limit=30.0))
        self.assertTrue(watched.wait_until(lambda: len(watched.planning()) >= 2))
        cancelled_at = time.monotonic()
        watched.client.cancel_goal()
        state, result = watched.wait(5.0)
        took = watched.done_at - cancelled_at
        self.assertEqual(state, GoalStatus.PREEMPTED, result.message)
        self.assertIn("cancelled by the client", result.message)
        self.assertLess(result.planning_time, 5.0)
        self.assertLessEqual(took, 0.2, "the result came %.3f s after the cancel" % took)
        rospy.loginfo("cancel to result: %.3f s", took)

    def test_a_second_goal_is_queued_with_feedback_and_the_service_refused(self):
        first = Watched(goal(scene=WALLED_IN, time_limit=1.5))
        self.assertTrue(first.wait_until(lambda: first.planning()))
        second = Watched(goal(seed=4))
        self.assertTrue(second.wait_until(lambda: second.feedback))
        queued = second.feedback[0][1]
        self.assertEqual(queued.state, "queued")
        self.assertEqual(queued.goals_ahead, 1)
        refused = self.service(PlanRequest(scene="", planner="KPIECE1", time_limit=1.0, seed=1, use_knowledge=True))
        self.assertFalse(refused.success)
        self.assertIn("the planner is busy", refused.message)
        self.assertEqual(first.wait()[0], GoalStatus.ABORTED)
        state, result = second.wait()
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertGreater(second.done_at, first.done_at)

    def test_a_queued_goal_can_be_cancelled_and_a_full_queue_refuses(self):
        first = Watched(goal(scene=WALLED_IN, time_limit=30.0))
        self.assertTrue(first.wait_until(lambda: first.planning()))
        second, third = Watched(goal(seed=4)), Watched(goal(seed=5))
        self.assertTrue(third.wait_until(lambda: third.feedback))
        self.assertEqual(third.feedback[-1][1].goals_ahead, 2)
        fourth = Watched(goal(seed=6))  # ~max_queued_goals is 2 in this test
        state, result = fourth.wait(5.0)
        self.assertEqual(state, GoalStatus.REJECTED)
        self.assertIn("the queue is full", result.message)
        second.client.cancel_goal()
        state, result = second.wait(5.0)
        self.assertIn(state, (GoalStatus.RECALLED, GoalStatus.PREEMPTED))
        self.assertIn("while queued", result.message)
        self.assertTrue(third.wait_until(lambda: third.feedback[-1][1].goals_ahead == 1, 2.0))
        third.client.cancel_goal()
        first.client.cancel_goal()
        self.assertEqual(first.wait(5.0)[0], GoalStatus.PREEMPTED)
        third.wait(5.0)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "plan_action", PlanActionTest)
