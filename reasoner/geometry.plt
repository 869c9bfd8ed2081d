:- use_module(geometry).

:- begin_tests(geometry).

test(overlapping_axis_aligned) :-
    boxes_overlap(box(0, 0, 0, 1, 1), box(1.5, 0, 0, 1, 1)).
test(touching_boxes_do_not_overlap, fail) :-
    boxes_overlap(box(0, 0, 0, 1, 1), box(2, 0, 0, 1, 1)).
test(separated_by_rotated_axis, fail) :-
    % diamond next to a square's corner: only the diamond's axes separate them
    boxes_overlap(box(0, 0, 0, 1, 1), box(2.3, 2.3, 0.7853981633974483, 1, 1)).
test(rotated_overlap) :-
    boxes_overlap(box(0, 0, 0, 1, 1), box(2.2, 0, 0.7853981633974483, 1, 1)).
test(circle_touching_face) :-
    box_circle_overlap(box(0, 0, 0, 1, 1), 1.4, 0, 0.5).
test(circle_off_corner, fail) :-
    box_circle_overlap(box(0, 0, 0, 1, 1), 1.4, 1.4, 0.5).
test(point_in_rotated_box) :-
    point_in_box(0, 1.2, box(0, 0, 1.5707963267948966, 1.5, 0.2)).
test(point_outside_rotated_box, fail) :-
    point_in_box(1.2, 0, box(0, 0, 1.5707963267948966, 1.5, 0.2)).
test(box_to_world, [X, Y] == [1.0, 3.0]) :-
    box_to_world(pose(1, 2, 1.5707963267948966), box(1, 0, 0, 1, 1), box(X0, Y0, _, _, _)),
    X is round(X0*1e9)/1e9, Y is round(Y0*1e9)/1e9.
test(bad_pose, error(type_error(_, _))) :-
    box_to_world(nowhere, box(1, 0, 0, 1, 1), _).

:- end_tests(geometry).
