#!/usr/bin/env python3
"""rostest: the planner's rviz output (test/rviz_output.test), checked against the rules rviz's marker
display applies (rviz/default_plugin/marker_utils.cpp: a marker breaking one puts the display in warning)."""
import math
import threading
import time
import unittest

import rospy
import rostest
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from ontological_planner.srv import Plan

SHAPES = (Marker.CUBE, Marker.CYLINDER, Marker.SPHERE)
LINES = (Marker.LINE_STRIP, Marker.LINE_LIST)
POINT_LISTS = LINES + (Marker.CUBE_LIST, Marker.SPHERE_LIST, Marker.POINTS, Marker.TRIANGLE_LIST)
BODIES = ["robot", "car", "wall_north", "wall_south", "wall_east", "wall_west"]
ANCHORED = {"wall_north", "wall_south", "wall_east", "wall_west"}


def rviz_warnings(marker):
    """What rviz's marker display would say of marker (nothing: the display stays OK)."""
    if marker.action != Marker.ADD:
        return []
    found = []
    q = marker.pose.orientation
    values = [marker.pose.position.x, marker.pose.position.y, marker.pose.position.z, q.x, q.y, q.z, q.w,
              marker.scale.x, marker.scale.y, marker.scale.z]
    if not all(math.isfinite(v) for v in values):
        found.append("nan or inf")
    if marker.type in SHAPES + LINES and abs(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2 - 1.0) > 1e-3:
        found.append("unnormalized or uninitialized quaternion")
    if marker.type in SHAPES and 0.0 in (marker.scale.x, marker.scale.y, marker.scale.z):
        found.append("scale contains 0.0")
    if marker.type in LINES and marker.scale.x == 0.0:
        found.append("line width 0.0")
    if marker.type == Marker.TEXT_VIEW_FACING and marker.scale.z == 0.0:
        found.append("text height 0.0")
    if marker.color.a == 0.0:
        found.append("fully transparent")
    if marker.type in LINES and (not marker.points or (marker.type == Marker.LINE_LIST and len(marker.points) % 2)
                                 or (marker.type == Marker.LINE_STRIP and len(marker.points) < 2)):
        found.append("points missing")
    if marker.type == Marker.CUBE_LIST and not marker.points:
        found.append("points missing")
    if marker.type not in POINT_LISTS and marker.points:
        found.append("non-empty points ignored")
    if marker.colors and len(marker.colors) != len(marker.points):
        found.append("colors do not match points")
    if marker.type == Marker.TEXT_VIEW_FACING and not marker.text.strip():
        found.append("text empty")
    if marker.type != Marker.TEXT_VIEW_FACING and marker.text:
        found.append("non-empty text is ignored")
    if not marker.header.frame_id:
        found.append("no frame")
    return found


class Recorder:
    """Every message of a topic, with its arrival time."""

    def __init__(self, topic, kind):
        self.messages = []
        self.lock = threading.Lock()
        self.subscriber = rospy.Subscriber(topic, kind, self.received, queue_size=1000)

    def received(self, message):
        with self.lock:
            self.messages.append((time.monotonic(), message))

    def since(self, start):
        with self.lock:
            return [m for t, m in self.messages if t >= start]

    def wait(self, count=1, timeout=30.0):
        end = time.monotonic() + timeout
        while len(self.messages) < count and time.monotonic() < end:
            time.sleep(0.05)
        return len(self.messages) >= count


def by_ns(array, ns):
    return {m.id: m for m in array.markers if m.ns == ns and m.action == Marker.ADD}


class RvizOutput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz_output")
        cls.scene = Recorder("/planner/scene_markers", MarkerArray)
        cls.plan_markers = Recorder("/planner/plan_markers", MarkerArray)
        cls.tf = Recorder("/tf", TFMessage)
        cls.tf_static = Recorder("/tf_static", TFMessage)
        rospy.wait_for_service("/planner/plan", timeout=60)
        assert cls.scene.wait(1), "no scene markers before the first plan"
        cls.before_plan = cls.scene.messages[-1][1]
        cls.plan_start = time.monotonic()
        cls.response = rospy.ServiceProxy("/planner/plan", Plan)(scene="", planner="KPIECE1", time_limit=10.0, seed=3,
                                                                  use_knowledge=True)
        replay = (cls.response.robot_path.poses[-1].header.stamp - cls.response.robot_path.header.stamp).to_sec()
        time.sleep(replay + 1.5)

    def test_the_scene_is_drawn_as_soon_as_it_is_loaded(self):
        markers = self.before_plan
        self.assertEqual(sorted(m.text for m in by_ns(markers, "body_labels").values()), sorted(BODIES))
        self.assertEqual(len(by_ns(markers, "bodies")), len(BODIES))
        self.assertEqual(len(by_ns(markers, "goal_region")), 1)
        regions = by_ns(markers, "manipulation_regions")
        labels = sorted(m.text.split()[0] for m in by_ns(markers, "region_labels").values())
        self.assertEqual((len(regions), labels), (2, ["car_front", "car_rear"]))
        step = by_ns(markers, "manipulation_step")[0].text
        self.assertTrue(step.startswith("push 'car' from car_"), step)
        self.assertEqual({m.header.frame_id for m in markers.markers}, {"map"})

    def test_no_marker_puts_a_display_in_warning(self):
        self.assertTrue(self.response.success, self.response.message)
        checked = 0
        for recorder in (self.scene, self.plan_markers):
            for array in recorder.since(0.0):
                for marker in array.markers:
                    self.assertEqual(rviz_warnings(marker), [], "%s/%d" % (marker.ns, marker.id))
                    checked += 1
        self.assertGreater(checked, 100)

    def test_regions_follow_their_bodies_and_are_recoloured(self):
        replayed = self.scene.since(self.plan_start)
        self.assertGreater(len(replayed), 20, "the replay redraws the scene at every step")
        first, last = replayed[0], replayed[-1]
        car = BODIES.index("car")
        moved = by_ns(last, "bodies")[car].pose.position.x - by_ns(first, "bodies")[car].pose.position.x
        self.assertGreater(abs(moved), 0.3, "the car was pushed off the goal")
        for region_id, region in by_ns(last, "manipulation_regions").items():
            start = by_ns(first, "manipulation_regions")[region_id]
            self.assertAlmostEqual(region.pose.position.x - start.pose.position.x, moved, places=3)
        # the colour of each region is the validity its label states, at every step
        colours = set()
        for array in replayed:
            labels = by_ns(array, "region_labels")
            for region_id, region in by_ns(array, "manipulation_regions").items():
                valid = not labels[region_id].text.endswith("(not valid)")
                self.assertEqual(region.color.g > region.color.r, valid, labels[region_id].text)
                colours.add((region_id, valid))
        # pushed against wall_east, the car's front region is occupied: it turns red during the replay
        self.assertEqual(len(colours), 3, colours)

    def test_the_step_is_shown_as_it_changes(self):
        steps = [by_ns(a, "manipulation_step")[0].text for a in self.scene.since(self.plan_start)]
        self.assertTrue(steps[0].startswith("push 'car' from car_"), steps[0])
        self.assertEqual(steps[-1], "reach the goal")
        # while the car moves, the explained step of the response, with its reason
        explained = [s for s in steps if s.startswith("step ")]
        self.assertTrue(explained, steps)
        car_steps = [i for i, s in enumerate(self.response.steps, 1) if s.body == "car" and s.element]
        self.assertTrue(any(s.startswith("step %d/%d: push 'car' from car_" % (car_steps[0], len(self.response.steps)))
                            and "valid_region(car, car_" in s for s in explained), explained)

    def test_every_moved_body_has_a_path(self):
        markers = self.plan_markers.messages[-1][1]
        paths = by_ns(markers, "paths")
        self.assertEqual(sorted(BODIES[i] for i in paths), ["car", "robot"])
        for path in paths.values():
            self.assertGreaterEqual(len(path.points), 2)
        self.assertEqual(len(by_ns(markers, "tree")), 1)

    def test_anchored_bodies_are_on_tf_static_and_only_movable_ones_on_tf(self):
        static = {t.child_frame_id: t.header.frame_id for m in self.tf_static.since(0.0) for t in m.transforms}
        self.assertEqual(set(static), ANCHORED)
        self.assertEqual(set(static.values()), {"map"})
        moving = {t.child_frame_id for m in self.tf.since(0.0) for t in m.transforms}
        self.assertEqual(moving, {"robot", "car"})
        self.assertGreater(len(self.tf.since(self.plan_start)), 20, "the replay moves the frames")


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "rviz_output", RvizOutput)
