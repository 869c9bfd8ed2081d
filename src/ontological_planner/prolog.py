"""rospy client of the reasoner's json_prolog services, with json_prolog's own Python API.

    from ontological_planner.prolog import Prolog
    prolog = Prolog()                       # the reasoner of this namespace (Prolog("json_prolog") for KnowRob's)
    query = prolog.query("object_classification(O, T, M)")
    for solution in query.solutions():      # one dict of bindings per solution
        print(solution["O"], solution["T"])
    query.finish()
    prolog.once("determine_goal_region(X)")  # -> {"X": "car"}, or [] when there is none (as json_prolog)
    prolog.all_solutions("valid_region(car, E, V)")

It talks to `<namespace>/simple_query`, `next_solution` and `finish`, so it works against this package's
reasoner node and against KnowRob's json_prolog alike.
"""
import itertools
import json
import os

import rospy

from ontological_planner.srv import PrologFinish, PrologNextSolution, PrologQuery, PrologQueryRequest

_ids = itertools.count()


class PrologError(RuntimeError):
    """The reasoner refused or failed a query; the message says why."""


class PrologQueryHandle:
    """An open query: solutions() yields its solutions (dicts); finish() ends it early (iterating works too)."""

    def __init__(self, prolog, query_id):
        self._prolog = prolog
        self.id = query_id
        self._finished = False

    def solutions(self):
        """Yields one dict of bindings per solution, and finishes the query when they run out."""
        try:
            while True:
                response = self._prolog._next(id=self.id)
                if response.status == response.OK:
                    yield json.loads(response.solution)
                elif response.status == response.NO_SOLUTION:
                    return
                elif response.status == response.WRONG_ID:
                    raise PrologError("query %s is not open (finished or reaped)" % self.id)
                else:
                    raise PrologError(response.solution)
        finally:
            self.finish()

    def __iter__(self):
        return self.solutions()

    def finish(self):
        """Ends the query on the reasoner (idempotent)."""
        if not self._finished:
            self._finished = True
            self._prolog._finish(id=self.id)


class Prolog:
    """Client of a reasoner node's ~simple_query, ~next_solution and ~finish services (json_prolog's API).

    namespace is the node's name, relative to this node's namespace ("reasoner"), or absolute;
    name_space is json_prolog's spelling of the same argument.
    """

    def __init__(self, namespace="reasoner", timeout=10.0, wait_for_services=True, name_space=None):
        self._node = (name_space or namespace).rstrip("/")
        if wait_for_services:
            for name in ("simple_query", "next_solution", "finish"):
                rospy.wait_for_service(self._node + "/" + name, timeout=timeout)
        self._query = rospy.ServiceProxy(self._node + "/simple_query", PrologQuery, persistent=True)
        self._next = rospy.ServiceProxy(self._node + "/next_solution", PrologNextSolution, persistent=True)
        self._finish = rospy.ServiceProxy(self._node + "/finish", PrologFinish, persistent=True)

    def _open(self, text, mode):
        query_id = "%s-%d-%d" % (rospy.get_name().strip("/") or "client", os.getpid(), next(_ids))
        response = self._query(mode=mode, id=query_id, query=text)
        if not response.ok:
            raise PrologError(response.message)
        return PrologQueryHandle(self, query_id)

    def query(self, text):
        """Opens an incremental query: its solutions() yield one dict of bindings per solution."""
        return self._open(text, PrologQueryRequest.INCREMENTAL)

    def all_solutions(self, text):
        """Every solution, computed at once by the reasoner (ALL_SOLUTIONS mode), as a list of dicts."""
        return list(self._open(text, PrologQueryRequest.ALL_SOLUTIONS).solutions())

    def once(self, text):
        """The first solution as a dict, or [] when there is none (as json_prolog answers)."""
        handle = self.query(text)
        try:
            return next(handle.solutions(), [])
        finally:
            handle.finish()

    def finish(self, query_id="*"):
        """Ends one open query, or all of them ("*")."""
        self._finish(id=query_id)
