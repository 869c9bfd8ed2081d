#!/usr/bin/env python3
"""rostest: the rospy client (ontological_planner.prolog), the CLI and the typed services from Python."""
import os
import subprocess
import unittest

import rospkg
import rospy
import rostest

from ontological_planner.prolog import Prolog, PrologError
from ontological_planner.srv import (DetermineGoalRegion, EffectiveClass, GoalInfeasible, LoadScene,
                                     PrologNextSolution, PrologNextSolutionResponse)


class RospyClient(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reasoner_rospy")
        cls.prolog = Prolog("/reasoner", timeout=30.0)
        # the scene's initial world, read by the planner's own loader (poses from scene.yaml, sizes from URDF)
        scene = rospkg.RosPack().get_path("ontological_planner") + "/scenes/paper_room/scene.yaml"
        subprocess.run(["rosrun", "ontological_planner", "formulate_ontology", "_scene:=" + scene,
                        "_wait_timeout:=30"], check=True, stdout=subprocess.DEVNULL)

    def test_query_yields_dicts(self):
        solutions = list(self.prolog.query("object_classification(O, T, M)"))
        self.assertEqual(len(solutions), 5)
        car = [s for s in solutions if s["O"] == "car"][0]
        self.assertEqual((car["T"], car["M"]), ("manipulatable", "constrained"))

    def test_once_and_all_solutions(self):
        self.assertEqual(self.prolog.once("determine_goal_region(X)"), {"X": "car"})
        self.assertEqual(self.prolog.once("object_classification(car, fixed, _)"), [])  # json_prolog's answer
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
        nxt = rospy.ServiceProxy("/reasoner/next_solution", PrologNextSolution)
        self.assertEqual(nxt(id=handle.id).status, PrologNextSolutionResponse.WRONG_ID)

    def test_typed_service_from_python(self):
        goal = rospy.ServiceProxy("/reasoner/determine_goal_region", DetermineGoalRegion)
        response = goal(object="")
        self.assertTrue(response.ok)
        self.assertEqual(response.objects, ["car"])

    def test_task_level_knowledge_services(self):
        classes = rospy.ServiceProxy("/reasoner/effective_class", EffectiveClass)(object="car", effective_class="")
        self.assertTrue(classes.ok, classes.message)
        self.assertEqual([(s.effective_class, s.reason) for s in classes.solutions], [("constrained", "none")])
        infeasible = rospy.ServiceProxy("/reasoner/goal_infeasible", GoalInfeasible)
        self.assertEqual(infeasible().solutions, [])
        scenes = rospkg.RosPack().get_path("ontological_planner") + "/scenes/"
        load = rospy.ServiceProxy("/reasoner/load_scene", LoadScene)
        try:
            self.assertTrue(load(scene_file=scenes + "boxed_in/scene.yaml", owl_file="").ok)
            answers = infeasible().solutions
            self.assertEqual([a.object for a in answers], ["car"])
            self.assertTrue(answers[0].reason.startswith("stuck(["), answers[0].reason)
            self.assertIn("car_front blocked by 'pillar_1'", answers[0].explanation)
            fixed = rospy.ServiceProxy("/reasoner/effective_class", EffectiveClass)(object="car", effective_class="")
            self.assertEqual([(s.effective_class, s.reason) for s in fixed.solutions], [("fixed", "no_valid_region")])
            self.assertEqual(Prolog().once("object_classification(car, T, M)"), {"T": "manipulatable", "M": "constrained"})
        finally:
            self.assertTrue(load(scene_file=scenes + "paper_room/scene.yaml", owl_file="").ok)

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
