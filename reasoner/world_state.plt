:- use_module(world_state).
:- use_module(geometry).
:- use_module(test_world).

:- begin_tests(world_state, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(replace_and_read, P == pose(1.0, 1.0, 0.0)) :-
    set_fixture_world([crate-pose(1.0, 1.0, 0.0)]),
    world_body(crate, P, _, _, _).
test(unknown_body_rejected_and_nothing_lost, P == pose(1.0, 1.0, 0.0)) :-
    set_fixture_world([crate-pose(1.0, 1.0, 0.0)]),
    fixture_world([crate-pose(3.0, 3.0, 0.0)], world(Bodies, G, Ph)),
    catch(replace_world(world([body(ufo, pose(0,0,0), size(1,1,1), 1, false)|Bodies], G, Ph)),
          error(existence_error(scene_individual, ufo), _), true),
    world_body(crate, P, _, _, _).
test(missing_scene_object, error(existence_error(world_body, crate))) :-
    fixture_world(world(Bodies, G, Ph)),
    exclude([body(N,_,_,_,_)]>>(N == crate), Bodies, Rest),
    replace_world(world(Rest, G, Ph)).
test(non_positive_size, error(domain_error(positive(size(crate)), 0.0))) :-
    fixture_world(world(Bodies, G, Ph)),
    select(body(crate, P, _, M, A), Bodies, Rest),
    replace_world(world([body(crate, P, size(0.0, 1, 1), M, A)|Rest], G, Ph)).
test(nan_pose, error(domain_error(finite_number(pose(crate)), _))) :-
    fixture_world(world(Bodies, G, Ph)),
    select(body(crate, _, S, M, A), Bodies, Rest),
    Nan is nan,
    replace_world(world([body(crate, pose(Nan, 0, 0), S, M, A)|Rest], G, Ph)).
test(duplicate_names, error(domain_error(unique_body_names, _))) :-
    fixture_world(world([B|Bodies], G, Ph)),
    replace_world(world([B, B|Bodies], G, Ph)).
test(not_a_world, error(type_error(world, foo))) :-
    replace_world(foo).

test(move_bodies_moves_only_them_in_the_worlds_order, [Names, P] == [Names0, pose(2.0, 1.5, 0.5)]) :-
    fixture_world(World),
    replace_world(World, G0),
    findall(N, world_body(N, _, _, _, _), Names0),
    move_bodies(G0, [move(crate, pose(2.0, 1.5, 0.5))], G1),
    G1 > G0,
    findall(N, world_body(N, _, _, _, _), Names),
    world_body(crate, P, _, _, _).
test(move_bodies_fails_on_a_world_changed_since, Moved-P == false-pose(1.0, 1.0, 0.0)) :-
    set_fixture_world([crate-pose(1.0, 1.0, 0.0)]),
    fixture_world(World),
    replace_world(World, G0),
    set_fixture_world([crate-pose(1.0, 1.0, 0.0)]),  % another client: a world of its own
    (   move_bodies(G0, [move(crate, pose(3.0, 3.0, 0.0))], _) -> Moved = true ; Moved = false ),
    world_body(crate, P, _, _, _).
test(move_bodies_fails_after_clear_world, fail) :-
    fixture_world(World),
    replace_world(World, G0),
    clear_world,
    move_bodies(G0, [], _).
test(a_move_of_an_unknown_body_moves_nothing, P == pose(1.0, 1.0, 0.0)) :-
    fixture_world([crate-pose(1.0, 1.0, 0.0)], World),
    replace_world(World, G0),
    catch(move_bodies(G0, [move(crate, pose(3.0, 3.0, 0.0)), move(ufo, pose(0.0, 0.0, 0.0))], _),
          error(existence_error(world_body, ufo), _), true),
    world_body(crate, P, _, _, _).
test(a_move_to_a_nan_pose_moves_nothing, P == pose(1.0, 1.0, 0.0)) :-
    fixture_world([crate-pose(1.0, 1.0, 0.0)], World),
    replace_world(World, G0),
    Nan is nan,
    catch(move_bodies(G0, [move(trolley, pose(1.0, 0.0, 0.0)), move(crate, pose(Nan, 0.0, 0.0))], _),
          error(domain_error(finite_number(pose(crate)), _), _), true),
    world_body(crate, P, _, _, _),
    world_body(trolley, pose(2.0, 0.0, 0.0), _, _, _).
test(not_a_move, error(type_error(move, crate))) :-
    fixture_world(World),
    replace_world(World, G0),
    move_bodies(G0, [crate], _).

test(bodies_near_a_box_are_every_body_that_overlaps_it_in_the_worlds_order) :-
    forall(member(Least, [0, 1000]),     % the fixture world gridded, then scanned
           setup_call_cleanup(grid_worlds_of(Least, Saved),
                              near_bodies_overlap_randomly,
                              grid_as_before(Saved))).
test(a_moved_body_is_near_where_it_went_not_where_it_was,
     [Near0-Near1 == []-[crate], setup(grid_worlds_of(0, Saved)), cleanup(grid_as_before(Saved))]) :-
    fixture_world(World),
    replace_world(World, G0),
    move_bodies(G0, [move(crate, pose(3.0, -3.0, 0.3))], _),
    near(box(0.0, 0.0, 0.0, 0.05, 0.05), [], Near0),
    near(box(3.0, -3.0, 0.0, 0.05, 0.05), [], Near1).
test(extra_bodies_join_in_the_worlds_order,
     [Near == [gripper_robot, crate, pillar], setup(grid_worlds_of(0, Saved)), cleanup(grid_as_before(Saved))]) :-
    set_fixture_world([]),
    near(box(0.0, 0.0, 0.0, 0.05, 0.05), [pillar, gripper_robot], Near).
test(a_box_of_too_many_cells_is_near_every_body,
     [Near == All, setup(grid_worlds_of(0, Saved)), cleanup(grid_as_before(Saved))]) :-
    set_fixture_world([]),
    findall(N, world_body(N, _, _, _, _), All),
    near(box(50.0, 50.0, 0.0, 20.0, 20.0), [], Near).

%   grid_worlds_of(+Least, -Saved): worlds of more than Least bodies are gridded from now on; Saved is how it was
%   (test/run_plunit.pl grids every world in its second pass). A world is gridded or not when it is stored whole:
%   both clear the world.
grid_worlds_of(Least, Saved) :-
    findall(L, world_state:grid_least_bodies_override(L), Saved),
    retractall(world_state:grid_least_bodies_override(_)),
    assertz(world_state:grid_least_bodies_override(Least)),
    clear_world.
grid_as_before(Saved) :-
    retractall(world_state:grid_least_bodies_override(_)),
    forall(member(L, Saved), assertz(world_state:grid_least_bodies_override(L))),
    clear_world,
    set_fixture_world([]).

near(Box, Extra, Names) :-
    findall(N, world_body_near(Box, Extra, N, _, _, _, _), Names).

near_bodies_overlap_randomly :-
    set_fixture_world([crate-pose(0.3, -0.2, 0.7), trolley-pose(1.1, 0.4, 2.0)]),
    findall(N, world_body(N, _, _, _, _), Order),
    set_random(seed(1)),
    forall(between(1, 300, _),
           ( random_box(Box),
             overlapping(Box, Overlapping),
             near(Box, [], Near),
             subtract(Overlapping, Near, Missed),
             assertion(Missed == []),
             assertion(in_order(Near, Order)) )).

random_box(box(X, Y, Yaw, Hx, Hy)) :-
    X is random_float*8 - 4, Y is random_float*8 - 4, Yaw is random_float*6.3 - 3.15,
    Hx is 0.01 + random_float*1.5, Hy is 0.01 + random_float*1.5.

overlapping(Box, Names) :-
    findall(N, ( world_body(N, pose(X, Y, Yaw), size(Hx, Hy, _), _, _),
                 boxes_overlap(Box, box(X, Y, Yaw, Hx, Hy)) ),
            Names).

%   in_order(+Sub, +Order): Sub is a subsequence of Order.
in_order([], _).
in_order([N|Ns], Order) :-
    append(_, [N|Rest], Order),
    !,
    in_order(Ns, Rest).

:- end_tests(world_state).
