#!/usr/bin/env python3
"""package.xml and config/debian-packages.txt agree: every dependency of package.xml is a rosdep key that
resolves on Debian (Debian's own rosdep data for ROS packages, config/rosdep.yaml for the others), the
packages they resolve to are the ones `make deps` installs, and each is installed on this machine.
Writes a JUnit report to the path given as first argument."""
import os
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

import rosunit
import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DEBIAN_ROSDEP_DATA = "/usr/share/python3-rosdep2/debian.yaml"
# The compiler toolchain: every catkin package assumes it, no package.xml names it.
TOOLCHAIN = {"build-essential"}


def debian_packages_of(rule):
    """The Debian packages of one rosdep rule (REP 111: a list, or by version, or by package manager)."""
    debian = rule.get("debian") if isinstance(rule, dict) else None
    if isinstance(debian, dict):
        debian = debian.get("bookworm", debian.get("*", debian.get("apt")))
    if isinstance(debian, dict):
        debian = debian.get("packages")
    return [debian] if isinstance(debian, str) else list(debian or [])


def rosdep_sources():
    sources = []
    for path in (DEBIAN_ROSDEP_DATA, os.path.join(ROOT, "config", "rosdep.yaml")):
        with open(path) as f:
            sources.append((path, yaml.safe_load(f)))
    return sources


def package_keys():
    root = ElementTree.parse(os.path.join(ROOT, "package.xml")).getroot()
    return sorted({element.text.strip() for element in root if element.tag.endswith("depend")})


def listed_packages():
    with open(os.path.join(ROOT, "config", "debian-packages.txt")) as f:
        return [word for line in f for word in line.split("#", 1)[0].split()]


class Dependencies(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sources = rosdep_sources()
        cls.keys = package_keys()
        cls.listed = listed_packages()

    def resolve(self, key):
        for _, data in self.sources:
            if key in data:
                return debian_packages_of(data[key])
        return None

    def test_every_key_resolves(self):
        unresolved = [key for key in self.keys if not self.resolve(key)]
        self.assertEqual(unresolved, [], "package.xml keys no rosdep source resolves on Debian")

    def test_local_rosdep_data_adds_no_ros_package(self):
        ros_keys = set(self.sources[0][1])
        local_keys = set(self.sources[1][1])
        self.assertEqual(sorted(ros_keys & local_keys), [], "config/rosdep.yaml shadows Debian's rosdep data")
        self.assertEqual(sorted(local_keys - set(self.keys)), [], "config/rosdep.yaml keys package.xml does not use")

    def test_listed_packages_are_what_the_keys_resolve_to(self):
        resolved = {package for key in self.keys for package in (self.resolve(key) or [])}
        listed = set(self.listed)
        self.assertEqual(sorted(resolved - listed), [], "resolved from package.xml but not in debian-packages.txt")
        self.assertEqual(sorted(listed - resolved - TOOLCHAIN), [],
                         "in debian-packages.txt but no key of package.xml resolves to them")

    def test_no_package_is_listed_twice(self):
        self.assertEqual(sorted({p for p in self.listed if self.listed.count(p) > 1}), [])

    def test_every_listed_package_is_installed(self):
        status = subprocess.run(["dpkg-query", "-W", "-f=${Package} ${Status}\n"] + self.listed,
                                capture_output=True, text=True)
        installed = {line.split()[0] for line in status.stdout.splitlines() if line.endswith("ok installed")}
        self.assertEqual(sorted(set(self.listed) - installed), [])

    def test_rules_are_read_as_rep_111_says(self):
        self.assertEqual(debian_packages_of({"debian": ["a", "b"]}), ["a", "b"])
        self.assertEqual(debian_packages_of({"debian": {"bookworm": ["c"], "buster": ["d"]}}), ["c"])
        self.assertEqual(debian_packages_of({"debian": {"apt": {"packages": ["e"]}}}), ["e"])
        self.assertEqual(debian_packages_of({"ubuntu": ["f"]}), [])


if __name__ == "__main__":
    rosunit.unitrun("ontological_planner", "dependencies", Dependencies,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
