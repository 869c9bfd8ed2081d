:- module(geometry,
          [ box_to_world/3,              % +Pose, +LocalBox, -WorldBox
            boxes_overlap/2,             % +BoxA, +BoxB
            box_circle_overlap/4,        % +Box, +Cx, +Cy, +Radius
            point_in_box/3,              % +X, +Y, +Box
            projection/5                 % +Box, +Ux, +Uy, -Min, -Max
          ]).
:- set_prolog_flag(optimise, true).

/** <module> Planar geometry for geometric reasoning

Boxes are oriented rectangles in the plane, written box(Cx, Cy, Yaw, Hx, Hy):
centre, orientation (rad) and half extents along the box's own axes. Poses are
pose(X, Y, Yaw). Overlap tests use the separating-axis theorem; touching
boundaries count as overlap only when they interpenetrate by more than
tolerance/1 (1e-9 m, the same as planar_geometry.cpp's), so that adjacent regions
do not overlap.
*/

tolerance(1.0e-9).

%!  box_to_world(+Pose, +LocalBox, -WorldBox) is det.
%
%   Maps a box given in the frame of a body at Pose to the world frame.
%
%   @error type_error if Pose or LocalBox are not of the documented form.

box_to_world(pose(X, Y, Yaw), box(Lx, Ly, LYaw, Hx, Hy), box(Wx, Wy, WYaw, Hx, Hy)) :-
    !,
    C is cos(Yaw), S is sin(Yaw),
    Wx is X + C*Lx - S*Ly,
    Wy is Y + S*Lx + C*Ly,
    WYaw is Yaw + LYaw.
box_to_world(Pose, Box, _) :-
    must_be(oneof([pose(_,_,_)]), Pose),
    type_error(box, Box).

%!  boxes_overlap(+BoxA, +BoxB) is semidet.
%
%   True when the interiors of two oriented boxes intersect.

boxes_overlap(box(Ax, Ay, YawA, AHx, AHy), box(Bx, By, YawB, BHx, BHy)) :-
    % boxes whose circumcircles are apart cannot overlap: most pairs end here, without a sine
    Dx is Bx - Ax, Dy is By - Ay,
    Reach is sqrt(AHx*AHx + AHy*AHy) + sqrt(BHx*BHx + BHy*BHy),
    Dx*Dx + Dy*Dy < Reach*Reach,
    % the separating-axis test on the four axes of the two boxes; C and S: cosine and sine of YawB - YawA
    Ca is cos(YawA), Sa is sin(YawA), Cb is cos(YawB), Sb is sin(YawB),
    C is abs(Ca*Cb + Sa*Sb), S is abs(Ca*Sb - Sa*Cb),
    tolerance(Tol),
    abs(Dx*Ca + Dy*Sa) < AHx + BHx*C + BHy*S - Tol,
    abs(Dy*Ca - Dx*Sa) < AHy + BHx*S + BHy*C - Tol,
    abs(Dx*Cb + Dy*Sb) < BHx + AHx*C + AHy*S - Tol,
    abs(Dy*Cb - Dx*Sb) < BHy + AHx*S + AHy*C - Tol.

%!  projection(+Box, +Ux, +Uy, -Min, -Max) is det.
%
%   The interval [Min, Max] Box covers along the unit vector (Ux, Uy).

projection(box(Cx, Cy, Yaw, Hx, Hy), Ux, Uy, Min, Max) :-
    Centre is Cx*Ux + Cy*Uy,
    Radius is Hx*abs(cos(Yaw)*Ux + sin(Yaw)*Uy) + Hy*abs(-sin(Yaw)*Ux + cos(Yaw)*Uy),
    Min is Centre - Radius,
    Max is Centre + Radius.

%!  box_circle_overlap(+Box, +Cx, +Cy, +Radius) is semidet.
%
%   True when an oriented box and a disc of Radius centred at (Cx, Cy)
%   intersect.

box_circle_overlap(box(Bx, By, Yaw, Hx, Hy), Cx, Cy, Radius) :-
    Dx is Bx - Cx, Dy is By - Cy,
    Reach is sqrt(Hx*Hx + Hy*Hy) + Radius,
    Dx*Dx + Dy*Dy < Reach*Reach,
    local_point(Bx, By, Yaw, Cx, Cy, Lx, Ly),
    Ex is Lx - max(-Hx, min(Hx, Lx)),
    Ey is Ly - max(-Hy, min(Hy, Ly)),
    tolerance(Tol),
    Inner is Radius - Tol,
    Ex*Ex + Ey*Ey < Inner*Inner.

%!  point_in_box(+X, +Y, +Box) is semidet.
%
%   True when point (X, Y) lies inside Box (boundary included).

point_in_box(X, Y, box(Bx, By, Yaw, Hx, Hy)) :-
    local_point(Bx, By, Yaw, X, Y, Lx, Ly),
    abs(Lx) =< Hx,
    abs(Ly) =< Hy.

local_point(Bx, By, Yaw, X, Y, Lx, Ly) :-
    Dx is X - Bx, Dy is Y - By,
    C is cos(Yaw), S is sin(Yaw),
    Lx is C*Dx + S*Dy,
    Ly is -S*Dx + C*Dy.
