:- module(query_server,
          [ qs_option/2,                % ?Key, ?Value
            qs_set_option/2,            % +Key, +Value
            qs_open/5,                  % +Id, +Mode, +Text, -Status, -Message
            qs_next/3,                  % +Id, -Status, -Solution
            qs_finish/1,                % +Id
            qs_reap/1,                  % -Reaped
            qs_open_count/1,            % -Count
            qs_message/2,               % +Exception, -Message
            qs_stop/0
          ]).
:- use_module(library(http/json)).
:- use_module(library(time)).
:- use_module(query_guard).
:- use_module(reasoner_user, []).

/** <module> json_prolog-compatible query server

Generic Prolog queries from clients, identified by a client-chosen id, in the
two modes of KnowRob's json_prolog: `all` computes every solution when the
query is opened, `incremental` computes one solution per qs_next/3 in its own
engine, so that any number of incremental queries may be open at once.
Unlike json_prolog:

  - a query is parsed and checked when it is opened: syntax errors and
    goals outside the allow-list of module query_guard are reported by
    qs_open/5 (`error`, Message); no client goal can change the world, the
    ontology, this server's configuration or another client's query;
  - every goal runs in module reasoner_user; each call (opening in `all`
    mode, each next solution in `incremental` mode), the conversion of its
    answer to JSON included, runs under a time limit that client goals
    cannot catch;
  - the engines' stacks share one memory bound: a quarter for the `all`
    query being computed, the rest split evenly among the open incremental
    queries;
  - queries idle for longer than the idle timeout are reaped by qs_reap/1;
  - messages are cut to a readable length.

Solutions are JSON objects mapping each named variable (those not starting
with `_`) to its value: numbers as JSON numbers (floats written so that they
read back identically), atoms and strings as JSON strings, lists as arrays,
other terms as their quoted text, unbound variables as null.
*/

:- dynamic option_value/2,              % Key, Value (set by qs_set_option/2)
           open_query/3,                % Id, State, LastUsed
           running_engine/1,            % Engine computing a solution now
           stopping/0.                  % qs_stop/0 was called

:- meta_predicate timed(0).

%!  qs_stop is det.
%
%   Stops the query running now, from another thread (the node's signal
%   thread, on SIGINT/SIGTERM): it gets query_server_stop(shutdown), which
%   client goals cannot catch, and every call started later gets it at once.
%   Queries run in engines, and a signal to a thread does not reach the
%   engine it runs, so the running engine is signalled itself.

qs_stop :-
    (   stopping -> true ; assertz(stopping) ),
    forall(running_engine(Engine),
           catch(thread_signal(Engine, throw(query_server_stop(shutdown))), _, true)).

%   The configuration: each key with its default, its type and what it is.
%   The ROS node passes a parameter ~Key for every key it is given.

option_default(query_time_limit, 1.0, positive_number).     % s per call
option_default(idle_timeout, 60.0, positive_number).        % s before an open query is reaped
option_default(max_open_queries, 256, positive_integer).
option_default(max_solutions, 100000, positive_integer).    % of an `all` query
option_default(max_query_memory, 536870912, positive_integer). % bytes, all engines' stacks together
option_default(max_query_length, 100000, positive_integer). % characters of a query's text

min_engine_stack(1048576).
max_message_length(1000).
max_id_length(256).

%!  qs_option(?Key, ?Value) is nondet.
%
%   Value is the current value of configuration Key (see option_default/3
%   for the keys and their defaults).

qs_option(Key, Value) :-
    option_default(Key, Default, _),
    (   option_value(Key, Set) -> Value = Set ; Value = Default ).

%!  qs_set_option(+Key, +Value) is det.
%
%   Sets configuration Key to Value, a number or the text of one.
%
%   @error existence_error(query_server_option, Key) for an unknown key.
%   @error type_error(Type, Value) for a value of the wrong type.

qs_set_option(Key, Value0) :-
    must_be(atom, Key),
    (   option_default(Key, _, Type)
    ->  true
    ;   existence_error(query_server_option, Key)
    ),
    (   ( string(Value0) ; atom(Value0) ), catch(number_string(Value1, Value0), _, fail)
    ->  true
    ;   Value1 = Value0
    ),
    option_value_of_type(Type, Value1, Value),
    retractall(option_value(Key, _)),
    assertz(option_value(Key, Value)).

option_value_of_type(positive_number, Value0, Value) :-
    must_be(number, Value0),
    (   Value0 > 0 -> Value is float(Value0) ; domain_error(positive_number, Value0) ).
option_value_of_type(positive_integer, Value, Value) :-
    must_be(positive_integer, Value).

%!  qs_open(+Id, +Mode, +Text, -Status, -Message) is det.
%
%   Opens query Text (a string, final full stop optional) under Id in Mode
%   (`all` or `incremental`). Status is `ok` (Message "") or `error` with
%   Message a string saying what was wrong: empty, long or duplicate id,
%   too many open queries, empty, long or unreadable text, a goal the
%   allow-list refuses, or, in `all` mode, an exception or the time limit
%   while computing the solutions.

qs_open(Id, Mode, Text, Status, Message) :-
    catch(open_checked(Id, Mode, Text), error(query(Message0), _), true),
    (   var(Message0)
    ->  Status = ok, Message = ""
    ;   Status = error, cut_text(Message0, Message)
    ).

%!  qs_message(+Exception, -Message) is det.
%
%   Message is the text SWI-Prolog prints for Exception, cut to a readable
%   length.

qs_message(E, Message) :-
    message_string(E, Message).

open_checked(Id, Mode, Text) :-
    check_new_id(Id),
    parse_query(Text, Goal, Bindings),
    catch(guard_goal(Goal, Guarded), E,
          (   refusal_message(E, Why)
          ->  fail_query("refused: ~s", [Why])
          ;   throw(E)
          )),
    get_time(Now),
    (   Mode == all
    ->  all_solutions(Guarded, Bindings, Solutions),
        assertz(open_query(Id, solutions(Solutions), Now))
    ;   Mode == incremental
    ->  engine_stack(incremental, Stack),
        engine_create(Json, timed((reasoner_user:Guarded, bindings_json(Bindings, Json))), Engine,
                      [stack_limit(Stack)]),
        assertz(open_query(Id, engine(Engine), Now))
    ;   fail_query("unknown mode ~q (expected all or incremental)", [Mode])
    ).

check_new_id(Id) :-
    (   Id == "" -> fail_query("empty query id", []) ; true ),
    max_id_length(MaxId),
    (   string_length(Id, L), L > MaxId
    ->  fail_query("query id of ~d characters (at most ~d)", [L, MaxId])
    ;   true
    ),
    (   open_query(Id, _, _) -> fail_query("query id '~w' is already open", [Id]) ; true ),
    qs_option(max_open_queries, MaxOpen),
    qs_open_count(Count),
    (   Count >= MaxOpen
    ->  fail_query("too many open queries (~d): finish some first", [MaxOpen])
    ;   true
    ).

parse_query(Text, Goal, Bindings) :-
    qs_option(max_query_length, MaxLength),
    string_length(Text, Length),
    (   Length > MaxLength
    ->  fail_query("query of ~d characters (at most ~d: max_query_length)", [Length, MaxLength])
    ;   true
    ),
    (   split_string(Text, "", " \t\r\n", [""])
    ->  fail_query("empty query: give a goal, e.g. 'determine_goal_region(X)'", [])
    ;   true
    ),
    catch(term_string(Goal, Text, [variable_names(Names), module(reasoner_user),
                                   quasi_quotations(Quoted)]),
          E, fail_query("syntax error in query '~s': ~s", [excerpt(Text), message(E)])),
    (   Quoted == [] -> true ; fail_query("quasi quotations are not allowed in queries", []) ),
    (   var(Goal) -> fail_query("query '~s' is not a goal", [excerpt(Text)]) ; true ),
    (   callable(Goal) -> true ; fail_query("query '~s' is not callable", [excerpt(Text)]) ),
    exclude(underscore_name, Names, Bindings).

underscore_name(Name = _) :-
    sub_atom(Name, 0, 1, _, '_').

%!  engine_stack(+Mode, -Bytes) is det.
%
%   The stack limit of an engine: the `all` query gets a quarter of
%   max_query_memory, each of the max_open_queries incremental ones an even
%   share of the rest, at least min_engine_stack/1.

engine_stack(all, Bytes) :-
    qs_option(max_query_memory, Memory),
    min_engine_stack(Min),
    Bytes is max(Min, Memory // 4).
engine_stack(incremental, Bytes) :-
    qs_option(max_query_memory, Memory),
    qs_option(max_open_queries, MaxOpen),
    min_engine_stack(Min),
    Bytes is max(Min, (Memory - Memory // 4) // MaxOpen).

all_solutions(Goal, Bindings, Solutions) :-
    qs_option(max_solutions, MaxSolutions),
    Limit is MaxSolutions + 1,
    engine_stack(all, Stack),
    engine_create(Solutions0,
                  timed(( findall(Bindings, limit(Limit, reasoner_user:Goal), All),
                          length(All, N),
                          (   N > MaxSolutions
                          ->  throw(too_many_solutions(MaxSolutions))
                          ;   maplist(bindings_json, All, Solutions0)
                          ) )),
                  Engine, [stack_limit(Stack)]),
    catch(call_cleanup(next_within(Engine, Answer), engine_destroy(Engine)), E, true),
    (   var(E)
    ->  Answer = the(Solutions)
    ;   E = too_many_solutions(Max)
    ->  fail_query("more than ~d solutions: use INCREMENTAL mode", [Max])
    ;   fail_query("query failed: ~s", [message(E)])
    ).

next_within(Engine, Answer) :-
    qs_option(query_time_limit, TimeLimit),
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
    catch(next_within(Engine, Answer), E, true),
    (   nonvar(E)
    ->  message_string(E, Solution), Status = query_failed,
        destroy_engine(Engine), NewState = exhausted
    ;   Answer = the(Solution)
    ->  Status = ok, NewState = engine(Engine)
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
    qs_option(idle_timeout, Idle),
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
%   time limit posted with engine_post/2 before each engine_next/2. The
%   alarm is removed on every way out (solution, failure, exception), so
%   none is left to fire into later work.

timed(Goal) :-
    nb_setval(query_server_alarm, none),
    catch(timed_solutions(Goal), E, ( disarm, throw(E) )).

timed_solutions(Goal) :-
    arm,
    (   call(Goal),
        disarm,
        (   true
        ;   arm, fail
        )
    ;   disarm, fail
    ).

arm :-
    (   stopping -> throw(query_server_stop(shutdown)) ; true ),
    engine_fetch(time_limit(Seconds)),
    alarm(Seconds, throw(query_server_stop(time_limit(Seconds))), Alarm, []),
    nb_setval(query_server_alarm, Alarm),
    thread_self(Engine),
    assertz(running_engine(Engine)).

disarm :-
    nb_getval(query_server_alarm, Alarm),
    (   Alarm == none
    ->  true
    ;   nb_setval(query_server_alarm, none),
        thread_self(Engine),
        retractall(running_engine(Engine)),
        remove_alarm(Alarm)
    ).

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

%   Messages: exceptions are printed from a copy cut to a few levels, so
%   that a huge culprit term costs nothing, and the text is cut too.

message_string(E, String) :-
    (   E = query_server_stop(time_limit(Seconds))
    ->  format(string(String0), "time limit of ~w s exceeded", [Seconds])
    ;   E = query_server_stop(shutdown)
    ->  String0 = "the reasoner is shutting down"
    ;   E = error(resource_error(stack), _)
    ->  String0 = "the query ran out of its stack (its share of max_query_memory)"
    ;   shallow_error(E, Shallow),
        message_to_codes(Shallow, Codes)
    ->  string_codes(String0, Codes)
    ;   format(string(String0), "~W", [E, [quoted(true), max_depth(8)]])
    ),
    cut_text(String0, String).

message_to_codes(E, Codes) :-
    catch('$messages':translate_message(E, Lines, []), _, fail),
    with_output_to(codes(Codes0), print_message_lines(current_output, '', Lines)),
    trim_codes(Codes0, Codes).

shallow_error(error(Formal, Context), error(ShallowFormal, ShallowContext)) :-
    !,
    shallow(Formal, 8, ShallowFormal),
    (   nonvar(Context), Context = context(_, _)
    ->  shallow(Context, 8, ShallowContext)
    ;   true
    ).
shallow_error(E, Shallow) :-
    shallow(E, 8, Shallow).

shallow(T, _, T) :-
    \+ compound(T),
    !.
shallow(_, 0, '...') :- !.
shallow(T, _, '...') :-
    is_dict(T),
    !.
shallow(T, Depth, S) :-
    compound_name_arguments(T, Name, Args),
    D is Depth - 1,
    maplist([A, B]>>shallow(A, D, B), Args, ShallowArgs),
    compound_name_arguments(S, Name, ShallowArgs).

trim_codes(Codes0, Codes) :-
    string_codes(S0, Codes0),
    split_string(S0, "", " \n\t", [S]),
    string_codes(S, Codes).

cut_text(Text, Cut) :-
    max_message_length(Max),
    string_length(Text, Length),
    (   Length =< Max
    ->  Cut = Text
    ;   sub_string(Text, 0, Max, _, Start),
        More is Length - Max,
        format(string(Cut), "~s... (~d more characters)", [Start, More])
    ).

fail_query(Format, Args0) :-
    maplist(expand_message, Args0, Args),
    format(string(Message), Format, Args),
    throw(error(query(Message), _)).

expand_message(message(E), S) :- !, message_string(E, S).
expand_message(excerpt(Text), S) :- !, excerpt(Text, 200, S).
expand_message(A, A).

excerpt(Text, Max, Excerpt) :-
    string_length(Text, Length),
    (   Length =< Max
    ->  Excerpt = Text
    ;   sub_string(Text, 0, Max, _, Start),
        string_concat(Start, "...", Excerpt)
    ).
