#!/usr/bin/env python3
"""The install space, as a user of the released package sees it: builds and installs the package into a
temporary directory (`catkin_make install`), then, in an environment that knows only that install space,
checks what it holds, builds another package against the exported core and runs the planner rostest from
that package. Writes a JUnit report to the path given as first argument."""
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import unittest

import rosunit

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PACKAGE = "ontological_planner"
USER_PROGRAMS = ["plan", "plot_plan", "query", "reasoner_soak", "screenshot", "planner_node", "reasoner_node",
                 "plan_once", "formulate_ontology"]

CONSUMER_PACKAGE_XML = """<?xml version="1.0"?>
<package format="3">
  <name>op_consumer</name>
  <version>0.0.1</version>
  <description>Uses the installed ontological_planner core.</description>
  <maintainer email="nobody@example.org">nobody</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>ontological_planner</depend>
  <test_depend>rostest</test_depend>
</package>
"""

CONSUMER_CMAKE = """cmake_minimum_required(VERSION 3.16)
project(op_consumer)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS ontological_planner)
catkin_package()
add_executable(plan_paper_room src/plan_paper_room.cpp)
target_include_directories(plan_paper_room PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(plan_paper_room ${catkin_LIBRARIES})
"""

# The core used as a library: the paper's scene planned in process, with the in-process Prolog reasoner.
CONSUMER_PROGRAM = """#include <ontological_planner/motion_planner.h>
#include <ontological_planner/prolog_reasoner.h>
#include <cstdio>
#include <string>
using namespace ontological_planner::core;
int main(int, char** argv)
{
  const std::string share = argv[1];
  PrologReasoner reasoner(share + "/reasoner", {share + "/owl/manipulation.owl"});
  const Scene scene = loadScene(share + "/scenes/paper_room/scene.yaml");
  MotionPlanner planner(scene, reasoner);
  PlanRequest request;
  request.planner = "KPIECE1";
  request.seed = 1;
  request.time_limit = 10.0;
  const PlanResult result = planner.plan(request);
  std::printf("solved %d, reasoner queries %zu: %s\\n", result.success ? 1 : 0, result.knowledge.reasoner_queries,
              result.message.c_str());
  return result.success ? 0 : 3;
}
"""


def clean_environment(home):
    """No ROS variable, no workspace: only Debian's ROS and what a setup file adds."""
    return {"PATH": "/usr/bin:/bin:/usr/sbin:/sbin", "HOME": home, "LANG": "C.UTF-8"}


class InstallSpace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="install_space_")
        cls.install = os.path.join(cls.tmp, "install")
        home = os.path.join(cls.tmp, "home")
        os.makedirs(home)
        cls.env = clean_environment(home)
        source = os.path.join(cls.tmp, "release_ws", "src", PACKAGE)
        os.makedirs(os.path.dirname(source))
        for entry in os.listdir(ROOT):  # a copy of the package's files, not of a workspace the repository holds
            if not entry.startswith("."):
                copy = shutil.copytree if os.path.isdir(os.path.join(ROOT, entry)) else shutil.copy
                copy(os.path.join(ROOT, entry), os.path.join(source, entry))
        cls.build = cls.run_in(
            "cd %s && catkin_make install -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release "
            "-DCATKIN_ENABLE_TESTING=OFF -DCMAKE_INSTALL_PREFIX=%s -j2" % (os.path.dirname(os.path.dirname(source)),
                                                                          cls.install), timeout=1200)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def run_in(cls, script, timeout=600, setup=None):
        """Runs a bash script in the clean environment, after sourcing a setup file if given."""
        prefix = "source %s && " % setup if setup else ""
        return subprocess.run(["bash", "-c", prefix + script], env=cls.env, capture_output=True, text=True,
                              timeout=timeout)

    def installed(self, script, timeout=600):
        return self.run_in(script, timeout, setup=os.path.join(self.install, "setup.bash"))

    def assertRan(self, run):
        self.assertEqual(run.returncode, 0, (run.stdout + run.stderr)[-4000:])

    def test_1_the_package_installs(self):
        self.assertRan(self.build)

    def test_2_only_the_install_space_is_seen(self):
        run = self.installed("rospack find %s" % PACKAGE)
        self.assertRan(run)
        self.assertEqual(run.stdout.strip(), os.path.join(self.install, "share", PACKAGE))

    def test_3_every_user_program_is_found(self):
        for program in USER_PROGRAMS:
            run = self.installed("rosrun --prefix echo %s %s" % (PACKAGE, program))
            self.assertRan(run)
            self.assertTrue(run.stdout.strip().startswith(os.path.join(self.install, "lib", PACKAGE)), run.stdout)
        self.assertRan(self.installed("rosrun %s plan --help" % PACKAGE))
        self.assertRan(self.installed("rosrun %s plot_plan --help" % PACKAGE))

    def test_4_no_sources_tests_or_links_are_shipped(self):
        shipped = []
        for directory, _, files in os.walk(self.install):
            for name in files:
                path = os.path.join(directory, name)
                if os.path.islink(path) and not os.path.realpath(path).startswith(self.install):
                    shipped.append(path + " (a link out of the install space)")
                if name.endswith((".cpp", ".plt", ".test")) or name.startswith("test_"):
                    shipped.append(path)
        self.assertEqual(shipped, [])
        share = os.path.join(self.install, "share", PACKAGE)
        self.assertTrue(os.path.exists(os.path.join(share, "reasoner", "manipulation.pl")))
        self.assertTrue(os.path.exists(os.path.join(share, "scenes", "paper_room", "scene.yaml")))
        include = os.path.join(self.install, "include", PACKAGE)
        for header in ("motion_planner.h", "scene.h", "prolog_reasoner.h", "ros_reasoner_client.h"):
            self.assertTrue(os.path.exists(os.path.join(include, header)), header)
        self.assertFalse(os.path.exists(os.path.join(include, "planner_services.h")), "a node's own header")

    def test_5_another_package_uses_the_core_and_runs_the_planner_rostest(self):
        consumer = os.path.join(self.tmp, "consumer_ws", "src", "op_consumer")
        os.makedirs(os.path.join(consumer, "src"))
        os.makedirs(os.path.join(consumer, "test"))
        for name, text in (("package.xml", CONSUMER_PACKAGE_XML), ("CMakeLists.txt", CONSUMER_CMAKE),
                           ("src/plan_paper_room.cpp", CONSUMER_PROGRAM)):
            with open(os.path.join(consumer, name), "w") as f:
                f.write(text)
        with open(os.path.join(ROOT, "test", "planner.test")) as f:
            launch = f.read().replace('pkg="%s" type="test_planner.py"' % PACKAGE,
                                      'pkg="op_consumer" type="test_planner.py"')
        self.assertIn('pkg="op_consumer" type="test_planner.py"', launch)
        with open(os.path.join(consumer, "test", "planner.test"), "w") as f:
            f.write(launch)
        script = os.path.join(consumer, "test", "test_planner.py")
        shutil.copy(os.path.join(ROOT, "test", "test_planner.py"), script)
        os.chmod(script, os.stat(script).st_mode | stat.S_IXUSR)

        workspace = os.path.dirname(os.path.dirname(consumer))
        self.assertRan(self.installed("cd %s && catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j2" % workspace))
        devel_setup = os.path.join(workspace, "devel", "setup.bash")
        planned = self.run_in("%s/devel/lib/op_consumer/plan_paper_room $(rospack find %s)" % (workspace, PACKAGE),
                              setup=devel_setup)
        self.assertRan(planned)
        self.assertIn("solved 1", planned.stdout)
        rostest = self.run_in("rostest --results-base-dir %s/results op_consumer planner.test" % self.tmp,
                              timeout=900, setup=devel_setup)
        self.assertRan(rostest)
        self.assertIn("RESULT: SUCCESS", rostest.stdout)
        tests = re.search(r"TESTS: (\d+)", rostest.stdout)
        self.assertTrue(tests and int(tests.group(1)) >= 5, rostest.stdout[-2000:])


if __name__ == "__main__":
    rosunit.unitrun(PACKAGE, "install_space", InstallSpace,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
