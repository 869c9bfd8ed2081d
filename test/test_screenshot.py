#!/usr/bin/env python3
"""scripts/screenshot renders rviz under Xvfb: the PNG has the window's size and shows the scene as
config/demo.rviz draws it (the robot orange, the car blue, walls grey, the goal yellow, regions green or
red). Writes a JUnit report to the path given as first argument."""
import os
import subprocess
import sys
import tempfile
import unittest

import rosunit
from PIL import Image

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
COLOURS = {"robot": (255, 127, 0), "movable body": (51, 102, 229), "anchored body": (127, 127, 127)}


def near(pixel, colour, tolerance=40):
    return all(abs(a - b) <= tolerance for a, b in zip(pixel, colour))


class Screenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.png = os.path.join(cls.tmp.name, "rviz.png")
        cls.rendered = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "screenshot"), cls.png, "--settle", "2"],
                                 capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_script_says_where_the_picture_is(self):
        self.assertEqual(self.rendered.returncode, 0, self.rendered.stdout + self.rendered.stderr)
        self.assertIn("picture: " + self.png, self.rendered.stdout)

    def test_the_picture_shows_the_scene(self):
        image = Image.open(self.png).convert("RGB")
        self.assertEqual(image.size, (1280, 800))
        pixels = list(image.getdata())
        for name, colour in COLOURS.items():
            self.assertGreater(sum(1 for p in pixels if near(p, colour)), 500, name)
        regions = sum(1 for p in pixels if near(p, (20, 112, 34)) or near(p, (137, 30, 34)))  # blended on the background
        self.assertGreater(regions, 200, "manipulation regions")


if __name__ == "__main__":
    rosunit.unitrun("ontological_planner", "screenshot", Screenshot,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
