#!/usr/bin/env python3
"""rostest: a client written only against KnowRob json_prolog's Python API (Prolog(name_space=...), query(q)
with solutions() and finish(), once(q) giving a dict or [], all_solutions(q)) runs unchanged against the
reasoner launched as json_prolog; the import is the one line that names this package."""
import unittest

import rospy
import rostest

from ontological_planner.prolog import Prolog
from ontological_planner.srv import PrologFinish, PrologQuery


def knowrob_style_client():
    """What a json_prolog user writes (json_prolog's README style), not a line of it specific to this package."""
    prolog = Prolog(name_space="json_prolog")
    query = prolog.query("object_classification(O, T, M)")
    classes = {}
    for solution in query.solutions():
        classes[solution["O"]] = (solution["T"], solution["M"])
    query.finish()
    occupied = prolog.once("determine_goal_region(X)")
    nothing = prolog.once("object_classification(car, fixed, _)")
    pushable = prolog.all_solutions("action_type(car, E, push)")
    first = prolog.query("between(1, 100, X)")
    early = next(first.solutions())
    first.finish()
    return classes, occupied, nothing, pushable, early


class JsonPrologDropIn(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_json_prolog_client")

    def test_client_runs_unchanged(self):
        classes, occupied, nothing, pushable, early = knowrob_style_client()
        self.assertEqual(classes["car"], ("manipulatable", "constrained"))
        self.assertEqual(occupied, {"X": "car"})
        self.assertEqual(nothing, [])
        self.assertEqual(sorted(s["E"] for s in pushable), ["car_front", "car_rear"])
        self.assertEqual(early, {"X": 1})

    def test_simple_query_is_the_json_prolog_service(self):
        rospy.wait_for_service("/json_prolog/simple_query", timeout=30)
        response = rospy.ServiceProxy("/json_prolog/simple_query", PrologQuery)(mode=0, id="raw", query="true")
        self.assertTrue(response.ok, response.message)
        rospy.ServiceProxy("/json_prolog/finish", PrologFinish)(id="raw")


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "json_prolog_client", JsonPrologDropIn)
