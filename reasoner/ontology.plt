:- use_module(ontology).
:- use_module(test_world).

:- begin_tests(ontology, [setup(load_fixture)]).

test(individual_by_local_name) :-
    individual(crate, IRI),
    sub_atom(IRI, _, _, 0, '#crate').
test(subclass_instances, Ns == [pillar]) :-
    findall(N, individual_of(N, 'FixedObject'), Ns).
test(all_objects_through_subclasses, Ns == [crate, pillar, safe_box, shelf, trolley, wagon]) :-
    findall(N, individual_of(N, 'ObjectsType'), Ns0), msort(Ns0, Ns).
test(numeric_value, V == 0.5) :-
    value(goal_area, regionRadius, V).
test(missing_file, error(existence_error(source_sink, 'no/such.owl'))) :-
    load_ontology('no/such.owl').
test(malformed_file_named, [error(syntax_error(owl(File, _))), cleanup(load_fixture)]) :-
    module_property(test_world, file(F)), file_directory_name(F, Dir),
    atomic_list_concat([Dir, '/../owl/test/malformed/broken.owl'], Broken),
    load_ontology(Broken),
    sub_atom(File, _, _, 0, 'broken.owl').
memo_count(Count) :-
    aggregate_all(count, ontology:value_memo(_, _, _), V),
    aggregate_all(count, ontology:related_memo(_, _, _), R),
    aggregate_all(count, ontology:class_members(_, _), C),
    Count is V + R + C.

test(unknown_names_are_not_remembered, After == Before) :-
    value(goal_area, regionRadius, _),
    memo_count(Before),
    forall(between(1, 2000, I),
           (   format(atom(Name), "nobody_~d", [I]),
               \+ value(Name, regionRadius, _),
               \+ value(goal_area, Name, _),
               \+ related(Name, hasElement, _),
               \+ individual_of(_, Name)
           )),
    memo_count(After).
test(known_names_are_remembered, [setup(load_fixture), true(After > Before)]) :-
    memo_count(Before),
    ignore(value(crate, mass, _)),
    ignore(related(crate, hasElement, _)),
    memo_count(After).
test(scene_name, S == fixture_scene) :-
    scene_loaded(S).
test(another_scene_replaces_remembered_answers, [nondet, cleanup(load_fixture)]) :-
    value(goal_area, regionRadius, _),
    findall(N, individual_of(N, 'FixedObject'), [pillar]),
    related(trolley, hasElement, _),
    module_property(test_world, file(F)), file_directory_name(F, Dir),
    atomic_list_concat([Dir, '/../scenes/paper_room/paper_room.owl'], PaperRoom),
    load_scene(PaperRoom),
    \+ value(goal_area, regionRadius, _),
    \+ related(trolley, hasElement, _),
    findall(N, individual_of(N, 'FixedObject'), Fixed),
    Fixed \== [pillar],
    \+ individual_of(pillar, 'FixedObject'),
    related(car, hasElement, _).
test(a_name_is_tested_as_the_class_enumerates_it) :-
    forall(member(Class, ['ObjectsType', 'FixedObject', 'ManipulatableObject', 'Robot']),
           (   members_of_class(Class, Members),
               forall(member(N, [crate, trolley, pillar, gripper_robot, shelf, ufo]),
                      (   individual_of(N, Class)
                      ->  memberchk(N, Members)
                      ;   \+ memberchk(N, Members)
                      ))
           )).

:- end_tests(ontology).
