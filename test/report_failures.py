#!/usr/bin/env python3
"""Prints each failed or erroneous test case of a folder of JUnit result files (catkin's build/test_results):
the file, the test case and the last lines of its message (where a traceback ends), so that the end of a test log says what failed.

    report_failures.py RESULTS_DIR [--lines N]

Prints nothing when every test passed; exits 0 either way (catkin_test_results gives the verdict).
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ElementTree


def failures(results_dir):
    """(file relative to results_dir, test case, kind, message) of every failed or erroneous test case, by file."""
    found = []
    for folder, _, files in sorted(os.walk(results_dir)):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(folder, name)
            relative = os.path.relpath(path, results_dir)
            try:
                root = ElementTree.parse(path).getroot()
            except ElementTree.ParseError as error:
                found.append((relative, "-", "unreadable", str(error)))
                continue
            for case in root.iter("testcase"):
                for kind in ("failure", "error"):
                    for outcome in case.findall(kind):
                        text = (outcome.get("message") or "") + "\n" + (outcome.text or "")
                        found.append((relative, "%s.%s" % (case.get("classname", ""), case.get("name", "")), kind,
                                      text.strip()))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results_dir")
    parser.add_argument("--lines", type=int, default=12, help="last lines of each message to print (default 12)")
    args = parser.parse_args()
    if not os.path.isdir(args.results_dir):
        print("report_failures: no results folder %s" % args.results_dir, file=sys.stderr)
        return 0
    for relative, case, kind, message in failures(args.results_dir):
        print("%s: %s %s" % (kind.upper(), relative, case))
        lines = [line for line in message.splitlines() if line.strip()]
        for line in lines[-args.lines:]:
            print("    " + line[:300])
    return 0


if __name__ == "__main__":
    sys.exit(main())
