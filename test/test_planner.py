#!/usr/bin/env python3
"""rostest: the paper's experiment through the planner node's ~plan service, and its error paths."""
import time
import unittest

import rospkg
import rospy
import rostest

from ontological_planner.srv import Plan

GOAL_X, CAR_HALF_LENGTH, GOAL_RADIUS = 1.2, 0.5, 0.35


def robot_path_of(response):
    return [(p.pose.position.x, p.pose.position.y) for p in response.robot_path.poses]


class PlannerNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_planner")
        rospy.wait_for_service("/planner/plan", timeout=60)
        cls.plan = rospy.ServiceProxy("/planner/plan", Plan)

    def request(self, planner="KPIECE1", seed=1, knowledge=True, time_limit=10.0, scene="", parameters=(),
                return_tree=False):
        return self.plan(scene=scene, planner=planner, time_limit=time_limit, seed=seed, use_knowledge=knowledge,
                         parameters=list(parameters), return_tree=return_tree)

    def check_solution(self, response):
        car = response.body_paths[response.body_names.index("car")].poses[-1].pose.position
        self.assertGreater(abs(car.x - GOAL_X), CAR_HALF_LENGTH + GOAL_RADIUS - 1e-6, "car still on the goal")
        robot = response.robot_path.poses[-1].pose.position
        self.assertLessEqual(((robot.x - GOAL_X) ** 2 + (robot.y - 0.6) ** 2) ** 0.5, GOAL_RADIUS + 1e-9)

    def paper_experiment(self, planner):
        solved = 0
        for seed in range(1, 11):
            response = self.request(planner, seed)
            if response.success:
                solved += 1
                self.check_solution(response)
                self.assertGreater(response.reasoner_queries, 0)
        self.assertGreaterEqual(solved, 9, "%s solved %d of 10 seeds" % (planner, solved))

    def test_kpiece1_with_knowledge(self):
        self.paper_experiment("KPIECE1")

    def test_rrt_with_knowledge(self):
        self.paper_experiment("RRT")

    def test_baseline_reports_statistics(self):
        response = self.request("KPIECE1", 2, knowledge=False)
        self.assertGreater(response.planning_time, 0.0)
        self.assertGreater(response.tree_states, 0)
        self.assertEqual(response.reasoner_queries, 0)
        self.assertTrue(response.message)

    def test_same_seed_same_path(self):
        a = self.request("RRT", 5)
        self.request("RRT", 6)
        b = self.request("RRT", 5)
        self.assertTrue(a.success and b.success)
        self.assertEqual(robot_path_of(a), robot_path_of(b))

    def test_response_describes_the_start(self):
        response = self.request("KPIECE1", 1)
        self.assertEqual(sorted(b.name for b in response.bodies),
                         ["car", "robot", "wall_east", "wall_north", "wall_south", "wall_west"])
        car = [b for b in response.bodies if b.name == "car"][0]
        self.assertEqual((car.shape, car.size_x, car.size_y, car.anchored), ("box", 1.0, 0.5, False))
        self.assertTrue(all(b.anchored for b in response.bodies if b.name.startswith("wall")))
        self.assertEqual((response.goal_x, response.goal_y, response.goal_radius), (GOAL_X, 0.6, GOAL_RADIUS))
        regions = {(r.object, r.element): r for r in response.regions}
        self.assertEqual(sorted(regions), [("car", "car_front"), ("car", "car_rear")])
        self.assertTrue(all(r.valid for r in response.regions))
        self.assertAlmostEqual(regions[("car", "car_rear")].cx, GOAL_X - CAR_HALF_LENGTH - 0.25)

    def test_a_scene_file_anywhere(self):
        corridor = rospkg.RosPack().get_path("ontological_planner") + "/scenes/corridor/scene.yaml"
        response = self.request("KPIECE1", 1, scene=corridor)
        self.assertTrue(response.success, response.message)
        self.assertIn("wall_east", [b.name for b in response.bodies])
        missing = self.request("KPIECE1", 1, scene="/nowhere/scene.yaml")
        self.assertFalse(missing.success)
        self.assertIn("/nowhere/scene.yaml", missing.message)

    def test_an_infeasible_goal_is_answered_at_once_with_its_reason(self):
        scenes = rospkg.RosPack().get_path("ontological_planner") + "/scenes/"
        for scene, reason in (("too_heavy", "goal occupied by 'heavy_1': fixed (too heavy: 49.1 N of friction > "
                                            "maxPushForce 30.0 N)"),
                              ("boxed_in", "'car' cannot leave the goal: car_front blocked by 'pillar_1'"),
                              ("chain_boxed_in", "car_front blocked by 'cart_1' (movable, but cart_1_front blocked "
                                                 "by 'pillar_2', cart_1_rear blocked by 'pillar_3')")):
            start = time.monotonic()
            response = self.request("KPIECE1", 1, scene=scenes + scene + "/scene.yaml")
            wall = time.monotonic() - start
            self.assertFalse(response.success)
            self.assertTrue(response.infeasible, response.message)
            self.assertIn(reason, response.message)
            self.assertEqual(response.tree_states, 0)
            self.assertLess(wall, 1.0, "%s answered in %.2f s" % (scene, wall))
        # the planner's own scene is not infeasible: it plans as before
        self.assertFalse(self.request("KPIECE1", 1).infeasible)

    def test_a_chain_is_cleared_in_order_and_every_push_explained(self):
        chain = rospkg.RosPack().get_path("ontological_planner") + "/scenes/chain_1/scene.yaml"
        response = self.request("KPIECE1", 1, scene=chain)
        self.assertTrue(response.success, response.message)
        pushes = [s for s in response.steps if s.displacement > 0.3]
        bodies = [s.body for s in pushes]
        self.assertIn("cart_1", bodies)
        self.assertIn("car", bodies)
        self.assertLess(bodies.index("cart_1"), bodies.index("car"), "the cart must leave the car's region first")
        cart = pushes[bodies.index("cart_1")]
        self.assertTrue(cart.element.startswith("cart_1_"), cart)
        self.assertIn("push 'cart_1' from %s" % cart.element, cart.reason)
        self.assertIn("to clear car_front of 'car'", cart.reason)
        car = pushes[bodies.index("car")]
        self.assertEqual(car.element, "car_front")
        self.assertTrue(car.reason.startswith("valid_region(car, car_front, true)"), car.reason)
        for step in response.steps:
            self.assertLessEqual(step.t_start, step.t_end)
        baseline = self.request("KPIECE1", 1, scene=chain, knowledge=False)
        self.assertTrue(all(s.reason == "no knowledge" for s in baseline.steps), baseline.steps)

    def test_the_niche_is_cleared_by_carrying_the_crate_out(self):
        niche = rospkg.RosPack().get_path("ontological_planner") + "/scenes/niche/scene.yaml"
        for seed in (1, 2, 3):  # the knowledge-guided KPIECE1 solved 30 of 30 seeds in 10 s on this machine
            response = self.request("KPIECE1", seed, scene=niche)
            if response.success:
                break
        self.assertTrue(response.success, response.message)
        actions = [(s.action, s.body) for s in response.steps]
        self.assertIn(("pick", "crate_1"), actions)
        self.assertIn(("place", "crate_1"), actions)
        self.assertLess(actions.index(("pick", "crate_1")), actions.index(("place", "crate_1")))
        pick = response.steps[actions.index(("pick", "crate_1"))]
        self.assertEqual(pick.element, "crate_1_nx")
        self.assertIn("grasp_region(crate_1, crate_1_nx) valid", pick.reason)
        crate = response.body_paths[response.body_names.index("crate_1")].poses[-1].pose.position
        self.assertLess(crate.x, 1.6, "the crate is still in the niche")

    def test_parameters_are_read_at_each_request_and_a_request_overrides_them(self):
        before = self.request("RRT", 4, return_tree=True)
        rospy.set_param("/planner/heading_bias", 0.1)
        try:
            changed = self.request("RRT", 4, return_tree=True)
        finally:
            rospy.delete_param("/planner/heading_bias")
        overridden = self.request("RRT", 4, parameters=["heading_bias=0.1"], return_tree=True)
        again = self.request("RRT", 4, return_tree=True)
        self.assertNotEqual(before.tree_edges, changed.tree_edges)
        self.assertEqual(changed.tree_edges, overridden.tree_edges)
        self.assertEqual(before.tree_edges, again.tree_edges)
        # SST samples its controls from the state too: heading_bias guides it
        sst = self.request("SST", 4, return_tree=True)
        self.assertNotEqual(sst.tree_edges, self.request("SST", 4, parameters=["heading_bias=0.1"], return_tree=True).tree_edges)
        for bad, expected in [("heading_bias", "not name=value"), ("speed=2", "unknown planner parameter 'speed'"),
                              ("follow_bias=2", "unknown planner parameter 'follow_bias'"),
                              ("min_control_steps=-1", "not a non-negative integer"),
                              ("goal_bias=much", "not a number"), ("goal_bias=2", "goal_bias must be")]:
            response = self.request(parameters=[bad])
            self.assertFalse(response.success, bad)
            self.assertIn(expected, response.message)

    def test_racing_instances_answer_with_the_winners_seed(self):
        for seed in (1, 2, 3):
            response = self.request("KPIECE1", seed, parameters=["threads=2", "parallel_mode=race"])
            self.assertTrue(response.success, response.message)
            self.check_solution(response)
            self.assertIn(response.seed, (seed, seed + 1))
            # the answer names its seed: one thread with that seed plans it again
            alone = self.request("KPIECE1", response.seed)
            self.assertEqual(alone.tree_states, response.tree_states)
            self.assertEqual(robot_path_of(alone), robot_path_of(response))
        self.assertEqual(self.request("KPIECE1", 5).seed, 5)

    def test_rrt_grows_one_tree_with_all_threads(self):
        for seed in (1, 2):
            response = self.request("RRT", seed, parameters=["threads=2"])
            self.assertTrue(response.success, response.message)
            self.check_solution(response)
            self.assertEqual(response.seed, seed)
            again = self.request("RRT", seed, parameters=["threads=2"])
            self.assertEqual(again.tree_states, response.tree_states)
            self.assertEqual(robot_path_of(again), robot_path_of(response))
        refused = self.request("RRT", 1, parameters=["threads=0"])
        self.assertFalse(refused.success)
        self.assertIn("threads must be between 1 and 64", refused.message)

    def test_parallel_mode_one_tree_grows_one_kpiece1_tree_with_all_threads(self):
        one_tree = ["threads=2", "parallel_mode=one_tree"]
        response = self.request("KPIECE1", 3, parameters=one_tree)
        self.assertTrue(response.success, response.message)
        self.check_solution(response)
        self.assertEqual(response.seed, 3)
        again = self.request("KPIECE1", 3, parameters=one_tree)
        self.assertEqual(again.tree_states, response.tree_states)
        self.assertEqual(robot_path_of(again), robot_path_of(response))
        refused = self.request("PDST", 1, parameters=["threads=2", "parallel_mode=fastest"])
        self.assertFalse(refused.success)
        self.assertIn("parallel_mode must be auto, race or one_tree", refused.message)
        # the node's ~parallel_mode, read at each request: a string
        rospy.set_param("/planner/parallel_mode", 2)
        try:
            refused = self.request("KPIECE1", 3, parameters=["threads=2"])
        finally:
            rospy.delete_param("/planner/parallel_mode")
        self.assertFalse(refused.success)
        self.assertIn("parameter /planner/parallel_mode: a string expected", refused.message)
        # PDST grows one tree too where asked (the node's ~parallel_mode): the same for its seed twice
        rospy.set_param("/planner/parallel_mode", "one_tree")
        try:
            from_the_node = self.request("PDST", 3, parameters=["threads=2"])
            pdst_again = self.request("PDST", 3, parameters=["threads=2"])
        finally:
            rospy.delete_param("/planner/parallel_mode")
        self.assertTrue(from_the_node.success, from_the_node.message)
        self.assertEqual(from_the_node.seed, 3)
        self.assertEqual(pdst_again.tree_states, from_the_node.tree_states)
        # auto (the default) grows KPIECE1's one tree too
        self.assertEqual(self.request("KPIECE1", 3, parameters=["threads=2"]).tree_states, response.tree_states)

    def test_tree_only_when_asked(self):
        self.assertEqual(len(self.request("KPIECE1", 1).tree_edges), 0)
        with_tree = self.request("KPIECE1", 1, return_tree=True)
        self.assertEqual(len(with_tree.tree_edges), 2 * (with_tree.tree_states - 1))

    def test_bad_requests(self):
        for kwargs, expected in [({"planner": "AStar"}, "unknown planner 'AStar'"),
                                 ({"time_limit": 0.0}, "time_limit"),
                                 ({"time_limit": -3.0}, "time_limit"),
                                 ({"scene": "nowhere"}, "paper_room, paper_room_side"),
                                 ({"scene": "../../etc"}, "unknown scene")]:
            response = self.request(**kwargs)
            self.assertFalse(response.success, kwargs)
            self.assertIn(expected, response.message)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "planner_experiment", PlannerNode)
