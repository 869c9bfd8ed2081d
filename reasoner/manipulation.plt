:- use_module(manipulation).
:- use_module(test_world).

:- begin_tests(object_classification, [setup(load_fixture)]).

test(free_object) :-
    object_classification(crate, T, M),
    T == manipulatable, M == free.
test(wheel_drive_makes_constrained) :-
    object_classification(trolley, T, M),
    T == manipulatable, M == constrained.
test(predefined_fixed) :-
    object_classification(pillar, fixed, none).
test(anchored_is_fixed, nondet) :-
    fixed_because(shelf, Why), Why == anchored.
test(too_heavy_is_fixed) :-
    object_classification(safe_box, T, _), T == fixed,
    fixed_because(safe_box, Why), Why == too_heavy.
test(enumerates_all_objects, Objs == [crate, pillar, safe_box, shelf, trolley, wagon]) :-
    findall(O, object_classification(O, _, _), Os), msort(Os, Objs).
test(robot_is_not_an_object, error(existence_error(object, gripper_robot))) :-
    object_classification(gripper_robot, _, _).
test(unknown_object, error(existence_error(object, spaceship))) :-
    object_classification(spaceship, _, _).
test(no_manipulatable_fixed_object, fail) :-
    object_classification(pillar, manipulatable, _).

:- end_tests(object_classification).

:- begin_tests(action_type, [setup(load_fixture)]).

test(constrained_pushed_along_rolling_direction_only, Parts == [trolley_ny, trolley_py]) :-
    findall(P, action_type(trolley, P, push), Ps), msort(Ps, Parts).
test(free_pushed_from_every_part, Parts == [crate_nx, crate_ny, crate_px, crate_py]) :-
    findall(P, action_type(crate, P, push), Ps), msort(Ps, Parts).
test(small_light_object_pickable, nondet) :-
    action_type(crate, crate_px, pick),
    action_type(crate, crate_px, place).
test(wide_object_not_pickable, fail) :-
    action_type(trolley, _, pick).
test(fixed_object_no_action, fail) :-
    action_type(pillar, _, _).
test(too_heavy_object_no_action, fail) :-
    action_type(safe_box, _, _).
test(unknown_object, error(existence_error(object, ghost))) :-
    action_type(ghost, _, _).

:- end_tests(action_type).

:- begin_tests(determine_goal_region, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(occupied, X == crate) :-
    set_fixture_world([]),
    determine_goal_region(X).
test(free_gives_null, X == null) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0)]),
    determine_goal_region(X).
test(robot_does_not_occupy, X == null) :-
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), gripper_robot-pose(0.0, 0.0, 0.0)]),
    determine_goal_region(X).
test(rotated_box_corner_inside, X == trolley) :-
    % trolley corner at 45 deg reaches within 0.5 m of the goal centre
    set_fixture_world([crate-pose(1.0, -1.0, 0.0), trolley-pose(0.7, 0.0, 0.7853981633974483)]),
    determine_goal_region(X).
test(just_outside, X == null) :-
    set_fixture_world([crate-pose(0.61, 0.0, 0.0)]),
    determine_goal_region(X).
test(not_occupant, fail) :-
    set_fixture_world([]),
    determine_goal_region(trolley).

:- end_tests(determine_goal_region).

:- begin_tests(valid_region, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(free_regions_valid, Vs == [trolley_ny-true, trolley_py-true]) :-
    set_fixture_world([]),
    findall(E-V, valid_region(trolley, E, V), Vs0), msort(Vs0, Vs).
test(occupied_region_invalid, Vs == [trolley_ny-true, trolley_py-false]) :-
    set_fixture_world([crate-pose(2.0, 0.75, 0.0)]),
    findall(E-V, valid_region(trolley, E, V), Vs0), msort(Vs0, Vs).
test(robot_in_region_keeps_it_valid, [nondet, V == true]) :-
    set_fixture_world([gripper_robot-pose(2.0, 0.75, 0.0)]),
    valid_region(trolley, trolley_py, V).
test(regions_follow_the_pose, [nondet, V == false]) :-
    % rotated by 90 degrees, the +y part faces -x, where the crate is
    set_fixture_world([trolley-pose(0.9, 0.0, 1.5707963267948966)]),
    valid_region(trolley, trolley_py, V).
test(lateral_part_has_no_region, fail) :-
    set_fixture_world([]),
    valid_region(trolley, trolley_px, _).
test(bad_validity_value, error(type_error(boolean, maybe))) :-
    valid_region(trolley, trolley_py, maybe).

:- end_tests(valid_region).

:- begin_tests(manipulation_region, [setup(load_fixture)]).

test(region_adjacent_to_face, nondet) :-
    manipulation_region(trolley, trolley_py, box(Lx, Ly, _, Hd, Ha), box(Wx, Wy, _, _, _)),
    abs(Lx) < 1e-12, abs(Ly - 0.7) < 1e-12,
    abs(Hd - 0.2) < 1e-12, abs(Ha - 0.3) < 1e-12,
    abs(Wx - 2.0) < 1e-12, abs(Wy - 0.7) < 1e-12.
test(task_knowledge, [R, Radius, F] == [gripper_robot, 0.5, 10.0]) :-
    task_knowledge(R, Radius, F, _).

:- end_tests(manipulation_region).
