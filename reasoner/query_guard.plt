:- use_module(query_guard).

:- begin_tests(query_guard).

refused(Goal, Message) :-
    catch(( guard_goal(Goal, _), fail ), E, true),
    refusal_message(E, Message).

test(allowed_goal_is_kept, G == valid_region(car, E, V)) :-
    guard_goal(valid_region(car, E, V), G).
test(unknown_predicate_named, M == "shell/1 is not among the predicates a query may call") :-
    refused(shell(ls), M).
test(unknown_procedure_named, M == "unknown procedure valid_regions/3") :-
    refused(valid_regions(_, _, _), M).
test(refused_inside_control, [forall(member(G, [(true, halt), (fail ; halt), \+ halt, findall(X, retract(X), _),
                                                forall(true, assertz(a)), catch(true, _, halt),
                                                call(halt), maplist(assertz, [a]), aggregate_all(count, halt, _),
                                                setof(X, Y^nb_getval(X, Y), _)]))]) :-
    refused(G, _).
test(variable_goal_refused) :-
    refused((G = true, call(G)), M), once(sub_string(M, _, _, _, "unbound")).
test(module_qualified_refused, [forall(member(G, [manipulation:clear_world, user:halt, reasoner_user:true]))]) :-
    refused(G, M), once(sub_string(M, _, _, _, "module-qualified")).
test(catch_rethrows_stop_exceptions, throws(query_server_stop(time_limit(1)))) :-
    guard_goal(catch(throw(query_server_stop(time_limit(1))), _, true), G),
    reasoner_user:G.
test(catch_still_catches_other_errors, X == caught) :-
    guard_goal(catch(X is foo + 1, error(type_error(_, _), _), X = caught), G),
    reasoner_user:G.
test(catch_respects_its_catcher, error(type_error(_, _))) :-
    guard_goal(catch(_ is foo + 1, not_this_one, true), G),
    reasoner_user:G.
test(closure_shares_its_variables, L == [z, z]) :-
    guard_goal((length(L, 2), maplist(=(Z), L), Z = z), G),
    reasoner_user:G.
test(closure_arguments_checked) :-
    refused(maplist(assertz, [a]), _),
    refused(foldl(retract, [a], 0, _), _).
test(call_n_adds_arguments, X == 2) :-
    guard_goal(call(succ, 1, X), G), reasoner_user:G.
test(bounded_arithmetic, error(resource_error(max_integer_bits(_)))) :-
    guard_goal(_ is 3 ** 10000000, G), reasoner_user:G.
test(bounded_comparison, error(resource_error(max_integer_bits(_)))) :-
    guard_goal(2 ** 10000000 > 1, G), reasoner_user:G.
test(ordinary_arithmetic, [X, Y] == [1.5, 1024]) :-
    guard_goal((X is 3 / 2, Y is 2 ** 10, X < Y), G), reasoner_user:G.
test(format_sinks, forall(member(S, [user_output, stream(_), _]))) :-
    refused(format(S, "x", []), _).
test(format_to_atom, A == 'a-1') :-
    guard_goal(format(atom(A), "~a-~d", [a, 1]), G), reasoner_user:G.
test(atoms_bounded, error(resource_error(max_atom_length(_)))) :-
    max_atom_length(Max), N is Max + 1, length(L, N), maplist(=(0'x), L),
    guard_goal(atom_codes(_, L), G), reasoner_user:G.
test(reading_text_refused) :-
    refused(term_to_atom(_, 'foo(X)'), _),
    refused(term_string(_, "foo"), _).

:- end_tests(query_guard).
