#!/usr/bin/env python3
"""Parses every .owl file of the package with rdflib (independent of SWI-Prolog) and checks that
every class and property in the manipulation namespace that a file uses is declared in the TBox.
Writes a JUnit report to the path given as first argument."""
import glob
import os
import sys
import unittest

import rosunit

import rdflib
from rdflib.namespace import OWL, RDF, RDFS

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
MANIP = "https://w3id.org/ontological_planner/manipulation#"
TBOX = os.path.join(ROOT, "owl", "manipulation.owl")
MALFORMED = os.path.join(ROOT, "owl", "test", "malformed")


def owl_files():
    files = glob.glob(os.path.join(ROOT, "owl", "**", "*.owl"), recursive=True)
    files += glob.glob(os.path.join(ROOT, "scenes", "*", "*.owl"))
    return sorted(f for f in files if not f.startswith(MALFORMED))


def declared_terms():
    g = rdflib.Graph().parse(TBOX, format="xml")
    kinds = (OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty)
    return {str(s) for kind in kinds for s in g.subjects(RDF.type, kind)}, g


class OwlFiles(unittest.TestCase):
    def test_there_are_scene_files(self):
        self.assertTrue(any("/scenes/" in f for f in owl_files()))

    def test_every_file_parses_and_uses_declared_terms(self):
        declared, _ = declared_terms()
        for path in owl_files():
            g = rdflib.Graph().parse(path, format="xml")
            self.assertGreater(len(g), 0, path)
            used = {str(t) for triple in g for t in (triple[1], triple[2]) if str(t).startswith(MANIP)}
            used |= {str(o) for o in g.objects(None, RDF.type) if str(o).startswith(MANIP)}
            self.assertEqual(used - declared, set(), "%s uses undeclared terms" % path)

    def test_tbox_terms_are_labelled_and_commented(self):
        declared, g = declared_terms()
        for term in declared:
            ref = rdflib.URIRef(term)
            self.assertIsNotNone(g.value(ref, RDFS.label), term + " has no label")
            self.assertIsNotNone(g.value(ref, RDFS.comment), term + " has no comment")

    def test_paper_classes_exist(self):
        declared, g = declared_terms()
        hierarchy = {"InitialState": "Manipulation", "GoalState": "Manipulation", "Actions": "Manipulation",
                     "PickAction": "Actions", "PlaceAction": "Actions", "PushAction": "Actions",
                     "Regions": "Manipulation", "ManipulationRegion": "Regions", "ObjectRegion": "Regions",
                     "GoalRegion": "Regions", "ObjectsType": "Manipulation",
                     "ManipulatableObject": "ObjectsType", "FixedObject": "ObjectsType",
                     "ObjectsElements": "Manipulation"}
        for child, parent in hierarchy.items():
            self.assertIn(MANIP + child, declared)
            self.assertIn((rdflib.URIRef(MANIP + child), RDFS.subClassOf, rdflib.URIRef(MANIP + parent)), g)

    def test_malformed_fixture_is_rejected(self):
        with self.assertRaises(Exception):
            rdflib.Graph().parse(os.path.join(MALFORMED, "broken.owl"), format="xml")


if __name__ == "__main__":
    # rosunit writes the JUnit report catkin_test_results reads (the path is the first argument)
    rosunit.unitrun("ontological_planner", "owl_rdflib", OwlFiles,
                    sysargs=["--gtest_output=xml:" + sys.argv[1]] if len(sys.argv) > 1 else ["--text"])
