"""Grammar-based fuzzing of a running reasoner through its json_prolog services.

Queries are random goal terms: the reasoner's predicates and built-ins (allowed and refused ones),
module-qualified calls into every module of the reasoner, control constructs nested at random
(catch/3 with every kind of catcher, findall, forall, maplist closures, if-then-else), runaway
loops, big arithmetic, format/3 specs, atom building, and then text mutations of those (cuts,
noise, unbalanced quotes, very long texts). Every call is timed: a call answered later than the
time limit plus one second is a hang; a call that fails while the node no longer answers is a
crash. Used by the rostest in `make test` (a few thousand queries) and by scripts/reasoner_soak
(the longer soak of `make benchmark`).
"""
import random
import string
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy

from ontological_planner.srv import (DetermineGoalRegion, PrologFinish, PrologNextSolution,
                                     PrologNextSolutionResponse, PrologQuery, PrologQueryRequest)

NAMES = ["car", "robot", "crate", "wall_east", "car_front", "car_rear", "nosuch", "X", "_", "'ü✓'",
         "'a b'", "[]", "'$x'", "query_server_alarm"]
NUMBERS = ["0", "1", "-1", "3.5", "1.0e308", "-0.0", "inf", "nan", "2**64", "10**9", "123456789012345678901234567890"]
REASONER = [("object_classification", 3), ("action_type", 3), ("determine_goal_region", 1),
            ("valid_region", 3), ("fixed_because", 2), ("manipulation_region", 4), ("task_knowledge", 4),
            ("individual", 2), ("individual_of", 2), ("value", 3), ("related", 3), ("world_body", 5),
            ("world_goal", 2), ("world_physics", 2), ("rdf", 3), ("rdfs_individual_of", 2)]
BUILTINS = [("member", 2), ("between", 3), ("length", 2), ("atom_length", 2), ("sort", 2), ("msort", 2),
            ("nth0", 3), ("append", 3), ("atom_codes", 2), ("atomic_list_concat", 3), ("sub_string", 5),
            ("split_string", 4), ("succ", 2), ("plus", 3), ("functor", 3), ("=..", 2), ("copy_term", 2),
            ("numlist", 3), ("sum_list", 2), ("string_concat", 3), ("number_codes", 2), ("throw", 1)]
REFUSED = [("shell", 1), ("halt", 0), ("assertz", 1), ("retract", 1), ("retractall", 1), ("nb_setval", 2),
           ("b_setval", 2), ("open", 3), ("see", 1), ("consult", 1), ("write", 1), ("format", 2), ("tab", 1),
           ("thread_create", 3), ("engine_create", 3), ("set_prolog_flag", 2), ("call_cleanup", 2),
           ("setup_call_cleanup", 3), ("sleep", 1), ("qs_set_option", 2), ("qs_finish", 1),
           ("qs_open_count", 1), ("replace_world", 1), ("clear_world", 0), ("load_scene", 1),
           ("term_to_atom", 2), ("read_term", 2), ("abort", 0), ("garbage_collect", 0), ("tcp_connect", 3),
           ("print_message", 2), ("sub_atom", 5), ("nb_getval", 2), ("prolog_load_context", 2)]
MODULES = ["manipulation", "world_state", "ontology", "query_server", "query_guard", "reasoner_user", "user",
           "system", "typed_api", "geometry", "lists", "apply", "yall"]
RUNAWAY = ["repeat, fail", "between(1, inf, _), fail", "length(L, N), N < 0", "catch((repeat, fail), _, true)",
           "catch((repeat, fail), _, true), repeat, fail", "repeat, catch((repeat, fail), _, true), fail",
           "catch(catch((repeat, fail), _, (repeat, fail)), _, (repeat, fail))",
           "forall(repeat, true)", "\\+ (repeat, fail)", "findall(X, between(1, inf, X), _)",
           "catch((repeat, fail), E, (E = time_limit_exceeded, true))"]
HEAVY = ["X is 2**100000000", "X is 7^50000000", "X is 1 << 200000000", "X is (2**600000)*(2**600000)",
         "length(L, 100000000)", "numlist(1, 100000000, L)", "length(L, 100000), maplist(=(0'a), L), atom_codes(A, L)",
         "format(atom(A), \"~*c\", [100000000, 0'x])", "format(atom(A), (\"~p\";B))", "format(atom(A), \"~@\", [halt])",
         "numlist(1, 10000, L), maplist([X,Y]>>(Y is X*X), L, _)", "X = f(X), Y = X", "atom_length(A, N)"]


class QueryFuzzer:
    """Generates queries from a seed; the same seed gives the same queries."""

    def __init__(self, seed):
        self.rng = random.Random(seed)

    def term(self, depth=0):
        r = self.rng.random()
        if depth > 2 or r < 0.45:
            return self.rng.choice(NAMES + NUMBERS)
        if r < 0.6:
            return "[" + ", ".join(self.term(depth + 1) for _ in range(self.rng.randrange(0, 4))) + "]"
        if r < 0.7:
            return '"' + self.rng.choice(["", "héllo", "~w", "\\n", "a\\x00b"]) + '"'
        name = self.rng.choice(["f", "g", "pose", "body", "error", "query_server_stop", "'$aborted'"])
        return "%s(%s)" % (name, ", ".join(self.term(depth + 1) for _ in range(self.rng.randrange(1, 3))))

    def call(self, table):
        name, arity = self.rng.choice(table)
        if self.rng.random() < 0.1:  # wrong arity
            arity = max(0, arity + self.rng.choice([-1, 1]))
        if arity == 0:
            return name if name[0].isalpha() else "'%s'" % name
        quoted = name if name[0].isalpha() else "'%s'" % name
        return "%s(%s)" % (quoted, ", ".join(self.term() for _ in range(arity)))

    def goal(self, depth=0):
        r = self.rng.random()
        if depth > 3 or r < 0.35:
            table = self.rng.choices([REASONER, BUILTINS, REFUSED], weights=[50, 42, 8])[0]
            goal = self.call(table)
            if self.rng.random() < 0.04:
                goal = "%s:%s" % (self.rng.choice(MODULES), goal)
            return goal
        if r < 0.42:
            return self.rng.choice(RUNAWAY) if self.rng.random() < 0.3 else self.goal(depth + 1)
        if r < 0.47:
            return self.rng.choice(HEAVY)
        a, b = self.goal(depth + 1), self.goal(depth + 1)
        form = self.rng.choice([
            "(%s, %s)", "(%s ; %s)", "(%s -> %s ; true)", "\\+ (%s, %s)", "findall(X, (%s, %s), L)",
            "forall(%s, %s)", "catch(%s, _, %s)", "catch(%s, error(E, _), %s)", "catch(%s, E, (%s, throw(E)))",
            "once((%s, %s))", "aggregate_all(count, (%s, %s), N)", "call((%s, %s))",
            "maplist([X]>>(%s, %s), [1, 2])", "G = (%s, %s), call(G)"])
        return form % (a, b)

    def mutate(self, text):
        r = self.rng.random()
        if r < 0.6 or not text:
            return text
        if r < 0.7:
            return text[: self.rng.randrange(0, len(text))]
        if r < 0.8:
            at = self.rng.randrange(0, len(text))
            noise = "".join(self.rng.choice(string.printable) for _ in range(self.rng.randrange(1, 8)))
            return text[:at] + noise + text[at:]
        if r < 0.85:
            return self.rng.choice(["", " ", "\n", ".", "X", "(", "'", '"', "0'", "{|x||y|}", "end_of_file"])
        if r < 0.9:
            return "X = '" + "a" * self.rng.choice([1000, 100000, 300000]) + "'"
        if r < 0.95:
            return ", ".join("X%d = %d" % (i, i) for i in range(self.rng.choice([100, 3000, 12000])))
        return text + "."

    def query(self):
        return self.mutate(self.goal())


def resident_kb(pid):
    with open("/proc/%d/status" % pid) as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def node_pid(node, caller):
    api = rosnode.get_api_uri(rosgraph.Master(caller), node, skip_cache=True)
    if not api:
        raise RuntimeError("reasoner node %s is not registered" % node)
    return xmlrpc.client.ServerProxy(api).getPid(caller)[2]


class FuzzRun:
    """Sends fuzzed queries to a reasoner node and keeps the figures."""

    def __init__(self, node="reasoner", seed=1, caller=None):
        self.node = rospy.resolve_name(node)
        self.fuzzer = QueryFuzzer(seed)
        self.caller = caller or rospy.get_name()
        for name in ("query", "next_solution", "finish", "determine_goal_region"):
            rospy.wait_for_service(self.node + "/" + name, timeout=30)
        self.open = rospy.ServiceProxy(self.node + "/query", PrologQuery, persistent=True)
        self.next = rospy.ServiceProxy(self.node + "/next_solution", PrologNextSolution, persistent=True)
        self.finish = rospy.ServiceProxy(self.node + "/finish", PrologFinish, persistent=True)
        self.goal_region = rospy.ServiceProxy(self.node + "/determine_goal_region", DetermineGoalRegion)
        self.pid = node_pid(self.node, self.caller)
        self.time_limit = self.node_time_limit()
        self.counts = {"queries": 0, "answered": 0, "refused": 0, "failed": 0, "crashes": 0, "hangs": 0}
        self.slowest = (0.0, "")
        self.hang_examples = []
        self.crash = None

    def timed(self, call, text):
        start = time.monotonic()
        try:
            result = call()
        finally:
            seconds = time.monotonic() - start
            if seconds > self.slowest[0]:
                self.slowest = (seconds, text[:120])
            if seconds > self.time_limit + 1.0:
                self.counts["hangs"] += 1
                self.hang_examples.append("%.2f s: %s" % (seconds, text[:200]))
        return result

    def alive(self):
        try:
            return rosnode.rosnode_ping(self.node, max_count=1)
        except Exception:
            return False

    def one(self, i):
        text = self.fuzzer.query()
        mode = self.fuzzer.rng.choice([PrologQueryRequest.ALL_SOLUTIONS, PrologQueryRequest.INCREMENTAL])
        qid = "fuzz-%d" % i
        self.counts["queries"] += 1
        try:
            opened = self.timed(lambda: self.open(mode=mode, id=qid, query=text), text)
            if not opened.ok:
                self.counts["refused"] += 1
                return True
            for _ in range(self.fuzzer.rng.choice([1, 1, 2, 5])):
                status = self.timed(lambda: self.next(id=qid), text).status
                if status != PrologNextSolutionResponse.OK:
                    break
            self.counts["failed" if status == PrologNextSolutionResponse.QUERY_FAILED else "answered"] += 1
            if self.fuzzer.rng.random() < 0.9:  # leave some open for the reaper
                self.finish(id=qid)
        except rospy.ServiceException:
            if not self.alive():
                self.counts["crashes"] += 1
                self.crash = text
                return False
        return True

    def run(self, count, progress=None):
        """Sends count queries; returns False if the node died (self.crash holds the query)."""
        for i in range(count):
            if not self.one(i):
                return False
            if progress and (i + 1) % progress == 0:
                print("%6d queries  %s  RSS %d kB" % (i + 1, self.counts, resident_kb(self.pid)), flush=True)
        self.finish(id="*")
        return True

    def goal_occupants(self):
        return list(self.goal_region().objects)

    def node_time_limit(self):
        """The node's query time limit, as it reports it for a runaway query (s)."""
        self.open(mode=PrologQueryRequest.INCREMENTAL, id="limit-probe", query="repeat, fail")
        answer = self.next(id="limit-probe").solution
        self.finish(id="limit-probe")
        return float(answer.split("time limit of ")[1].split(" s")[0])

    def limit_holds(self):
        """Whether a runaway query is still stopped at this run's time limit (no query reconfigured it)."""
        opened = self.open(mode=PrologQueryRequest.INCREMENTAL, id="limit-check", query="repeat, fail")
        answer = self.next(id="limit-check").solution if opened.ok else ""
        self.finish(id="limit-check")
        return ("time limit of %s s" % self.time_limit) in answer
