:- use_module(typed_api).
:- use_module(test_world).

:- begin_tests(typed_api, [setup(load_fixture)]).

test(region_rows_flatten_the_local_boxes, Rows == [trolley-trolley_ny, trolley-trolley_py]) :-
    findall(O-E, region_row(O, E, _, _, _, _, _), Rows0),
    include([O-_]>>(O == trolley), Rows0, Rows1),
    msort(Rows1, Rows).
test(region_row_numbers, [nondet, [Cy, Hx, Hy] == [0.7, 0.2, 0.3]]) :-
    region_row(trolley, trolley_py, _, Cy0, _, Hx, Hy),
    Cy is round(Cy0 * 1e9) / 1e9.
test(no_rows_for_fixed_objects, fail) :-
    region_row(pillar, _, _, _, _, _, _).

:- end_tests(typed_api).
