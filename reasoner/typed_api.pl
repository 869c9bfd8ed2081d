:- module(typed_api,
          [ region_row/7                % ?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy
          ]).
:- use_module(manipulation).

/** <module> Flat answers for the reasoner's typed services

Answers whose terms are compound, flattened to atoms and numbers so that the
C++ side reads them argument by argument.
*/

%!  region_row(?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy) is nondet.
%
%   The manipulation region of Element in the frame of Obj, flattened.

region_row(Obj, Element, Cx, Cy, Yaw, Hx, Hy) :-
    manipulation_region(Obj, Element, box(Cx, Cy, Yaw, Hx, Hy), _).
