#!/usr/bin/env python3
"""rostest: the rospy client (ontological_planner.prolog), the CLI and the typed services from Python."""
import os
import subprocess
import unittest

import rospy
import rostest

from ontological_planner.msg import BodyFacts
from ontological_planner.prolog import Prolog, PrologError
from ontological_planner.srv import DetermineGoalRegion, UpdateWorld


def paper_room(car_x):
    def body(name, x, y, hx, hy, mass, anchored):
        return BodyFacts(name=name, x=x, y=y, yaw=0.0, half_x=hx, half_y=hy, half_z=0.2, mass=mass, anchored=anchored)
    return [body("robot", -2.2, -1.2, 0.2, 0.2, 1.0, False), body("car", car_x, 0.6, 0.5, 0.25, 2.0, False),
            body("wall_north", 0, 2.1, 3.2, 0.1, 10, True), body("wall_south", 0, -2.1, 3.2, 0.1, 10, True),
            body("wall_east", 3.1, 0, 0.1, 2.2, 10, True), body("wall_west", -3.1, 0, 0.1, 2.2, 10, True)]


class RospyClient(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reasoner_rospy")
        cls.prolog = Prolog("/reasoner", timeout=30.0)
        rospy.wait_for_service("/reasoner/update_world", timeout=30.0)
        update = rospy.ServiceProxy("/reasoner/update_world", UpdateWorld)
        response = update(bodies=paper_room(1.2), goal_x=1.2, goal_y=0.6, friction=0.5, gravity=9.81)
        assert response.ok, response.message

    def test_query_yields_dicts(self):
        solutions = list(self.prolog.query("object_classification(O, T, M)"))
        self.assertEqual(len(solutions), 5)
        car = [s for s in solutions if s["O"] == "car"][0]
        self.assertEqual((car["T"], car["M"]), ("manipulatable", "constrained"))

    def test_once_and_all_solutions(self):
        self.assertEqual(self.prolog.once("determine_goal_region(X)"), {"X": "car"})
        self.assertIsNone(self.prolog.once("object_classification(car, fixed, _)"))
        elements = sorted(s["E"] for s in self.prolog.all_solutions("action_type(car, E, push)"))
        self.assertEqual(elements, ["car_front", "car_rear"])

    def test_float_exact(self):
        value = self.prolog.once("X is 2 ** 0.5")["X"]
        self.assertEqual(value, 2 ** 0.5)

    def test_errors_raise(self):
        with self.assertRaises(PrologError):
            self.prolog.once("valid_region(car, E")
        with self.assertRaises(PrologError):
            self.prolog.once("shell(ls)")
        with self.assertRaises(PrologError) as ctx:
            list(self.prolog.query("repeat, fail"))
        self.assertIn("time limit", str(ctx.exception))

    def test_early_finish_frees_the_query(self):
        handle = self.prolog.query("between(1, 1000, X)")
        self.assertEqual(next(iter(handle)), {"X": 1})
        handle.finish()

    def test_typed_service_from_python(self):
        goal = rospy.ServiceProxy("/reasoner/determine_goal_region", DetermineGoalRegion)
        response = goal(object="")
        self.assertTrue(response.ok)
        self.assertEqual(response.objects, ["car"])

    def test_cli(self):
        out = subprocess.run(["rosrun", "ontological_planner", "query", "object_classification(car, T, M)"],
                             capture_output=True, text=True, timeout=60, env=os.environ)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('"M": "constrained"', out.stdout)
        bad = subprocess.run(["rosrun", "ontological_planner", "query", "foo("],
                             capture_output=True, text=True, timeout=60, env=os.environ)
        self.assertEqual(bad.returncode, 1)
        self.assertIn("syntax error", bad.stderr)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "reasoner_rospy", RospyClient)
