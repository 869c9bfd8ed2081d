:- module(query_server,
          [ qs_configure/4,             % +TimeLimit, +IdleTimeout, +MaxOpen, +MaxSolutions
            qs_open/5,                  % +Id, +Mode, +Text, -Status, -Message
            qs_next/3,                  % +Id, -Status, -Solution
            qs_finish/1,                % +Id
            qs_reap/1,                  % -Reaped
            qs_open_count/1,            % -Count
            qs_message/2                % +Exception, -Message
          ]).
:- use_module(library(sandbox)).
:- use_module(library(http/json)).
:- use_module(reasoner_user, []).
:- use_module(library(semweb/rdf_sandbox)).     % after rdf_db: declares it safe

/** <module> json_prolog-compatible query server

Generic Prolog queries from clients, identified by a client-chosen id, in the
two modes of KnowRob's json_prolog: `all` computes every solution when the
query is opened, `incremental` computes one solution per qs_next/3 in its own
engine, so that any number of incremental queries may be open at once.
Unlike json_prolog:

  - a query is parsed and checked when it is opened: syntax errors and
    unsafe goals are reported by qs_open/4 (`error(Message)`);
  - every goal runs in module reasoner_user under library(sandbox): no
    shell, halt, file or network I/O, and no change to the reasoner's
    modules;
  - each call (opening in `all` mode, each next solution in `incremental`
    mode) runs under a time limit and in an engine with a bounded stack;
  - queries idle for longer than the idle timeout are reaped by qs_reap/1.

Solutions are JSON objects mapping each named variable (those not starting
with `_`) to its value: numbers as JSON numbers (floats written so that they
read back identically), atoms and strings as JSON strings, lists as arrays,
other terms as their quoted text, unbound variables as null.
*/

:- dynamic config/4,                    % TimeLimit, IdleTimeout, MaxOpen, MaxSolutions
           open_query/3,                % Id, State, LastUsed
           safe_goal_cache/1.           % Goal (numbervar'ed), proven safe

:- meta_predicate timed(0).

config(1.0, 60.0, 256, 100000).

engine_stack_limit(268435456).

%!  qs_configure(+TimeLimit, +IdleTimeout, +MaxOpen, +MaxSolutions) is det.
%
%   Sets the per-call time limit (s), the idle timeout (s), the maximum
%   number of open queries and of solutions of an `all` query.
%
%   @error type_error or domain_error for non-positive values.

qs_configure(TimeLimit, IdleTimeout, MaxOpen, MaxSolutions) :-
    positive_number(TimeLimit),
    positive_number(IdleTimeout),
    must_be(positive_integer, MaxOpen),
    must_be(positive_integer, MaxSolutions),
    retractall(config(_, _, _, _)),
    assertz(config(TimeLimit, IdleTimeout, MaxOpen, MaxSolutions)).

positive_number(X) :-
    must_be(number, X),
    (   X > 0 -> true ; domain_error(positive_number, X) ).

%!  qs_open(+Id, +Mode, +Text, -Status, -Message) is det.
%
%   Opens query Text (a string, final full stop optional) under Id in Mode
%   (`all` or `incremental`). Status is `ok` (Message "") or `error` with
%   Message a string saying what was wrong: empty or duplicate id, too many
%   open queries, syntax error, unsafe goal, or, in `all` mode, an exception
%   or the time limit while computing the solutions.

qs_open(Id, Mode, Text, Status, Message) :-
    catch(open_checked(Id, Mode, Text), error(query(Message0), _), true),
    (   var(Message0)
    ->  Status = ok, Message = ""
    ;   Status = error, Message = Message0
    ).

%!  qs_message(+Exception, -Message) is det.
%
%   Message is the text SWI-Prolog prints for Exception.

qs_message(E, Message) :-
    message_string(E, Message).

open_checked(Id, Mode, Text) :-
    check_new_id(Id),
    parse_query(Text, Goal, Bindings),
    check_safe(Goal),
    get_time(Now),
    (   Mode == all
    ->  all_solutions(Goal, Bindings, Solutions),
        assertz(open_query(Id, solutions(Solutions), Now))
    ;   Mode == incremental
    ->  engine_stack_limit(Stack),
        engine_create(Bindings, timed(reasoner_user:Goal), Engine,
                      [stack_limit(Stack)]),
        assertz(open_query(Id, engine(Engine), Now))
    ;   fail_query("unknown mode ~q (expected all or incremental)", [Mode])
    ).

check_new_id(Id) :-
    (   Id == "" -> fail_query("empty query id", []) ; true ),
    (   open_query(Id, _, _) -> fail_query("query id '~w' is already open", [Id]) ; true ),
    config(_, _, MaxOpen, _),
    qs_open_count(Count),
    (   Count >= MaxOpen
    ->  fail_query("too many open queries (~d): finish some first", [MaxOpen])
    ;   true
    ).

parse_query(Text, Goal, Bindings) :-
    catch(term_string(Goal, Text, [variable_names(Names), module(reasoner_user)]),
          E, fail_query("syntax error in query '~s': ~s", [Text, message(E)])),
    (   var(Goal) -> fail_query("query '~s' is not a goal", [Text]) ; true ),
    (   callable(Goal) -> true ; fail_query("query '~s' is not callable", [Text]) ),
    exclude(underscore_name, Names, Bindings).

underscore_name(Name = _) :-
    sub_atom(Name, 0, 1, _, '_').

check_safe(Goal) :-
    (   sub_term(Sub, Goal), nonvar(Sub), changes_reasoner(Sub, What)
    ->  fail_query("refused unsafe goal: ~w", [What])
    ;   true
    ),
    (   known_safe(Goal)
    ->  true
    ;   catch(safe_goal(reasoner_user:Goal), E,
              fail_query("refused unsafe goal: ~s", [message(E)])),
        remember_safe(Goal)
    ).

%   The sandbox's call-graph analysis costs milliseconds; goals already
%   proven safe are remembered (up to 1000 distinct goals, as variants).

known_safe(Goal) :-
    copy_term(Goal, Key),
    numbervars(Key, 0, _),
    safe_goal_cache(Key).

remember_safe(Goal) :-
    copy_term(Goal, Key),
    numbervars(Key, 0, _),
    (   predicate_property(safe_goal_cache(_), number_of_clauses(N)), N >= 1000
    ->  retractall(safe_goal_cache(_))
    ;   true
    ),
    assertz(safe_goal_cache(Key)).

%   library(sandbox) trusts the clauses of loaded modules, so it would let a
%   query call the reasoner's own state-changing predicates or assert into
%   the query module: those are refused here.

changes_reasoner(Module:_, What) :-
    atom(Module),
    reasoner_module(Module),
    format(string(What), "it calls into the reasoner's module ~w", [Module]).
changes_reasoner(Term, What) :-
    compound(Term),
    compound_name_arity(Term, Name, Arity),
    database_change(Name/Arity),
    format(string(What), "~w/~w changes the knowledge base", [Name, Arity]).

reasoner_module(world_state).
reasoner_module(ontology).
reasoner_module(query_server).

database_change(assert/1).
database_change(asserta/1).
database_change(assertz/1).
database_change(asserta/2).
database_change(assertz/2).
database_change(retract/1).
database_change(retractall/1).
database_change(abolish/1).
database_change(abolish/2).

all_solutions(Goal, Bindings, Solutions) :-
    config(_, _, _, MaxSolutions),
    Limit is MaxSolutions + 1,
    engine_stack_limit(Stack),
    engine_create(Solutions0,
                  timed(findall(Bindings, limit(Limit, reasoner_user:Goal), Solutions0)),
                  Engine, [stack_limit(Stack)]),
    config(TimeLimit, _, _, _),
    catch(call_cleanup(next_within(Engine, TimeLimit, Answer), engine_destroy(Engine)),
          E, fail_query("query failed: ~s", [message(E)])),
    Answer = the(AllBindings),
    (   length(AllBindings, N), N > MaxSolutions
    ->  fail_query("more than ~d solutions: use INCREMENTAL mode", [MaxSolutions])
    ;   maplist(bindings_json, AllBindings, Solutions)
    ).

next_within(Engine, TimeLimit, Answer) :-
    engine_post(Engine, time_limit(TimeLimit)),
    (   engine_next(Engine, Result) -> Answer = the(Result) ; Answer = none ).

%!  qs_next(+Id, -Status, -Solution) is det.
%
%   Status is `ok` with Solution the JSON text of the next solution,
%   `no_solution` when there are no more, `wrong_id` for an unknown Id, or
%   `query_failed` with Solution the error message (incremental queries
%   only: an exception or the time limit).

qs_next(Id, Status, Solution) :-
    (   retract(open_query(Id, State, _))
    ->  get_time(Now),
        next_of(State, Status, Solution, NewState),
        assertz(open_query(Id, NewState, Now))
    ;   Status = wrong_id, Solution = ""
    ).

next_of(solutions([Json|Rest]), ok, Json, solutions(Rest)) :- !.
next_of(solutions([]), no_solution, "", solutions([])).
next_of(exhausted, no_solution, "", exhausted).
next_of(engine(Engine), Status, Solution, NewState) :-
    config(TimeLimit, _, _, _),
    catch(next_within(Engine, TimeLimit, Answer), E, true),
    (   nonvar(E)
    ->  message_string(E, Solution), Status = query_failed,
        destroy_engine(Engine), NewState = exhausted
    ;   Answer = the(B)
    ->  bindings_json(B, Solution), Status = ok, NewState = engine(Engine)
    ;   Status = no_solution, Solution = "",
        destroy_engine(Engine), NewState = exhausted
    ).

%!  qs_finish(+Id) is det.
%
%   Ends query Id and frees its engine; `*` ends all open queries. An unknown
%   Id is ignored.

qs_finish(Id) :-
    (   Id == "*"
    ->  forall(retract(open_query(_, State, _)), free_state(State))
    ;   forall(retract(open_query(Id, State, _)), free_state(State))
    ).

%!  qs_reap(-Reaped) is det.
%
%   Finishes every query idle for longer than the idle timeout; Reaped is
%   how many.

qs_reap(Reaped) :-
    config(_, Idle, _, _),
    get_time(Now),
    Oldest is Now - Idle,
    findall(Id, ( open_query(Id, _, Last), Last < Oldest ), Ids),
    maplist(qs_finish, Ids),
    length(Ids, Reaped).

%!  qs_open_count(-Count) is det.
%
%   The number of open queries.

qs_open_count(Count) :-
    aggregate_all(count, open_query(_, _, _), Count).

free_state(engine(Engine)) :- !, destroy_engine(Engine).
free_state(_).

destroy_engine(Engine) :-
    catch(engine_destroy(Engine), _, true).

%   timed(:Goal) runs in the engine: each solution must be found within the
%   time limit posted with engine_post/2 before each engine_next/2.

timed(Goal) :-
    (   arm, call(Goal), disarm, ( true ; arm, fail )
    ;   disarm, fail
    ).

arm :-
    engine_fetch(time_limit(Seconds)),
    alarm(Seconds, throw(time_limit_exceeded(Seconds)), Id, [remove(true)]),
    nb_setval(query_server_alarm, Id).

disarm :-
    nb_getval(query_server_alarm, Id),
    catch(remove_alarm(Id), _, true).

bindings_json(Bindings, Json) :-
    maplist(binding_pair, Bindings, Pairs),
    dict_pairs(Dict, json, Pairs),
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])).

binding_pair(Name = Value, Name - Json) :-
    json_value(Value, Json).

json_value(V, null) :- var(V), !.
json_value(V, Text) :- cyclic_term(V), !, format(string(Text), "~W", [V, [max_depth(10)]]).
json_value(V, V) :- integer(V), !.
json_value(V, J) :- float(V), !, ( catch(V =:= V, _, fail), abs(V) < inf -> J = V ; format(string(J), "~w", [V]) ).
json_value(V, S) :- atom(V), !, atom_string(V, S).
json_value(V, V) :- string(V), !.
json_value(V, J) :- is_list(V), !, maplist(json_value, V, J).
json_value(V, S) :- format(string(S), "~q", [V]).

message_string(E, String) :-
    (   E = time_limit_exceeded(Seconds)
    ->  format(string(String), "time limit of ~w s exceeded", [Seconds])
    ;   message_to_codes(E, Codes)
    ->  string_codes(String, Codes)
    ;   format(string(String), "~q", [E])
    ).

message_to_codes(E, Codes) :-
    catch('$messages':translate_message(E, Lines, []), _, fail),
    with_output_to(codes(Codes0), print_message_lines(current_output, '', Lines)),
    trim_codes(Codes0, Codes).

trim_codes(Codes0, Codes) :-
    string_codes(S0, Codes0),
    split_string(S0, "", " \n\t", [S]),
    string_codes(S, Codes).

fail_query(Format, Args0) :-
    maplist(expand_message, Args0, Args),
    format(string(Message), Format, Args),
    throw(error(query(Message), _)).

expand_message(message(E), S) :- !, message_string(E, S).
expand_message(A, A).
