:- use_module(query_server).
:- use_module(test_world).
:- use_module(library(http/json)).

:- begin_tests(query_server, [ setup((load_fixture, configure(0.3, 60, 8, 50))),
                               cleanup((qs_finish("*"), configure(1.0, 60.0, 256, 100000))) ]).

configure(TimeLimit, Idle, MaxOpen, MaxSolutions) :-
    qs_set_option(query_time_limit, TimeLimit),
    qs_set_option(idle_timeout, Idle),
    qs_set_option(max_open_queries, MaxOpen),
    qs_set_option(max_solutions, MaxSolutions).

%   Opens Text in Mode and returns the status and message of opening and,
%   in incremental mode, of the first next solution, with the wall time.
answer_of(Mode, Text, Open-Message, Next-Solution, Seconds) :-
    get_time(T0),
    qs_open("probe", Mode, Text, Open, Message),
    (   Open == ok, Mode == incremental
    ->  qs_next("probe", Next, Solution)
    ;   Next = none, Solution = ""
    ),
    qs_finish("probe"),
    get_time(T1),
    Seconds is T1 - T0.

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
    qs_open("u1", all, "shell('ls')", error, M1), contains(M1, "shell/1"),
    qs_open("u2", incremental, "halt", error, M2), contains(M2, "halt/0"),
    qs_open("u3", all, "open('/tmp/x', write, _)", error, M3), contains(M3, "open/3"),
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
    configure(0.3, 0.05, 8, 50),
    qs_open("idle", incremental, "true", ok, _),
    sleep(0.1), qs_reap(N),
    configure(0.3, 60, 8, 50).
test(unknown_option, error(existence_error(query_server_option, speed))) :-
    qs_set_option(speed, 1).
test(option_from_text, V == 2.5) :-
    qs_set_option(query_time_limit, "2.5"), qs_option(query_time_limit, V),
    qs_set_option(query_time_limit, 0.3).
test(bad_option_value, error(type_error(positive_integer, -3))) :-
    qs_set_option(max_open_queries, -3).

% Regression cases of the reliability issue: each is answered, within the
% time limit plus a margin, and changes nothing.
test(catch_all_cannot_escape_the_limit, [forall(member(Mode, [all, incremental]))]) :-
    forall(member(Q, ["catch((repeat, fail), _, true)",
                      "catch((repeat, fail), _, true), repeat, fail",
                      "repeat, catch((repeat, fail), E, true), fail",
                      "catch(catch((repeat, fail), _, (repeat, fail)), _, (repeat, fail))"]),
           (   answer_of(Mode, Q, O-M, N-S, T),
               assertion(T < 1.3),
               assertion(( contains(M, "time limit") ; contains(S, "time limit") )),
               assertion(( O == error ; N == query_failed ))
           )).
test(clients_catch_their_own_errors, J == "{\"X\":\"caught\"}") :-
    qs_open("c", incremental, "catch(X is foo + 1, error(type_error(_, _), _), X = caught)", ok, _),
    qs_next("c", ok, J), qs_finish("c").
test(reasoner_modules_and_reexports_refused, [forall(member(Q, ["manipulation:clear_world",
        "manipulation:replace_world(world([], goal(0, 0), physics(0, 0)))",
        "user:qs_set_option(query_time_limit, 30.0)", "qs_open_count(N)", "qs_finish(\"*\")",
        "reasoner_user:clear_world", "clear_world", "replace_world(W)", "nb_setval(query_server_alarm, x)"]))]) :-
    qs_open("w", all, Q, error, M),
    assertion(contains(M, "refused")),
    determine_goal_region(X), assertion(X == crate),
    qs_option(query_time_limit, L), assertion(L =:= 0.3).
test(format_spec_analysis_is_bounded) :-
    qs_open("f", all, "format(atom(A), (\"~p\";B))", error, M),
    assertion(contains(M, "format/2")).
test(format_calls_refused) :-
    qs_open("f1", all, "format(atom(A), \"~@\", [halt])", error, M1), contains(M1, "~@"),
    qs_open("f2", all, "format(atom(A), \"~*c\", [100000000, 0'x])", error, M2), contains(M2, "~*"),
    qs_open("f3", all, "format(atom(A), \"~w and ~a\", [1, b])", ok, _), qs_finish("f3").
test(big_integer_refused_fast, [forall(member(Q, ["X is 2**100000000", "X is 7^100000000",
                                                   "X is 1 << 100000000", "X is (2**900000) * (2**900000)"]))]) :-
    answer_of(all, Q, error-M, _, T),
    assertion(T < 0.5), assertion(contains(M, "max_integer_bits")).
test(big_integer_within_the_bound, J == "{\"B\":1001}") :-
    qs_open("b", all, "_X is 2**1000, B is msb(_X) + 1", ok, _), qs_next("b", ok, J0), qs_finish("b"),
    atom_json_dict(J0, D, []), format(string(J), "{\"B\":~w}", [D.'B']).
test(long_atom_refused) :-
    answer_of(all, "length(L, 5000), maplist(=(0'a), L), atom_codes(A, L)", error-M, _, _),
    contains(M, "max_atom_length").
test(empty_query_says_so, [forall(member(Q, ["", "  ", "\n"]))]) :-
    qs_open("e", all, Q, error, M), contains(M, "empty query").
test(long_query_refused_without_echo) :-
    length(Cs, 200000), maplist(=(0'a), Cs), string_codes(Long, Cs),
    qs_open("l", all, Long, error, M),
    contains(M, "max_query_length"),
    string_length(M, N), assertion(N < 300).
test(syntax_error_echo_is_cut) :-
    length(Cs, 5000), maplist(=(0'a), Cs), string_codes(Body, Cs),
    string_concat("foo(", Body, Text),
    qs_open("s", all, Text, error, M),
    contains(M, "syntax error"), string_length(M, N), assertion(N < 1100).
test(many_variables_answer_quickly) :-
    numlist(1, 5000, Is), maplist([I, V]>>format(string(V), "X~d = ~d", [I, I]), Is, Parts),
    atomic_list_concat(Parts, ', ', Text0), atom_string(Text0, Text),
    get_time(T0), qs_open("v", incremental, Text, ok, _), qs_next("v", S, _), qs_finish("v"), get_time(T1),
    assertion(memberchk(S, [ok, query_failed])), assertion(T1 - T0 < 1.3).
test(stack_overflow_says_which_bound) :-
    answer_of(all, "length(L, 100000000)", error-M, _, _), contains(M, "max_query_memory").
test(engines_are_bounded_by_max_query_memory, S == query_failed) :-
    qs_option(max_query_memory, Memory),
    qs_set_option(max_query_memory, 16777216),
    call_cleanup(( qs_open("m", incremental, "numlist(1, 1000000, L)", ok, _), qs_next("m", S, _), qs_finish("m") ),
                 qs_set_option(max_query_memory, Memory)).
test(rdf_prefixes_expand, [S, J] == [ok, "{}"]) :-
    qs_open("r", incremental, "rdf(manip:'PushAction', rdf:type, owl:'Class')", ok, _),
    qs_next("r", S, J), qs_finish("r").
test(finish_unknown_is_harmless) :-
    qs_finish("never-opened").

:- end_tests(query_server).

:- begin_tests(query_server_repeats, [setup(load_fixture)]).

test(a_goal_asked_again_does_not_let_others_through) :-
    qs_open("c1", all, "atom_length(abc, L)", ok, _), qs_finish("c1"),
    qs_open("c2", all, "atom_length(abc, L)", ok, _), qs_finish("c2"),
    qs_open("c3", all, "shell(ls)", error, _).

:- end_tests(query_server_repeats).
