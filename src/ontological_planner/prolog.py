"""rospy client of the reasoner's json_prolog-compatible services.

    from ontological_planner.prolog import Prolog
    prolog = Prolog()                       # the node is /reasoner by default
    for solution in prolog.query("object_classification(O, T, M)"):
        print(solution["O"], solution["T"])
    prolog.once("determine_goal_region(X)")  # -> {"X": "car"} or None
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
    """An open incremental query; iterate it for solutions (dicts), finish() when done early."""

    def __init__(self, prolog, query_id):
        self._prolog = prolog
        self.id = query_id
        self._finished = False

    def __iter__(self):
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

    def finish(self):
        """Ends the query on the reasoner (idempotent)."""
        if not self._finished:
            self._finished = True
            self._prolog._finish(id=self.id)


class Prolog:
    """Client of a reasoner node's ~query, ~next_solution and ~finish services."""

    def __init__(self, node="reasoner", timeout=10.0):
        self._node = node.rstrip("/")
        for name in ("query", "next_solution", "finish"):
            rospy.wait_for_service(self._node + "/" + name, timeout=timeout)
        self._query = rospy.ServiceProxy(self._node + "/query", PrologQuery, persistent=True)
        self._next = rospy.ServiceProxy(self._node + "/next_solution", PrologNextSolution, persistent=True)
        self._finish = rospy.ServiceProxy(self._node + "/finish", PrologFinish, persistent=True)

    def _open(self, text, mode):
        query_id = "%s-%d-%d" % (rospy.get_name().strip("/") or "client", os.getpid(), next(_ids))
        response = self._query(mode=mode, id=query_id, query=text)
        if not response.ok:
            raise PrologError(response.message)
        return PrologQueryHandle(self, query_id)

    def query(self, text):
        """Opens an incremental query; iterating it yields one dict of bindings per solution."""
        return self._open(text, PrologQueryRequest.INCREMENTAL)

    def all_solutions(self, text):
        """Every solution, computed at once by the reasoner (ALL_SOLUTIONS mode), as a list of dicts."""
        return list(self._open(text, PrologQueryRequest.ALL_SOLUTIONS))

    def once(self, text):
        """The first solution as a dict, or None when there is none."""
        handle = self.query(text)
        try:
            return next(iter(handle), None)
        finally:
            handle.finish()

    def finish(self, query_id="*"):
        """Ends one open query, or all of them ("*")."""
        self._finish(id=query_id)
