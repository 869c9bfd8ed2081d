#!/usr/bin/env python3
"""rostest: runs the shell block of doc/tutorial.md ("plan in your own scene") unchanged, with a fresh HOME,
and checks what the tutorial says you should see."""
import glob
import os
import re
import subprocess
import tempfile
import unittest

import rospkg
import rostest

TUTORIAL = os.path.join(rospkg.RosPack().get_path("ontological_planner"), "doc", "tutorial.md")


class Tutorial(unittest.TestCase):
    def test_the_tutorial_works_as_written(self):
        with open(TUTORIAL) as f:
            block = re.search(r"```bash tutorial\n(.*?)```", f.read(), re.S).group(1)
        with tempfile.TemporaryDirectory() as home:
            env = dict(os.environ, HOME=home)
            run = subprocess.run(["bash", "-e", "-c", block], capture_output=True, text=True, timeout=240, env=env)
            scene_dir = os.path.join(home, "my_scenes", "garage")
            launch_log = open(os.path.join(scene_dir, "launch.log")).read() if os.path.exists(
                os.path.join(scene_dir, "launch.log")) else ""
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr + launch_log[-3000:])
            self.assertIn('"T": "manipulatable"', run.stdout)
            self.assertIn('"M": "constrained"', run.stdout)
            self.assertIn("success True", run.stdout)
            self.assertEqual(len(glob.glob(os.path.join(scene_dir, "*.png"))), 2, run.stdout)


if __name__ == "__main__":
    rostest.rosrun("ontological_planner", "tutorial", Tutorial)
