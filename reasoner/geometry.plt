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
test(separated_by_the_second_box_s_cross_axis_alone, fail) :-
    % a long thin box turned by 0.2 rad above a square: A's axes and B's long axis all overlap
    boxes_overlap(box(0, 0, 0, 1, 1), box(0, 1.6, 0.2, 3, 0.3)).
test(overlap_across_the_second_box_s_cross_axis) :-
    boxes_overlap(box(0, 0, 0, 1, 1), box(0, 1.4, 0.2, 3, 0.3)).
test(turned_boxes_touching_along_a_face_do_not_overlap, fail) :-
    X is 2*cos(0.5), Y is 2*sin(0.5),
    boxes_overlap(box(0, 0, 0.5, 1, 0.5), box(X, Y, 0.5, 1, 0.5)).
test(a_box_whose_centre_lies_in_another_turned_one_overlaps_it) :-
    boxes_overlap(box(0, 0, 0.3, 1, 0.2), box(0.5, 0.1, 1.9, 0.8, 0.1)).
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
