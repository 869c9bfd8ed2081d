%   Runs every plunit test of the reasoner (the .plt files in reasoner/) one
%   by one and writes a JUnit XML report, so that catkin_test_results counts
%   them. Every test runs twice: as the reasoner runs, then with every world
%   gridded (world_state's grid of the bodies, which by default only worlds of
%   many bodies get), so that the grid is checked to give the same answers.
%
%       swipl test/run_plunit.pl REPORT.xml   (exit 0 when all pass, 1 otherwise)
:- use_module(library(plunit)).
:- use_module(library(sgml_write)).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Report]),
    !,
    source_file(main, Here),
    file_directory_name(Here, TestDir),
    atom_concat(TestDir, '/../reasoner', ReasonerDir),
    expand_file_name_in(ReasonerDir, '*.plt', Tests),
    forall(member(T, Tests), load_module_of(T)),
    load_test_files([]),
    findall(Unit:Name, plunit:current_test(Unit, Name, _, _, _), Cases),
    maplist(run_case(as_is), Cases, AsIs),
    assertz(world_state:grid_least_bodies_override(0)),
    maplist(run_case(gridded), Cases, Gridded),
    append(AsIs, Gridded, Results),
    write_report(Report, Results),
    include(failed_case, Results, Failures),
    length(Results, N), length(Failures, F), P is N - F,
    format("~d passed, ~d failed~n", [P, F]),
    (   F =:= 0 -> halt(0) ; halt(1) ).
main :-
    format(user_error, "usage: swipl test/run_plunit.pl REPORT.xml~n", []),
    halt(2).

expand_file_name_in(Dir, Pattern, Files) :-
    atomic_list_concat([Dir, '/', Pattern], Glob),
    expand_file_name(Glob, Files).

load_module_of(Plt) :-
    file_name_extension(Base, plt, Plt),
    file_name_extension(Base, pl, Pl),
    use_module(Pl).

run_case(as_is, Unit:Name, result(Unit, Name, Verdict, Seconds)) :-
    run_case(Unit:Name, Verdict, Seconds).
run_case(gridded, Unit:Name, result(Class, Name, Verdict, Seconds)) :-
    world_state:clear_world,            % the test's first world is stored whole, and so gridded
    atom_concat(Unit, ' (every world gridded)', Class),
    run_case(Unit:Name, Verdict, Seconds).

run_case(Unit:Name, Verdict, Seconds) :-
    get_time(T0),
    (   catch(run_tests(Unit:Name), _, fail)
    ->  Verdict = passed
    ;   Verdict = failed
    ),
    get_time(T1),
    Seconds is T1 - T0.

failed_case(result(_, _, failed, _)).

write_report(File, Results) :-
    length(Results, N),
    include(failed_case, Results, Failed),
    length(Failed, F),
    maplist(case_element, Results, Cases),
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       xml_write(Out, element(testsuite,
                                              [name=plunit, tests=N, failures=F, errors=0],
                                              Cases), []),
                       close(Out)).

case_element(result(Unit, Name, Verdict, Seconds),
             element(testcase, [classname=Unit, name=Name, time=Seconds], Body)) :-
    (   Verdict == passed
    ->  Body = []
    ;   Body = [element(failure, [message='plunit test failed (details above)'], [])]
    ).
