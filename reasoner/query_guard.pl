:- module(query_guard,
          [ guard_goal/2,               % +Goal, -Guarded
            refusal_message/2,          % +Error, -Message
            stop_exception/1,           % ?Exception
            max_integer_bits/1,         % -Bits
            max_atom_length/1           % -Characters
          ]).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(yall)).
:- use_module(library(semweb/rdf_db), [rdf_current_prefix/2, rdf_global_id/2]).

/** <module> What a client's query may call

A client goal is checked against an allow-list before it runs: the
reasoner's read-only predicates (the manipulation predicates, the scene's
individuals and values, the world facts, RDF queries) and a list of pure
built-ins. Anything else, a goal that is a variable when the query is
checked, and module-qualified goals are refused. The check also rewrites the
goal so that what it allows cannot get out of hand:

  - catch/3 never catches the server's stop exceptions (the time limit, a
    shutdown): a query that catches everything still stops;
  - arithmetic is evaluated step by step, refusing integers of more than
    max_integer_bits/1 bits before GMP computes them (a big power cannot be
    interrupted);
  - atoms made from text are at most max_atom_length/1 characters (atoms
    live outside the query's bounded stack);
  - format/3 writes only to atoms, strings, codes or chars, with directives
    that neither call goals nor take their column from an argument.

Closures (call/N, maplist/2..5, foldl/4..6, include/3, exclude/3) are
checked with their extra arguments as fresh variables and become yall lambdas
(Free/Params>>Goal) that share the closure's variables, so they mean what they meant.
*/

%!  stop_exception(?Exception) is semidet.
%
%   Exception is one the server throws into a running query to stop it;
%   client goals cannot catch it.

stop_exception(query_server_stop(_)).

%!  max_integer_bits(-Bits) is det.
%
%   The largest integer (or rational numerator/denominator) a client's
%   arithmetic may make.

max_integer_bits(1000000).

%!  max_atom_length(-Characters) is det.
%
%   The longest atom a client's goal may create from text.

max_atom_length(4096).

%!  guard_goal(+Goal, -Guarded) is det.
%
%   Guarded is Goal, checked and rewritten as described above, to be called
%   in module reasoner_user.
%
%   @error permission_error(call, client_goal, What) for a goal the allow-list
%          does not hold (What is its Name/Arity or a description).

guard_goal(Goal, Guarded) :-
    guard(Goal, Guarded).

guard(G, _) :-
    var(G),
    !,
    refuse('a goal that is unbound when the query is checked (computed goals cannot be checked)').
guard(M:G, _) :-
    !,
    format(atom(What), "module-qualified goal ~q", [M:G]),
    refuse(What).
guard(G, Guarded) :-
    control(G, Guarded),
    !.
guard(G, Guarded) :-
    rewritten(G, Guarded),
    !.
guard(G, Guarded) :-
    callable(G),
    functor(G, Name, Arity),
    allowed(Name/Arity),
    !,
    (   rdf_predicate(Name)
    ->  G =.. [Name|Args],
        maplist(expand_prefix, Args, Expanded),
        Guarded =.. [Name|Expanded]
    ;   Guarded = G
    ).
guard(G, _) :-
    callable(G),
    !,
    functor(G, Name, Arity),
    refuse(Name/Arity).
guard(G, _) :-
    format(atom(What), "~q, which is not callable", [G]),
    refuse(What).

refuse(What) :-
    throw(error(permission_error(call, client_goal, What), _)).

%!  refusal_message(+Error, -Message) is semidet.
%
%   Message says why guard_goal/2 refused a goal with Error.

refusal_message(error(permission_error(call, client_goal, Name/Arity), _), Message) :-
    !,
    (   known_procedure(Name, Arity)
    ->  format(string(Message), "~q is not among the predicates a query may call", [Name/Arity])
    ;   format(string(Message), "unknown procedure ~q", [Name/Arity])
    ).
refusal_message(error(permission_error(call, client_goal, What), _), Message) :-
    format(string(Message), "~w is not allowed", [What]).

%   A procedure exists when the query module sees it (built-in, imported,
%   or in the autoload index), whether or not the allow-list holds it.

known_procedure(Name, Arity) :-
    functor(Head, Name, Arity),
    (   predicate_property(reasoner_user:Head, defined)
    ->  true
    ;   catch('$in_library'(Name, Arity, _), _, fail)
    ).

%   Control constructs and meta-predicates: their goal arguments are guarded.

control((A, B), (GA, GB)) :- guard(A, GA), guard(B, GB).
control((A ; B), (GA ; GB)) :- guard(A, GA), guard(B, GB).
control((A -> B), (GA -> GB)) :- guard(A, GA), guard(B, GB).
control((A *-> B), (GA *-> GB)) :- guard(A, GA), guard(B, GB).
control(\+ A, \+ GA) :- guard(A, GA).
control(call(A), call(GA)) :- guard(A, GA).
control(once(A), once(GA)) :- guard(A, GA).
control(ignore(A), ignore(GA)) :- guard(A, GA).
control(findall(T, A, L), findall(T, GA, L)) :- guard(A, GA).
control(findall(T, A, L, L0), findall(T, GA, L, L0)) :- guard(A, GA).
control(forall(A, B), forall(GA, GB)) :- guard(A, GA), guard(B, GB).
control(limit(N, A), limit(N, GA)) :- guard(A, GA).
control(offset(N, A), offset(N, GA)) :- guard(A, GA).
control(bagof(T, A, L), bagof(T, GA, L)) :- guard_caret(A, GA).
control(setof(T, A, L), setof(T, GA, L)) :- guard_caret(A, GA).
control(aggregate_all(Spec, A, R), aggregate_all(GSpec, (GA, Eval), R)) :-
    guard(A, GA),
    aggregate_spec(Spec, GSpec, Eval).
control(catch(A, Catcher, Recovery),
        catch(GA, Ball, query_guard:recover(Ball, Catcher, reasoner_user:GR))) :-
    guard(A, GA),
    guard(Recovery, GR).
control(G, Guarded) :-
    compound(G),
    compound_name_arguments(G, call, [Closure|Extra]),
    Extra \== [],
    closure_goal(Closure, Extra, Guarded).
control(G, Guarded) :-
    compound(G),
    compound_name_arguments(G, Name, [Closure|Arguments]),
    length(Arguments, N),
    closure_arity(Name, N, Arity),
    closure_lambda(Closure, Arity, Lambda),
    compound_name_arguments(Guarded, Name, [Lambda|Arguments]).

guard_caret(V, _) :-
    var(V),
    !,
    guard(V, _).
guard_caret(V^A, V^GA) :-
    !,
    guard_caret(A, GA).
guard_caret(A, GA) :-
    guard(A, GA).

%   Aggregation specs: the evaluated expressions go through bounded_is/2.

aggregate_spec(Spec, _, _) :-
    var(Spec),
    !,
    refuse('aggregate_all/3 with an unbound specification').
aggregate_spec(count, count, true) :- !.
aggregate_spec(bag(T), bag(T), true) :- !.
aggregate_spec(set(T), set(T), true) :- !.
aggregate_spec(Spec, GSpec, query_guard:bounded_is(V, E)) :-
    Spec =.. [F, E],
    memberchk(F, [sum, max, min]),
    !,
    GSpec =.. [F, V].
aggregate_spec(Spec, GSpec, query_guard:bounded_is(V, E)) :-
    Spec =.. [F, E, W],
    memberchk(F, [max, min]),
    !,
    GSpec =.. [F, V, W].
aggregate_spec(Spec, _, _) :-
    format(atom(What), "aggregate_all/3 with specification ~q", [Spec]),
    refuse(What).

%   call(Closure, A1, ...) is the closure with the extra arguments added.

closure_goal(Closure, Extra, Guarded) :-
    callable(Closure),
    !,
    Closure =.. List0,
    append(List0, Extra, List),
    Goal =.. List,
    guard(Goal, Guarded).
closure_goal(Closure, _, _) :-
    guard(Closure, _).

%   closure_arity(Name, N, Arity): Name(Closure, A1..AN) calls Closure with
%   Arity more arguments.

closure_arity(maplist, N, N) :- between(1, 4, N).
closure_arity(foldl, N, N) :- between(3, 5, N).
closure_arity(include, 2, 1).
closure_arity(exclude, 2, 1).

closure_lambda(Closure, Arity, '>>'('/'(Free, Params), reasoner_user:Guarded)) :-
    length(Params, Arity),
    closure_goal(Closure, Params, Guarded),
    term_variables(Closure, Shared),
    (   Shared == []
    ->  Free = {}
    ;   comma_list(Conjunction, Shared),
        Free = {Conjunction}
    ).

%   Built-ins whose arguments could make work that cannot be interrupted or
%   memory that the query's stack does not bound are replaced by checked
%   versions.

rewritten(X is E, query_guard:bounded_is(X, E)).
rewritten(A =:= B, query_guard:bounded_compare(=:=, A, B)).
rewritten(A =\= B, query_guard:bounded_compare(=\=, A, B)).
rewritten(A < B, query_guard:bounded_compare(<, A, B)).
rewritten(A > B, query_guard:bounded_compare(>, A, B)).
rewritten(A =< B, query_guard:bounded_compare(=<, A, B)).
rewritten(A >= B, query_guard:bounded_compare(>=, A, B)).
rewritten(atom_codes(A, T), query_guard:bounded_atom(atom_codes(A, T), A, [T])).
rewritten(atom_chars(A, T), query_guard:bounded_atom(atom_chars(A, T), A, [T])).
rewritten(atom_string(A, T), query_guard:bounded_atom(atom_string(A, T), A, [T])).
rewritten(atom_number(A, N), query_guard:bounded_atom(atom_number(A, N), A, [N])).
rewritten(atom_concat(X, Y, A), query_guard:bounded_atom(atom_concat(X, Y, A), A, [X, Y])).
rewritten(atomic_list_concat(L, A), query_guard:bounded_atom(atomic_list_concat(L, A), A, L)).
rewritten(atomic_list_concat(L, S, A), query_guard:bounded_list_concat(L, S, A)).
rewritten(string_to_atom(T, A), query_guard:bounded_atom(string_to_atom(T, A), A, [T])).
rewritten(upcase_atom(T, A), query_guard:bounded_atom(upcase_atom(T, A), A, [T])).
rewritten(downcase_atom(T, A), query_guard:bounded_atom(downcase_atom(T, A), A, [T])).
rewritten(term_to_atom(T, A), query_guard:bounded_atom(term_to_atom(T, A), A, [T])) :-
    nonvar(T).                                  % writing only: reading text could run syntax hooks
rewritten(term_string(T, S), term_string(T, S)) :-
    nonvar(T).
rewritten(format(Sink, Format, Args), Guarded) :-
    format_sink(Sink, Guarded0, Sink1),
    format_spec(Format),
    Guarded = (format(Sink1, Format, Args), Guarded0).

%   Pure built-ins and the reasoner's read-only predicates.

allowed(Name/Arity) :-
    allowed_predicate(Name, Arities),
    memberchk(Arity, Arities).

% control
allowed_predicate(true, [0]).
allowed_predicate(fail, [0]).
allowed_predicate(false, [0]).
allowed_predicate(repeat, [0]).
allowed_predicate(throw, [1]).
allowed_predicate(!, [0]).
% unification, comparison, type checks
allowed_predicate(=, [2]).
allowed_predicate(\=, [2]).
allowed_predicate(==, [2]).
allowed_predicate(\==, [2]).
allowed_predicate(@<, [2]).
allowed_predicate(@>, [2]).
allowed_predicate(@=<, [2]).
allowed_predicate(@>=, [2]).
allowed_predicate(compare, [3]).
allowed_predicate(unify_with_occurs_check, [2]).
allowed_predicate(var, [1]).
allowed_predicate(nonvar, [1]).
allowed_predicate(atom, [1]).
allowed_predicate(number, [1]).
allowed_predicate(integer, [1]).
allowed_predicate(float, [1]).
allowed_predicate(rational, [1]).
allowed_predicate(atomic, [1]).
allowed_predicate(compound, [1]).
allowed_predicate(callable, [1]).
allowed_predicate(is_list, [1]).
allowed_predicate(string, [1]).
allowed_predicate(ground, [1]).
allowed_predicate(must_be, [2]).
allowed_predicate(is_of_type, [2]).
% integers that grow by at most one bit
allowed_predicate(between, [3]).
allowed_predicate(succ, [2]).
allowed_predicate(plus, [3]).
allowed_predicate(numlist, [3]).
% terms
allowed_predicate(functor, [3]).
allowed_predicate(arg, [3]).
allowed_predicate(=.., [2]).
allowed_predicate(copy_term, [2]).
allowed_predicate(term_variables, [2]).
allowed_predicate(numbervars, [3]).
% text (strings live on the query's stack; atoms are made by the checked versions above)
allowed_predicate(atom_length, [2]).
allowed_predicate(string_length, [2]).
allowed_predicate(string_concat, [3]).
allowed_predicate(string_chars, [2]).
allowed_predicate(string_codes, [2]).
allowed_predicate(string_code, [3]).
allowed_predicate(number_codes, [2]).
allowed_predicate(number_string, [2]).
allowed_predicate(split_string, [4]).
allowed_predicate(sub_string, [5]).
allowed_predicate(string_lower, [2]).
allowed_predicate(string_upper, [2]).
allowed_predicate(char_code, [2]).
allowed_predicate(char_type, [2]).
allowed_predicate(code_type, [2]).
% lists
allowed_predicate(length, [2]).
allowed_predicate(member, [2]).
allowed_predicate(memberchk, [2]).
allowed_predicate(append, [2, 3]).
allowed_predicate(nth0, [3]).
allowed_predicate(nth1, [3]).
allowed_predicate(last, [2]).
allowed_predicate(reverse, [2]).
allowed_predicate(msort, [2]).
allowed_predicate(sort, [2, 4]).
allowed_predicate(keysort, [2]).
allowed_predicate(list_to_set, [2]).
allowed_predicate(sum_list, [2]).
allowed_predicate(max_list, [2]).
allowed_predicate(min_list, [2]).
allowed_predicate(max_member, [2]).
allowed_predicate(min_member, [2]).
allowed_predicate(delete, [3]).
allowed_predicate(subtract, [3]).
allowed_predicate(intersection, [3]).
allowed_predicate(union, [3]).
allowed_predicate(select, [3]).
allowed_predicate(selectchk, [3]).
allowed_predicate(permutation, [2]).
allowed_predicate(flatten, [2]).
allowed_predicate(sumlist, [2]).
allowed_predicate(pairs_keys_values, [3]).
allowed_predicate(pairs_keys, [2]).
allowed_predicate(pairs_values, [2]).
% time
allowed_predicate(get_time, [1]).
% the manipulation reasoning (module manipulation)
allowed_predicate(object_classification, [3]).
allowed_predicate(action_type, [3]).
allowed_predicate(determine_goal_region, [1]).
allowed_predicate(valid_region, [3]).
allowed_predicate(fixed_because, [2]).
allowed_predicate(manipulation_region, [4]).
allowed_predicate(task_knowledge, [4]).
allowed_predicate(grasp_region, [4]).
allowed_predicate(place_region, [3]).
allowed_predicate(gripper, [3]).
allowed_predicate(goal_object, [1]).
% task-level knowledge (module task)
allowed_predicate(effective_class, [3]).
allowed_predicate(goal_infeasible, [2]).
allowed_predicate(infeasibility_message, [3]).
allowed_predicate(clearing_plan, [2]).
allowed_predicate(max_clearing_depth, [1]).
allowed_predicate(purpose_text, [2]).
% the scene's individuals (module ontology) and the world facts (module world_state)
allowed_predicate(individual, [2]).
allowed_predicate(individual_of, [2]).
allowed_predicate(value, [3]).
allowed_predicate(related, [3]).
allowed_predicate(scene_loaded, [1]).
allowed_predicate(world_body, [5]).
allowed_predicate(world_goal, [2]).
allowed_predicate(world_physics, [2]).
allowed_predicate(world_bounds, [4]).
% RDF queries over K
allowed_predicate(rdf, [3, 4]).
allowed_predicate(rdf_has, [3, 4]).
allowed_predicate(rdf_reachable, [3]).
allowed_predicate(rdfs_individual_of, [2]).
allowed_predicate(rdfs_subclass_of, [2]).
allowed_predicate(rdfs_subproperty_of, [2]).
allowed_predicate(rdfs_label, [2]).
allowed_predicate(rdf_equal, [2]).
allowed_predicate(rdf_global_id, [2]).
allowed_predicate(rdf_current_prefix, [2]).

%   RDF queries may name resources as Prefix:Local (rdf(S, rdf:type, owl:'Class')),
%   as in code compiled with the prefixes declared: such arguments are
%   expanded when the query is checked.

rdf_predicate(Name) :-
    sub_atom(Name, 0, _, _, rdf).

expand_prefix(Arg, IRI) :-
    nonvar(Arg),
    Arg = Prefix:Local,
    atom(Prefix),
    atom(Local),
    rdf_current_prefix(Prefix, _),
    !,
    rdf_global_id(Prefix:Local, IRI).
expand_prefix(Arg, Arg).

%!  recover(+Ball, ?Catcher, :Recovery) is nondet.
%
%   The recovery of a client's catch/3: stop exceptions go on.

:- meta_predicate recover(?, ?, 0).

recover(Ball, _, _) :-
    stop_exception(Ball),
    !,
    throw(Ball).
recover(Ball, Catcher, Recovery) :-
    Ball = Catcher,
    !,
    call(Recovery).
recover(Ball, _, _) :-
    throw(Ball).

%!  bounded_is(?Value, +Expression) is semidet.
%
%   Value is Expression, as is/2, evaluated bottom-up so that no integer of
%   more than max_integer_bits/1 bits is computed.
%
%   @error resource_error(max_integer_bits(Bits)) for a bigger result.

bounded_is(Value, Expression) :-
    bounded_eval(Expression, V),
    Value = V.

%!  bounded_compare(+Op, +A, +B) is semidet.
%
%   Arithmetic comparison A Op B, with both sides evaluated by bounded_is/2.

bounded_compare(Op, A, B) :-
    bounded_eval(A, VA),
    bounded_eval(B, VB),
    call(Op, VA, VB).

bounded_eval(E, _) :-
    var(E),
    !,
    instantiation_error(E).
bounded_eval(E, E) :-
    number(E),
    !.
bounded_eval([X], V) :-
    !,
    bounded_eval(X, V0),
    V is [V0].
bounded_eval(E, V) :-
    compound(E),
    !,
    compound_name_arguments(E, F, Args),
    maplist(bounded_eval, Args, Values),
    check_growth(F, Values),
    compound_name_arguments(E1, F, Values),
    V is E1,
    check_bits(V).
bounded_eval(E, V) :-
    V is E,
    check_bits(V).

check_growth(F, [A, B]) :-
    memberchk(F, [**, ^]),
    !,
    (   rational(A), integer(B), abs(B) > 1, \+ memberchk(A, [0, 1, -1])
    ->  bits(A, BitsA),
        Bits is BitsA * abs(B),
        check_bit_count(Bits)
    ;   true
    ).
check_growth(<<, [A, B]) :-
    !,
    (   integer(A), integer(B), B > 0
    ->  bits(A, BitsA),
        Bits is BitsA + B,
        check_bit_count(Bits)
    ;   true
    ).
check_growth(*, [A, B]) :-
    !,
    (   rational(A), rational(B)
    ->  bits(A, BitsA),
        bits(B, BitsB),
        Bits is BitsA + BitsB,
        check_bit_count(Bits)
    ;   true
    ).
check_growth(_, _).

bits(N, Bits) :-
    (   integer(N)
    ->  (   N =:= 0 -> Bits = 1 ; Bits is msb(abs(N)) + 1 )
    ;   rational(N, Num, Den),
        bits(Num, B1),
        bits(Den, B2),
        Bits is B1 + B2
    ).

check_bits(V) :-
    (   rational(V)
    ->  bits(V, Bits),
        check_bit_count(Bits)
    ;   true
    ).

check_bit_count(Bits) :-
    max_integer_bits(Max),
    (   Bits =< Max
    ->  true
    ;   throw(error(resource_error(max_integer_bits(Max)), context(arithmetic, about(Bits, bits))))
    ).

%!  bounded_atom(:Goal, ?Atom, +Texts) is nondet.
%
%   Calls Goal, which makes Atom from Texts when Atom is unbound; the texts
%   are first checked to be at most max_atom_length/1 characters together.
%
%   @error resource_error(max_atom_length(Max)) for longer texts.

:- meta_predicate bounded_atom(0, ?, ?).

bounded_atom(Goal, Atom, Texts) :-
    (   var(Atom)
    ->  text_length_bound(Texts, 0, _)
    ;   true
    ),
    call(Goal).

%!  bounded_list_concat(?List, +Separator, ?Atom) is det.
%
%   atomic_list_concat/3, with the atom made bounded as by bounded_atom/3
%   and the split mode's atoms bounded by Atom itself.

bounded_list_concat(List, Separator, Atom) :-
    (   var(Atom)
    ->  text_length_bound([Separator|List], 0, _)
    ;   true
    ),
    atomic_list_concat(List, Separator, Atom).

text_length_bound(Texts, _, _) :-
    \+ is_list(Texts),
    !.
text_length_bound([], Length, Length).
text_length_bound([T|Ts], Length0, Length) :-
    text_length(T, N),
    Length1 is Length0 + N,
    max_atom_length(Max),
    (   Length1 =< Max
    ->  true
    ;   throw(error(resource_error(max_atom_length(Max)), context(atom, _)))
    ),
    text_length_bound(Ts, Length1, Length).

text_length(T, 0) :-
    var(T),
    !.
text_length(T, N) :-
    is_list(T),
    !,
    length(T, N).
text_length(T, N) :-
    atomic(T),
    !,
    (   string(T) -> string_length(T, N)
    ;   atom(T) -> atom_length(T, N)
    ;   number(T), \+ integer(T) -> N = 32
    ;   integer(T) -> N is msb(abs(T) + 1) // 3 + 2
    ;   N = 0
    ).
text_length(T, N) :-
    term_size(T, Cells),
    N is Cells * 8.

%   format/3 output: an atom is made through a string of bounded length.

format_sink(Sink, _, _) :-
    var(Sink),
    !,
    refuse('format/3 with an unbound output').
format_sink(atom(A), query_guard:bounded_atom(atom_string(A, S), A, [S]), string(S)) :- !.
format_sink(string(S), true, string(S)) :- !.
format_sink(codes(C), true, codes(C)) :- !.
format_sink(codes(C, T), true, codes(C, T)) :- !.
format_sink(chars(C), true, chars(C)) :- !.
format_sink(chars(C, T), true, chars(C, T)) :- !.
format_sink(Sink, _, _) :-
    format(atom(What), "format/3 to ~q (only atom/1, string/1, codes/1,2 and chars/1,2)", [Sink]),
    refuse(What).

format_spec(Format) :-
    (   atom(Format) -> atom_codes(Format, Codes)
    ;   string(Format) -> string_codes(Format, Codes)
    ;   is_list(Format), maplist(integer, Format) -> Codes = Format
    ;   refuse('format/3 with a format that is not a text known when the query is checked')
    ),
    format_directives(Codes).

format_directives([]).
format_directives([0'~|Codes]) :-
    !,
    directive_argument(Codes, Rest),
    (   Rest = [D|More], safe_directive(D)
    ->  format_directives(More)
    ;   Rest = [D|_]
    ->  format(atom(What), "format/3 directive ~~~c", [D]),
        refuse(What)
    ;   refuse('format/3 with a format that ends in ~')
    ).
format_directives([_|Codes]) :-
    format_directives(Codes).

directive_argument([0'`, _|Rest], Rest) :- !.
directive_argument(Codes, Rest) :-
    digits(Codes, Digits, Rest),
    (   Digits == []
    ->  true
    ;   number_codes(N, Digits),
        (   N =< 1000
        ->  true
        ;   refuse('format/3 with a numeric argument over 1000')
        )
    ).

digits([C|Cs], [C|Ds], Rest) :-
    code_type(C, digit),
    !,
    digits(Cs, Ds, Rest).
digits(Rest, [], Rest).

safe_directive(D) :-
    memberchk(D, `awpqdDsefgncrRti|+~`).
