:- use_module(query_server).
:- use_module(test_world).
:- use_module(library(http/json)).

:- begin_tests(query_server, [ setup((load_fixture, qs_configure(0.3, 60, 8, 50))),
                               cleanup((qs_finish("*"), qs_configure(1.0, 60.0, 256, 100000))) ]).

contains(String, Part) :-
    once(sub_string(String, _, _, _, Part)).

all_of(Id, Solutions) :-
    qs_next(Id, S, J),
    (   S == ok -> Solutions = [J|Rest], all_of(Id, Rest) ; Solutions = [] ).

test(all_mode, Sols == ["{\"T\":\"manipulatable\"}"]) :-
    qs_open("a1", all, "object_classification(crate, T, _M)", ok, _),
    all_of("a1", Sols), qs_finish("a1").
test(incremental_mode, [S1, S2, S3] == [ok, ok, no_solution]) :-
    qs_open("i1", incremental, "member(X, [1, 2.5])", ok, _),
    qs_next("i1", S1, J1), qs_next("i1", S2, J2), qs_next("i1", S3, _),
    assertion(J1 == "{\"X\":1}"), assertion(J2 == "{\"X\":2.5}"),
    qs_finish("i1").
test(float_round_trip) :-
    qs_open("f", all, "X is 1/3", ok, _), qs_next("f", ok, J), qs_finish("f"),
    atom_json_dict(J, D, []), X is 1/3, D.'X' =:= X.
test(utf8_string, J == "{\"S\":\"héllo ✓\"}") :-
    qs_open("u", all, "S = \"héllo ✓\"", ok, _), qs_next("u", ok, J), qs_finish("u").
test(syntax_error_at_open) :-
    qs_open("s", all, "foo(X", error, M),
    contains(M, "syntax error").
test(unsafe_refused) :-
    qs_open("u1", all, "shell('ls')", error, M1), contains(M1, "unsafe"),
    qs_open("u2", incremental, "halt", error, M2), contains(M2, "unsafe"),
    qs_open("u3", all, "open('/tmp/x', write, _)", error, M3), contains(M3, "unsafe"),
    qs_open("u4", all, "world_state:clear_world", error, M4), contains(M4, "world_state"),
    qs_open("u5", all, "assertz(foo)", error, M5), contains(M5, "assertz").
test(runaway_all_mode) :-
    qs_open("r1", all, "repeat, fail", error, M),
    contains(M, "time limit").
test(runaway_incremental, S == query_failed) :-
    qs_open("r2", incremental, "repeat, fail", ok, _),
    qs_next("r2", S, M), contains(M, "time limit"),
    qs_finish("r2").
test(wrong_id, S == wrong_id) :-
    qs_next("nope", S, _).
test(duplicate_id) :-
    qs_open("d", incremental, "true", ok, _),
    qs_open("d", incremental, "true", error, M), contains(M, "already open"),
    qs_finish("d").
test(too_many_open) :-
    forall(between(1, 8, I), ( number_string(I, Id), qs_open(Id, incremental, "true", ok, _) )),
    qs_open("9", incremental, "true", error, M), contains(M, "too many"),
    qs_finish("*"), qs_open_count(0).
test(independent_incremental_states, [A, B, C] == ["{\"X\":1}", "{\"Y\":\"a\"}", "{\"X\":2}"]) :-
    qs_open("p", incremental, "between(1, 3, X)", ok, _),
    qs_open("q", incremental, "member(Y, [a, b])", ok, _),
    qs_next("p", ok, A), qs_next("q", ok, B), qs_next("p", ok, C),
    qs_finish("*").
test(too_many_solutions) :-
    qs_open("m", all, "between(1, 100, X)", error, M), contains(M, "INCREMENTAL").
test(runtime_error_reported) :-
    qs_open("e", all, "X is foo + 1", error, M), contains(M, "failed").
test(reap_idle, N == 1) :-
    qs_configure(0.3, 0.05, 8, 50),
    qs_open("idle", incremental, "true", ok, _),
    sleep(0.1), qs_reap(N),
    qs_configure(0.3, 60, 8, 50).
test(finish_unknown_is_harmless) :-
    qs_finish("never-opened").

:- end_tests(query_server).

:- begin_tests(query_server_cache, [setup(load_fixture)]).

test(cached_safe_goal_still_checks_other_goals) :-
    qs_open("c1", all, "atom_length(abc, L)", ok, _), qs_finish("c1"),
    qs_open("c2", all, "atom_length(abc, L)", ok, _), qs_finish("c2"),
    qs_open("c3", all, "shell(ls)", error, _).

:- end_tests(query_server_cache).
