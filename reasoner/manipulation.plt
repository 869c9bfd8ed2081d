:- use_module(manipulation).
:- use_module(test_world).
:- use_module(world_state).
:- use_module(geometry).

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

:- begin_tests(answers_of_k, [setup(load_fixture), cleanup(load_fixture)]).

%   what K alone answers is inferred once per loaded K: another scene's K gives its own answers
test(each_scene_its_own, Answers == [gripper_robot-[crate_nx, crate_ny, crate_px, crate_py],
                                     robot-[car_front, car_left, car_rear, car_right],
                                     gripper_robot-[crate_nx, crate_ny, crate_px, crate_py]]) :-
    module_property(test_world, file(File)),
    file_directory_name(File, Dir),
    atomic_list_concat([Dir, '/../scenes/paper_room/paper_room.owl'], PaperRoom),
    findall(Robot-Parts,
            ( member(Scene, [fixture, PaperRoom, fixture]),
              (   Scene == fixture -> load_fixture ; load_scene(Scene) ),
              task_knowledge(Robot, _, _, _),
              (   Scene == fixture -> Body = crate ; Body = car ),
              findall(P, manipulation:part(Body, P, _, _), Ps), msort(Ps, Parts) ),
            Answers).

:- end_tests(answers_of_k).

:- begin_tests(carrying, [setup(load_fixture), cleanup(set_fixture_world([]))]).

test(gripper_of_the_robot, [P, W, D] == [2.0, 0.3, 0.3]) :-
    gripper(P, W, D).
test(grasp_region_adjacent_to_face, nondet) :-
    grasp_region(crate, crate_px, box(Lx, Ly, _, Hd, Ha), box(Wx, Wy, _, _, _)),
    abs(Lx - 0.25) < 1e-12, abs(Ly) < 1e-12,
    abs(Hd - 0.15) < 1e-12, abs(Ha - 0.1) < 1e-12,
    abs(Wx - 0.25) < 1e-12, abs(Wy) < 1e-12.
test(grasp_regions_of_every_pickable_part, Parts == [crate_nx, crate_ny, crate_px, crate_py]) :-
    findall(P, grasp_region(crate, P, _, _), Ps), msort(Ps, Parts).
test(pushable_but_not_pickable_part, fail) :-
    manipulation_region(trolley, trolley_py, _, _),
    grasp_region(trolley, _, _, _).
test(too_heavy_to_lift_but_pushable, [nondet, Pick == []]) :-
    % 2.02 kg: 9.9 N of friction is within the 10 N push, the mass beyond the 2 kg payload
    fixture_world(world(Bodies0, Goal, Physics)),
    select(body(crate, Pose, Size, _, Anchored), Bodies0, Others),
    replace_world(world([body(crate, Pose, Size, 2.02, Anchored)|Others], Goal, Physics)),
    action_type(crate, crate_px, push),
    findall(E, action_type(crate, E, pick), Pick).
test(grasp_region_occupied_makes_part_invalid, Vs == [crate_nx-true, crate_ny-true, crate_px-false, crate_py-true]) :-
    set_fixture_world([wagon-pose(0.6, 0.0, 0.0)]),
    findall(E-V, valid_region(crate, E, V), Vs0), msort(Vs0, Vs).
test(pickable_parts_valid_when_free, Vs == [true, true, true, true]) :-
    set_fixture_world([]),
    findall(V, valid_region(crate, _, V), Vs).
test(no_place_without_bounds, fail) :-
    set_fixture_world([]),
    place_region(crate, _, _).
test(no_place_for_what_cannot_be_picked, fail) :-
    set_fixture_world_in_bounds([]),
    place_region(trolley, _, _).
test(floor_cells_keep_clear_of_goal_bodies_and_bounds, [Kinds, Bad] == [[floor], []]) :-
    set_fixture_world_in_bounds([]),
    findall(K-B, place_region(crate, K, B), Places),
    length(Places, N), N > 100,
    findall(K, member(K-_, Places), Ks), sort(Ks, Kinds),
    findall(B, ( member(_-B, Places), bad_place(B) ), Bad).
test(floor_cell_on_a_moved_body_disappears, [nondet, Free-Taken == true-false]) :-
    set_fixture_world_in_bounds([]),
    place_region(crate, floor, box(X, Y, _, _, _)),
    X > 2.5, Y < -2.5,
    ( place_region(crate, floor, box(X, Y, _, _, _)) -> Free = true ; Free = false ),
    set_fixture_world_in_bounds([pillar-pose(X, Y, 0.0)]),
    ( place_region(crate, floor, box(X, Y, _, _, _)) -> Taken = true ; Taken = false ).
test(robot_goal_has_no_goal_object, fail) :-
    goal_object(_).

bad_place(box(X, Y, _, H, _)) :-
    Reach is 2*H,
    (   X - Reach < -4.0 ; X + Reach > 4.0 ; Y - Reach < -4.0 ; Y + Reach > 4.0
    ;   box_circle_overlap(box(X, Y, 0.0, Reach, Reach), 0.0, 0.0, 0.5)
    ;   world_body(Other, pose(Bx, By, Byaw), size(Hx, Hy, _), _, _),
        Other \== crate, Other \== gripper_robot,
        boxes_overlap(box(X, Y, 0.0, Reach, Reach), box(Bx, By, Byaw, Hx, Hy))
    ).

:- end_tests(carrying).

:- begin_tests(object_goal, [setup(load_object_goal_fixture), cleanup(load_fixture)]).

test(goal_names_the_object, O == crate) :-
    goal_object(O).
test(the_goal_object_does_not_occupy_its_goal, X == null) :-
    set_fixture_world([]),
    determine_goal_region(X).
test(target_is_the_first_place_region, [nondet, K-B == target-box(0.0, 0.0, 0.0, H, H)]) :-
    set_fixture_world_in_bounds([crate-pose(2.0, -2.0, 0.0)]),
    place_region(crate, K, B),
    H is 0.5/sqrt(2).
test(others_still_occupy_the_goal, X == wagon) :-
    set_fixture_world([crate-pose(2.0, -2.0, 0.0), wagon-pose(0.0, 0.0, 0.0)]),
    determine_goal_region(X).

:- end_tests(object_goal).
