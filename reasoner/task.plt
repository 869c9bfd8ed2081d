:- use_module(task).
:- use_module(test_world).
:- use_module(world_state).

% The fixture's goal region: centre (0, 0), radius 0.5. The trolley rolls along y (pushable from trolley_py
% and trolley_ny, regions 0.4 deep); the pillar is a FixedObject, the shelf anchored, the safe box too heavy.

:- begin_tests(effective_class, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(classes_at_the_start, Classes == [crate-free-none, pillar-fixed-predefined, safe_box-fixed-too_heavy,
                                       shelf-fixed-anchored, trolley-constrained-none, wagon-constrained-none]) :-
    set_fixture_world([]),
    findall(O-C-R, effective_class(O, C, R), Cs), msort(Cs, Classes).
test(rule_5_a_constrained_body_without_a_valid_region_is_fixed, [C, R] == [fixed, no_valid_region]) :-
    set_fixture_world([crate-pose(2.0, 0.75, 0.0), safe_box-pose(2.0, -0.75, 0.0)]),
    effective_class(trolley, C, R).
test(one_valid_region_is_enough, [C, R] == [constrained, none]) :-
    set_fixture_world([crate-pose(2.0, 0.75, 0.0)]),
    effective_class(trolley, C, R).
test(object_classification_keeps_the_paper_s_meaning, M == constrained) :-
    set_fixture_world([crate-pose(2.0, 0.75, 0.0), safe_box-pose(2.0, -0.75, 0.0)]),
    manipulation:object_classification(trolley, manipulatable, M).
test(unknown_object, error(existence_error(object, ghost))) :-
    effective_class(ghost, _, _).

:- end_tests(effective_class).

:- begin_tests(goal_infeasible, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(a_free_occupier_is_no_proof, fail) :-
    set_fixture_world([]),
    goal_infeasible(_, _).
test(free_goal_is_no_proof, fail) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0)]),
    goal_infeasible(_, _).
test(too_heavy, [O, F, M] == [safe_box, 490.5, 10.0]) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), safe_box-pose(0.6, 0.0, 0.0)]),
    goal_infeasible(O, fixed(too_heavy(F0, M))),
    F is round(F0*10)/10.
test(goal_inside_a_fixed_body, [nondet, R == goal_inside(pillar)]) :-
    % a pillar 1.6 m wide round the goal circle (radius 0.5)
    fixture_world([crate-pose(1.0, -1.0, 0.0), pillar-pose(0.1, 0.0, 0.0)], world(Bodies0, Goal, Physics)),
    select(body(pillar, Pose, _, Mass, Anchored), Bodies0, Others),
    replace_world(world([body(pillar, Pose, size(0.8, 0.8, 0.5), Mass, Anchored)|Others], Goal, Physics)),
    goal_infeasible(pillar, R).
test(a_fixed_body_on_the_goal_centre, R == fixed(predefined)) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), pillar-pose(0.1, 0.0, 0.0)]),
    goal_infeasible(pillar, R).
test(fixed_body_reaching_into_the_goal, R == fixed(predefined)) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), pillar-pose(0.45, 0.0, 0.0)]),
    goal_infeasible(pillar, R).
test(both_regions_blocked_by_fixed_bodies, R == stuck([blocked(trolley_ny, shelf), blocked(trolley_py, pillar)])) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, 0.75, 0.0),
                       shelf-pose(0.0, -0.75, 0.0)]),
    goal_infeasible(trolley, R0),
    R0 = stuck(Stops), msort(Stops, Sorted), R = stuck(Sorted).
test(both_pushes_run_into_fixed_bodies, R == stuck([obstructed(trolley_ny, pillar), obstructed(trolley_py, shelf)])) :-
    % pushed 1.0 m either way along y to clear the goal: the pillar and the shelf stand 1.2 m away
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, 1.2, 0.0),
                       shelf-pose(0.0, -1.2, 0.0)]),
    goal_infeasible(trolley, R0),
    R0 = stuck(Stops), msort(Stops, Sorted), R = stuck(Sorted).
test(a_push_that_clears_the_goal_first_is_no_proof, fail) :-
    % the push from trolley_py runs into the shelf, the one from trolley_ny leaves the goal (1.0 m up)
    % before it reaches the pillar, 1.8 m away
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, 1.8, 0.0),
                       shelf-pose(0.0, -1.2, 0.0)]),
    goal_infeasible(trolley, _).
test(a_region_taken_by_a_movable_body_is_no_proof, fail) :-
    % pushed up from trolley_ny it runs into the pillar; trolley_py's region holds the crate, which can be moved
    set_fixture_world([trolley-pose(0.0, 0.0, 0.0), crate-pose(0.0, 0.75, 0.0), pillar-pose(0.0, 1.2, 0.0)]),
    goal_infeasible(trolley, _).

% the trolley on the goal: pushed down (from trolley_py) it runs into the shelf; pushed up (from trolley_ny) into
% the wagon, which rolls along x and must travel 0.6 m to leave the trolley's way
test(a_chain_that_ends_in_fixed_bodies,
     R == stuck([obstructed(trolley_py, shelf),
                 obstructed(trolley_ny, wagon, stuck([blocked(wagon_nx, safe_box), blocked(wagon_px, pillar)]))])) :-
    % the wagon's regions lie in the pillar and the too heavy safe box
    wagon_chain_world([pillar-pose(0.55, 1.1, 0.0), safe_box-pose(-0.65, 1.1, 0.0)]),
    goal_infeasible(trolley, R0),
    sorted_stops(R0, R).
test(a_chain_whose_last_body_runs_into_a_fixed_one,
     R == stuck([obstructed(trolley_py, shelf),
                 obstructed(trolley_ny, wagon, stuck([blocked(wagon_px, pillar), obstructed(wagon_nx, pillar)]))])) :-
    wagon_chain_world([pillar-pose(0.55, 1.1, 0.0), safe_box-pose(-2.0, 2.0, 0.0)]),
    goal_infeasible(trolley, R0),
    sorted_stops(R0, R).
test(a_chain_whose_last_body_can_move_is_no_proof, fail) :-
    wagon_chain_world([pillar-pose(2.0, 2.0, 0.0), safe_box-pose(-2.0, 2.0, 0.0)]),
    goal_infeasible(_, _).
test(a_chain_longer_than_the_depth_is_no_proof, fail) :-
    wagon_chain_world([pillar-pose(0.55, 1.1, 0.0), safe_box-pose(-0.65, 1.1, 0.0)]),
    task:stuck(trolley, goal, 1, [], _).

:- end_tests(goal_infeasible).

:- begin_tests(infeasibility_message, [setup(load_fixture)]).

test(too_heavy, T == "goal occupied by 'safe_box': fixed (too heavy: 490.5 N of friction > maxPushForce 10.0 N)") :-
    infeasibility_message(safe_box, fixed(too_heavy(490.5, 10.0)), T).
test(stuck, T == "'trolley' cannot leave the goal: trolley_ny blocked by 'shelf', pushed from trolley_py it runs into 'pillar' (fixed)") :-
    infeasibility_message(trolley, stuck([blocked(trolley_ny, shelf), obstructed(trolley_py, pillar)]), T).
test(chain, T == "'trolley' cannot leave the goal: pushed from trolley_ny it runs into 'wagon' (movable, but wagon_nx blocked by 'safe_box', wagon_px blocked by 'pillar'), pushed from trolley_py it runs into 'shelf' (fixed)") :-
    infeasibility_message(trolley, stuck([obstructed(trolley_ny, wagon, stuck([blocked(wagon_nx, safe_box),
                                                                              blocked(wagon_px, pillar)])),
                                          obstructed(trolley_py, shelf)]), T).
test(chain_ending_in_a_body_without_action, T == "'trolley' cannot leave the goal: trolley_ny blocked by 'shelf', trolley_py blocked by 'wagon' (movable, but no part of it admits an action) (fixed)") :-
    infeasibility_message(trolley, stuck([blocked(trolley_ny, shelf), blocked(trolley_py, wagon, no_action)]), T).
test(goal_inside, T == "the goal region lies inside 'pillar' (fixed)") :-
    infeasibility_message(pillar, goal_inside(pillar), T).
test(anchored, T == "goal occupied by 'shelf': fixed (anchored)") :-
    infeasibility_message(shelf, fixed(anchored), T).

:- end_tests(infeasibility_message).

:- begin_tests(clearing_plan, [setup(load_fixture), cleanup(set_fixture_world([]))]).

% the trolley on the goal; its push from trolley_py (down) runs into the pillar 1.2 m below

test(a_direct_push_is_a_one_step_plan, Steps == [push(trolley, trolley_ny)]) :-
    set_fixture_world([crate-pose(1.5, -1.5, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, -1.2, 0.0)]),
    clearing_plan(Plan, _),
    maplist(step_summary, Plan, Steps).
test(a_blocker_in_the_path_is_moved_first, [Body, Purpose] == [crate, clear_path(trolley, trolley_ny)]) :-
    set_fixture_world([crate-pose(0.0, 0.75, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, -1.2, 0.0)]),
    clearing_plan([First, Second], Cost),
    First = push(Body, _, Dx, Dy, Distance, Purpose, box(_, _, _, _, _), _),
    Second = push(trolley, trolley_ny, _, _, _, free_goal, goal, _),
    abs(Dy) < 1.0e-9, abs(Dx) =:= 1.0,          % sideways: the shortest way out of the trolley's path
    Distance > 0.4, Distance < 0.5,             % 0.3 (trolley half width) + 0.1 (crate) + margin
    Cost > 0.
test(mutual_blockers_do_not_loop) :-
    % the trolley can go only down, pushed from trolley_py, where the crate is; the crate can go only down,
    % into the trolley (the pillar, the safe box and the shelf hold it on the other three sides)
    set_fixture_world([crate-pose(0.0, 0.75, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.5, 0.75, 0.0),
                       safe_box-pose(-0.6, 0.75, 0.0), shelf-pose(0.0, 1.3, 0.0)]),
    \+ goal_infeasible(_, _),                   % a movable body is in the way: no proof
    \+ clearing_plan(_, _).
test(no_plan_when_the_goal_is_free, fail) :-
    set_fixture_world([crate-pose(1.5, -1.5, 0.0)]),
    clearing_plan(_, _).
test(no_plan_when_infeasible, fail) :-
    set_fixture_world([crate-pose(1.5, -1.5, 0.0), trolley-pose(0.0, 0.0, 0.0), pillar-pose(0.0, 0.75, 0.0),
                       shelf-pose(0.0, -0.75, 0.0)]),
    clearing_plan(_, _).
test(a_chain_that_ends_in_fixed_bodies_has_no_plan, fail) :-
    wagon_chain_world([pillar-pose(0.55, 1.1, 0.0), safe_box-pose(-0.65, 1.1, 0.0)]),
    clearing_plan(_, _).
test(a_chain_whose_last_body_can_move_is_cleared_from_its_end,
     Steps == [push(wagon, clear_path(trolley, trolley_ny)), push(trolley, free_goal)]) :-
    wagon_chain_world([pillar-pose(2.0, 2.0, 0.0), safe_box-pose(-2.0, 2.0, 0.0)]),
    clearing_plan(Plan, _),
    findall(push(B, P), member(push(B, _, _, _, _, P, _, _), Plan), Steps).
test(two_occupiers_are_both_freed, Bodies == [crate, trolley]) :-
    set_fixture_world([crate-pose(0.45, 0.0, 0.0), trolley-pose(-0.2, 0.0, 0.0)]),
    clearing_plan(Plan, _),
    findall(B, member(push(B, _, _, _, _, free_goal, goal, _), Plan), Bs), msort(Bs, Bodies).

:- end_tests(clearing_plan).

% scenes/chain_3: the car on the goal, cart_1 in front of it, crate_1 in cart_1's region, crate_2 in crate_1's

:- begin_tests(clearing_plan_chain_3, [cleanup(load_fixture)]).

test(a_free_body_is_pushed_from_beside_a_body_in_a_corner_of_its_region,
     Steps == [push(crate_2, crate_2_ny), push(crate_1, crate_1_nx), push(crate_2, crate_2_ny),
               push(cart_1, cart_1_front), push(car, car_front)]) :-
    % chain_3 with crate_2 nudged 1 cm towards cart_1: its region crate_2_ny now reaches 1 cm into cart_1,
    % and the robot still has room to push it from the rest of the region
    chain_3_world([crate_2-pose(1.56, 1.45, 0.0)]),
    clearing_plan(Plan, _),
    maplist(step_summary, Plan, Steps).
test(chain_3_as_it_starts, Steps == [push(crate_2, crate_2_ny), push(crate_1, crate_1_nx),
                                     push(cart_1, cart_1_front), push(car, car_front)]) :-
    chain_3_world([]),
    clearing_plan(Plan, _),
    maplist(step_summary, Plan, Steps).
test(a_push_spot_keeps_clear_of_the_bodies_beside_the_face, [X, Y] =@= [1.49, 1.09]) :-
    chain_3_world([crate_2-pose(1.56, 1.45, 0.0)]),
    once(manipulation_region(crate_2, crate_2_ny, _, Region)),
    task:push_spot(s([], 0.0, 0.0), crate_2, Region, box(X0, Y0, _, _, _)),
    X is round(X0 * 100) / 100, Y is round(Y0 * 100) / 100.
test(no_push_spot_where_the_robot_does_not_fit, fail) :-
    % crate_2 pushed down onto the car: its region crate_2_ny lies in the car
    chain_3_world([crate_2-pose(1.2, 1.0, 0.0)]),
    once(manipulation_region(crate_2, crate_2_ny, _, Region)),
    task:push_spot(s([], 0.0, 0.0), crate_2, Region, _).

:- end_tests(clearing_plan_chain_3).

step_summary(push(Body, Element, _, _, _, _, _, _), push(Body, Element)).

%   chain_3_world(+Moves): the scene scenes/chain_3 with the bodies of Moves at other poses.
chain_3_world(Moves) :-
    module_property(task, file(File)),
    file_directory_name(File, Dir),
    atomic_list_concat([Dir, '/../owl/manipulation.owl'], TBox),
    atomic_list_concat([Dir, '/../scenes/chain_3/chain_3.owl'], Scene),
    load_ontology(TBox),
    load_scene(Scene),
    Start = [robot-pose(-2.2, -1.2, 0.0)-size(0.2, 0.2, 0.2)-1.0-false,
             car-pose(1.2, 0.6, 0.0)-size(0.5, 0.25, 0.2)-2.0-false,
             crate_1-pose(1.95, 1.35, 0.0)-size(0.15, 0.15, 0.15)-1.0-false,
             crate_2-pose(1.55, 1.45, 0.0)-size(0.15, 0.15, 0.15)-1.0-false,
             cart_1-pose(1.95, 0.6, 1.5707963267948966)-size(0.5, 0.25, 0.2)-2.0-false,
             pillar_1-pose(2.45, 0.6, 0.0)-size(0.15, 0.15, 0.4)-50.0-true,
             pillar_2-pose(1.95, 1.75, 0.0)-size(0.15, 0.15, 0.4)-50.0-true,
             wall_north-pose(0.0, 2.1, 0.0)-size(3.2, 0.1, 0.3)-50.0-true,
             wall_south-pose(0.0, -2.1, 0.0)-size(3.2, 0.1, 0.3)-50.0-true,
             wall_east-pose(3.1, 0.0, 0.0)-size(0.1, 2.2, 0.3)-50.0-true,
             wall_west-pose(-3.1, 0.0, 0.0)-size(0.1, 2.2, 0.3)-50.0-true],
    findall(body(N, Pose, Size, M, A),
            ( member(N-Pose0-Size-M-A, Start), ( memberchk(N-Pose, Moves) -> true ; Pose = Pose0 ) ),
            Bodies),
    replace_world(world(Bodies, goal(1.2, 0.6), physics(0.5, 9.81), bounds(-3.5, -2.5, 3.5, 2.5))).

wagon_chain_world(Moves) :-
    append([crate-pose(1.5, -1.5, 0.0), trolley-pose(0.0, 0.0, 0.0), shelf-pose(0.0, -1.2, 0.0),
            wagon-pose(0.0, 1.1, 0.0)], Moves, All),
    set_fixture_world(All).

sorted_stops(stuck(Stops0), stuck(Stops)) :-
    maplist(sorted_stop, Stops0, Stops1),
    msort(Stops1, Stops).

sorted_stop(Stop0, Stop) :-
    Stop0 =.. [Kind, Element, Body, Why0],
    !,
    ( Why0 = stuck(_) -> sorted_stops(Why0, Why) ; Why = Why0 ),
    Stop =.. [Kind, Element, Body, Why].
sorted_stop(Stop, Stop).
