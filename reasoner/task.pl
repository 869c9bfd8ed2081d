:- module(task,
          [ effective_class/3,          % ?Obj, ?Class, ?Reason
            goal_infeasible/2,          % ?Obj, ?Reason
            infeasibility_message/3     % +Obj, +Reason, -Text
          ]).
:- set_prolog_flag(optimise, true).
:- use_module(ontology).
:- use_module(world_state).
:- use_module(geometry).
:- use_module(manipulation).

/** <module> Task-level knowledge: what the world at hand allows of the task

Over the abstract knowledge K (module manipulation) and the current world
(module world_state):

  - effective_class/3 is the class a body has *now*: object_classification/3
    after rule 5 of the paper (a constraint-oriented body without a valid
    manipulation region, or with no part admitting an action, is treated as
    fixed);
  - goal_infeasible/2 proves that an object occupying the goal region can
    never be moved off it, and says why: it is fixed (predefined, anchored,
    too heavy for the robot), the goal region lies inside it, it is
    constraint-oriented and no part of it admits an action, or every push it
    admits is stopped by fixed bodies (its manipulation region lies in one,
    or its footprint, swept along the push as far as the goal needs, runs
    into one). Only bodies that are fixed whatever happens count: a region
    taken by a movable body is no proof, since that body can be moved.
*/

%!  effective_class(?Obj, ?Class, ?Reason) is nondet.
%
%   Class is `fixed`, `free` or `constrained` at the current world. Reason
%   is why: for fixed objects the fixed_because/2 reason, `no_action` (a
%   constrained object none of whose parts admits an action) or
%   `no_valid_region` (rule 5); `none` for the others.

effective_class(Obj, Class, Reason) :-
    object_classification(Obj, Type, Manip),
    effective(Obj, Type, Manip, C, R),
    Class = C,
    Reason = R.

effective(Obj, fixed, _, fixed, Reason) :-
    once(fixed_because(Obj, Reason)).
effective(_, manipulatable, free, free, none).
effective(Obj, manipulatable, constrained, Class, Reason) :-
    (   \+ action_type(Obj, _, _)
    ->  Class = fixed, Reason = no_action
    ;   \+ valid_region(Obj, _, true)
    ->  Class = fixed, Reason = no_valid_region
    ;   Class = constrained, Reason = none
    ).

%!  goal_infeasible(?Obj, ?Reason) is nondet.
%
%   Obj occupies the goal region and can never be moved off it. Reason is
%   goal_inside(Obj) (the whole goal region lies in the fixed Obj), fixed(Why)
%   with Why `predefined`, `anchored` or too_heavy(Friction, MaxPushForce)
%   (newtons), `no_action`, or stuck(Stops): Stops has, for every element
%   the object may be pushed from, blocked(Element, Body) (the region lies
%   in the fixed Body) or obstructed(Element, Body) (pushed from there, the
%   object runs into the fixed Body before the goal is clear).

goal_infeasible(Obj, Reason) :-
    determine_goal_region(Obj),
    Obj \== null,
    cannot_leave_goal(Obj, R),
    Reason = R.

cannot_leave_goal(Obj, Reason) :-
    fixed_because(Obj, _),
    !,
    (   goal_region_inside(Obj)
    ->  Reason = goal_inside(Obj)
    ;   once(fixed_because(Obj, Why)),
        fixed_detail(Obj, Why, Reason)
    ).
cannot_leave_goal(Obj, Reason) :-
    object_classification(Obj, manipulatable, constrained),
    findall(E, action_type(Obj, E, push), Elements),
    (   Elements == []
    ->  Reason = no_action
    ;   maplist(push_stopped(Obj), Elements, Stops),
        Reason = stuck(Stops)
    ).

fixed_detail(Obj, too_heavy, fixed(too_heavy(Friction, MaxForce))) :-
    !,
    world_body(Obj, _, _, Mass, _),
    world_physics(Mu, G),
    task_knowledge(_, _, MaxForce, _),
    Friction is Mass*G*Mu.
fixed_detail(_, Why, fixed(Why)).

goal_region_inside(Obj) :-
    world_goal(Gx, Gy),
    task_knowledge(_, R, _, _),
    world_body(Obj, pose(X, Y, Yaw), size(Hx, Hy, _), _, _),
    Hx > R, Hy > R,
    point_in_box(Gx, Gy, box(X, Y, Yaw, Hx - R, Hy - R)).

%   push_stopped(+Obj, +Element, -Stop): the push from Element is stopped
%   by a fixed body, the first found; fails when it is not.

push_stopped(Obj, Element, blocked(Element, Body)) :-
    manipulation_region(Obj, Element, _, Region),
    fixed_body_overlapping(Obj, Region, Body),
    !.
push_stopped(Obj, Element, obstructed(Element, Body)) :-
    swept_footprint(Obj, Element, Swept),
    fixed_body_overlapping(Obj, Swept, Body),
    !.

fixed_body_overlapping(Obj, Box, Body) :-
    task_knowledge(Robot, _, _, _),
    world_body(Body, pose(X, Y, Yaw), size(Hx, Hy, _), _, Anchored),
    Body \== Obj,
    Body \== Robot,
    always_fixed(Body, Anchored),
    boxes_overlap(Box, box(X, Y, Yaw, Hx, Hy)).

always_fixed(_, true) :- !.
always_fixed(Body, _) :-
    individual_of(Body, 'ObjectsType'),
    fixed_because(Body, _),
    !.

%   swept_footprint(+Obj, +Element, -WorldBox): the footprint of Obj swept
%   along the push from Element (the inverse of the element's face normal)
%   until it clears the goal region.

swept_footprint(Obj, Element, World) :-
    manipulation_region(Obj, Element, box(_, _, FaceYaw, _, _), _),
    world_body(Obj, Pose, size(Hx, Hy, _), _, _),
    Nx is -cos(FaceYaw), Ny is -sin(FaceYaw),
    remaining_push(Pose, Hx, Hy, Nx, Ny, Travel),
    Cx is Nx*Travel/2, Cy is Ny*Travel/2,
    SHx is Hx + abs(Nx)*Travel/2, SHy is Hy + abs(Ny)*Travel/2,
    box_to_world(Pose, box(Cx, Cy, 0.0, SHx, SHy), World).

%   remaining_push(+Pose, +Hx, +Hy, +Nx, +Ny, -Travel): how far a body of
%   half extents Hx, Hy at Pose must move along (Nx, Ny) (its own frame)
%   until its footprint clears the goal circle.

remaining_push(pose(X, Y, Yaw), Hx, Hy, Nx, Ny, Travel) :-
    world_goal(Gx, Gy),
    task_knowledge(_, R, _, _),
    Dx is Gx - X, Dy is Gy - Y,
    Lx is cos(Yaw)*Dx + sin(Yaw)*Dy,
    Ly is -sin(Yaw)*Dx + cos(Yaw)*Dy,
    Along is Lx*Nx + Ly*Ny,
    Across is -Lx*Ny + Ly*Nx,
    HalfAlong is abs(Nx)*Hx + abs(Ny)*Hy,
    HalfAcross is abs(Ny)*Hx + abs(Nx)*Hy,
    Side is abs(Across) - HalfAcross,
    (   Side >= R
    ->  Travel = 0.0
    ;   (   Side =< 0
        ->  Reach = R
        ;   Reach is sqrt(R*R - Side*Side)
        ),
        Travel is max(0.0, Along + HalfAlong + Reach)
    ).

%!  infeasibility_message(+Obj, +Reason, -Text) is det.
%
%   Text says in words why the goal cannot be freed of Obj.

infeasibility_message(Obj, goal_inside(Obj), Text) :-
    !,
    format(string(Text), "the goal region lies inside '~w' (fixed)", [Obj]).
infeasibility_message(Obj, fixed(too_heavy(Friction, MaxForce)), Text) :-
    !,
    format(string(Text), "goal occupied by '~w': fixed (too heavy: ~1f N of friction > maxPushForce ~1f N)",
           [Obj, Friction, MaxForce]).
infeasibility_message(Obj, fixed(predefined), Text) :-
    !,
    format(string(Text), "goal occupied by '~w': fixed (a FixedObject)", [Obj]).
infeasibility_message(Obj, fixed(Why), Text) :-
    !,
    format(string(Text), "goal occupied by '~w': fixed (~w)", [Obj, Why]).
infeasibility_message(Obj, no_action, Text) :-
    !,
    format(string(Text), "goal occupied by '~w': no part of it admits an action", [Obj]).
infeasibility_message(Obj, stuck(Stops), Text) :-
    maplist(stop_text, Stops, Parts),
    atomic_list_concat(Parts, ', ', Joined),
    format(string(Text), "'~w' cannot leave the goal: ~w (fixed)", [Obj, Joined]).

stop_text(blocked(Element, Body), Text) :-
    format(atom(Text), "~w blocked by '~w'", [Element, Body]).
stop_text(obstructed(Element, Body), Text) :-
    format(atom(Text), "pushed from ~w it runs into '~w'", [Element, Body]).
