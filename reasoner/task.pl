:- module(task,
          [ effective_class/3,          % ?Obj, ?Class, ?Reason
            goal_infeasible/2,          % ?Obj, ?Reason
            infeasibility_message/3,    % +Obj, +Reason, -Text
            clearing_plan/2,            % -Steps, -Cost
            purpose_text/2,             % +Purpose, -Text
            max_clearing_depth/1        % -Depth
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
    taken by a movable body is no proof, since that body can be moved;
  - clearing_plan/2 is the task planner for that case: which bodies to
    move first, from which region, which way and how far, so that the goal
    can be freed.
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
%   object runs into the fixed Body before the goal is clear); a movable Body
%   stops the push only as the end of a chain that ends in fixed bodies:
%   blocked(Element, Body, Why) or obstructed(Element, Body, Why), where Why
%   (no_action or stuck(Stops), recursively, up to max_clearing_depth/1
%   bodies) proves that Body can never be pushed out of the region or the
%   way.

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
    max_clearing_depth(Depth),
    stuck(Obj, goal, Depth, [], Reason).

%   stuck(+Obj, +Target, +Depth, +Chain, -Reason): the constraint-oriented
%   Obj can never be pushed clear of Target (goal or box(WorldBox)): no part
%   admits an action (Reason no_action) or every push is stopped (Reason
%   stuck(Stops), one stop per element). Chain holds the bodies whose proof
%   waits for this one: a body met again is no proof (mutual blockers), nor
%   is a chain longer than Depth.

stuck(Obj, Target, Depth, Chain, Reason) :-
    Depth > 0,
    \+ memberchk(Obj, Chain),
    object_classification(Obj, manipulatable, constrained),
    findall(E, action_type(Obj, E, push), Elements),
    (   Elements == []
    ->  Reason = no_action
    ;   Inner is Depth - 1,
        maplist(push_stopped(Obj, Target, Inner, [Obj|Chain]), Elements, Stops),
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

%   push_stopped(+Obj, +Target, +Depth, +Chain, +Element, -Stop): the push
%   of Obj from Element is stopped before Obj is clear of Target: Stop is
%   blocked(Element, Body) (the region lies in the fixed Body) or
%   obstructed(Element, Body) (Obj, swept along the push as far as Target
%   needs, runs into the fixed Body), or blocked/obstructed(Element, Body,
%   Why) when Body is movable but stuck/5 proves it can never get out of the
%   region or the way (Why its reason). Fixed bodies are named first; fails
%   when nothing stops the push.

push_stopped(Obj, Target, Depth, Chain, Element, Stop) :-
    S0 = s([], 0.0, 0.0),
    once(push_geometry(S0, Obj, Element, Region, Dx, Dy)),
    (   stopping_body(Obj, Region, Depth, Chain, Body, Why)
    ->  stop_term(blocked, Element, Body, Why, Stop)
    ;   needed_push(S0, Obj, Element, Target, Dx, Dy, 0.0, Distance),
        footprint(S0, Obj, Footprint),
        sweep(Footprint, Dx, Dy, Distance, Path),
        stopping_body(Obj, Path, Depth, Chain, Body, Why)
    ->  stop_term(obstructed, Element, Body, Why, Stop)
    ).

stopping_body(Obj, Box, _, _, Body, fixed) :-
    fixed_body_overlapping(Obj, Box, Body),
    !.
stopping_body(Obj, Box, Depth, Chain, Body, Why) :-
    other_body_overlapping(Obj, Box, Body, _),
    stuck(Body, box(Box), Depth, Chain, Why),
    !.

stop_term(Kind, Element, Body, fixed, Stop) :-
    !,
    Stop =.. [Kind, Element, Body].
stop_term(Kind, Element, Body, Why, Stop) :-
    Stop =.. [Kind, Element, Body, Why].

fixed_body_overlapping(Obj, Box, Body) :-
    other_body_overlapping(Obj, Box, Body, Anchored),
    always_fixed(Body, Anchored).

%   other_body_overlapping(+Obj, +Box, -Body, -Anchored): a body of the world
%   at hand, neither Obj nor the robot, that overlaps Box.

other_body_overlapping(Obj, Box, Body, Anchored) :-
    task_knowledge(Robot, _, _, _),
    world_body_near(Box, [], Body, pose(X, Y, Yaw), size(Hx, Hy, _), _, Anchored),
    Body \== Obj,
    Body \== Robot,
    boxes_overlap(Box, box(X, Y, Yaw, Hx, Hy)).

always_fixed(_, true) :- !.
always_fixed(Body, _) :-
    individual_of(Body, 'ObjectsType'),
    fixed_because(Body, _),
    !.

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
stop_text(blocked(Element, Body, Why), Text) :-
    why_stuck_text(Why, WhyText),
    format(atom(Text), "~w blocked by '~w' (movable, but ~w)", [Element, Body, WhyText]).
stop_text(obstructed(Element, Body, Why), Text) :-
    why_stuck_text(Why, WhyText),
    format(atom(Text), "pushed from ~w it runs into '~w' (movable, but ~w)", [Element, Body, WhyText]).

why_stuck_text(no_action, "no part of it admits an action").
why_stuck_text(stuck(Stops), Text) :-
    maplist(stop_text, Stops, Parts),
    atomic_list_concat(Parts, ', ', Text).

%!  clearing_plan(-Steps, -Cost) is semidet.
%
%   The cheapest ordered list of pushes that frees the goal region when an
%   occupier cannot simply be pushed off it: a movable body in one of its
%   manipulation regions, or in the way of its push, is moved first, from
%   one of its own regions, far enough to clear the region or the path; a
%   blocker that is itself blocked is cleared the same way, up to
%   max_clearing_depth/1 levels; several occupiers are freed in the cheapest
%   order. Each step is
%
%       push(Body, Element, Dx, Dy, Distance, Purpose, Target, StepCost)
%
%   (push Body from Element along the unit vector (Dx, Dy) by at least
%   Distance metres) where Purpose is free_goal, clear_region(Of, OfElement)
%   or clear_path(Of, OfElement), and Target what the step must clear: goal
%   or the world box(Cx, Cy, Yaw, Hx, Hy) Body must leave. The cost of a step
%   is the robot's approach (straight, from where the previous step left it)
%   plus the push; Cost is their sum. A chain that comes back to a body it is
%   clearing for is not followed (mutual blockers), one that meets a fixed
%   body is given up. Fails when the goal is free, when goal_infeasible/2
%   has a proof, or when no order of pushes within the depth frees it.

clearing_plan(Steps, Cost) :-
    findall(O, ( determine_goal_region(O), O \== null ), Occupiers),
    Occupiers \== [],
    \+ goal_infeasible(_, _),
    task_knowledge(Robot, _, _, _),
    once(world_body(Robot, pose(RX, RY, _), _, _, _)),
    % findall, not aggregate_all(min(...)): its nb_setarg/3 would keep the global stack of every call from being
    % given back on return, and a planner calls this thousands of times
    findall(C-S, occupiers_cleared(Occupiers, s([], RX, RY), S, C), [C0-S0|Plans]),
    cheapest(Plans, C0, S0, Cost, Steps).

%   cheapest(+Plans, +Cost0, +Steps0, -Cost, -Steps): the first of the cheapest Cost-Steps pairs.

cheapest([], Cost, Steps, Cost, Steps).
cheapest([C-S|Plans], Cost0, Steps0, Cost, Steps) :-
    (   C < Cost0
    ->  cheapest(Plans, C, S, Cost, Steps)
    ;   cheapest(Plans, Cost0, Steps0, Cost, Steps)
    ).

%!  max_clearing_depth(-Depth) is det.
%
%   How many bodies a chain of blockers may have, the occupier included.

max_clearing_depth(4).

clearing_margin(0.05).          % m a cleared body is pushed beyond what it must leave

occupiers_cleared(Occupiers, S0, Steps, Cost) :-
    permutation(Occupiers, Order),
    clear_in_order(Order, S0, Steps, Cost).

clear_in_order([], _, [], 0).
clear_in_order([O|Os], S0, Steps, Cost) :-
    max_clearing_depth(Depth),
    (   off_goal(S0, O)
    ->  Steps0 = [], Cost0 = 0, S1 = S0
    ;   cleared(O, goal, free_goal, Depth, [], S0, S1, Steps0, Cost0)
    ),
    clear_in_order(Os, S1, Steps1, Cost1),
    append(Steps0, Steps1, Steps),
    Cost is Cost0 + Cost1.

%   cleared(+Body, +Target, +Purpose, +Depth, +Chain, +S0, -S, -Steps, -Cost):
%   Steps push Body clear of Target (goal or a box) in state S0, after the
%   pushes that clear its region and its path; S is the state after them.
%   States are s(Moved, RobotX, RobotY), Moved the Body-Pose of moved bodies.

cleared(Body, Target, Purpose, Depth, Chain, S0, S, Steps, Cost) :-
    Depth > 0,
    \+ memberchk(Body, Chain),
    action_type(Body, Element, push),
    push_geometry(S0, Body, Element, Region, Dx, Dy),
    clearing_margin(Margin),
    needed_push(S0, Body, Element, Target, Dx, Dy, Margin, Distance),
    Distance > 0,
    body_pose(S0, Body, pose(X, Y, Yaw)),
    X1 is X + Dx*Distance, Y1 is Y + Dy*Distance,
    (   Target == goal -> true ; \+ on_goal(Body, pose(X1, Y1, Yaw)) ),
    footprint(S0, Body, Footprint),
    sweep(Footprint, Dx, Dy, Distance, Path),
    Inner is Depth - 1,
    Chain1 = [Body|Chain],
    region_blockers(S0, Body, Region, RegionBlockers),
    in_the_way(S0, Path, [Body], PathBlockers),
    clear_all(RegionBlockers, Region, clear_region(Body, Element), Inner, Chain1, S0, S1, Steps1, Cost1),
    clear_all(PathBlockers, Path, clear_path(Body, Element), Inner, Chain1, S1, S2, Steps2, Cost2),
    S2 = s(Moved, RX, RY),
    push_geometry(S2, Body, Element, box(Cx, Cy, _, _, _), _, _),
    StepCost is sqrt((Cx-RX)**2 + (Cy-RY)**2) + Distance,
    target_term(Target, TargetTerm),
    Step = push(Body, Element, Dx, Dy, Distance, Purpose, TargetTerm, StepCost),
    EndX is Cx + Dx*Distance, EndY is Cy + Dy*Distance,
    ( selectchk(Body-_, Moved, Others) -> true ; Others = Moved ),
    S = s([Body-pose(X1, Y1, Yaw)|Others], EndX, EndY),
    append([Steps1, Steps2, [Step]], Steps),
    Cost is Cost1 + Cost2 + StepCost.

clear_all([], _, _, _, _, S, S, [], 0).
clear_all([B|Bs], Box, Purpose, Depth, Chain, S0, S, Steps, Cost) :-
    cleared(B, box(Box), Purpose, Depth, Chain, S0, S1, Steps0, Cost0),
    clear_all(Bs, Box, Purpose, Depth, Chain, S1, S, Steps1, Cost1),
    append(Steps0, Steps1, Steps),
    Cost is Cost0 + Cost1.

target_term(goal, goal).
target_term(box(Box), Box).

%   region_blockers(+S, +Body, +Region, -Blockers): the movable bodies to
%   move out of Region before the robot can push Body from there: those
%   overlapping Region (fails when a fixed one does); for a free Body none
%   while the robot has a push spot in Region. A free body may be pushed
%   from anywhere, so one reaching into a corner of its region does not stop
%   a push the robot can make from beside it; the regions of a
%   constraint-oriented body are valid only when free (rule 4).

region_blockers(S, Body, Region, []) :-
    object_classification(Body, manipulatable, free),
    push_spot(S, Body, Region, _),
    !.
region_blockers(S, Body, Region, Blockers) :-
    in_the_way(S, Region, [Body], Blockers).

%!  push_spot(+S, +Body, +Region, -Spot) is semidet.
%
%   Where the robot can stand in Region (a manipulation region of Body, as
%   a world box) to push Body in S: its footprint, aligned with the region
%   and spot_margin/1 larger, against the face, across it as near the middle
%   (a straight push) as keeps it clear of every body but Body; fails when
%   no such place exists.

push_spot(S, Body, box(Cx, Cy, Yaw, Hx, Hy), Spot) :-
    task_knowledge(Robot, _, _, _),
    world_body(Robot, _, size(RHx, RHy, _), _, _),
    spot_margin(Margin),
    spots_per_side(Spots),
    SHx is RHx + Margin, SHy is RHy + Margin,
    Lx is SHx - Hx,
    Spacing is Hy / Spots,
    % every spot lies in the strip along the face: only the bodies overlapping it can be in a spot's way
    StripHy is Hy + SHy,
    box_to_world(pose(Cx, Cy, Yaw), box(Lx, 0.0, 0.0, SHx, StripHy), Strip),
    bodies_overlapping(S, Strip, [Body], Near),
    spot_offset(Spots, K),
    Ly is K * Spacing,
    box_to_world(pose(Cx, Cy, Yaw), box(Lx, Ly, 0.0, SHx, SHy), Spot),
    \+ ( member(overlap(_, _, BodyBox), Near), boxes_overlap(Spot, BodyBox) ),
    !.

spot_margin(0.01).              % m between a push spot's robot and the bodies beside it
spots_per_side(10).             % places across a face on either side of its middle

%   spot_offset(+Spots, -K): 0, 1, -1, 2, -2, ... Spots, -Spots.
spot_offset(_, 0).
spot_offset(Spots, K) :-
    between(1, Spots, I),
    (   K = I
    ;   K is -I
    ).

%   in_the_way(+S, +Box, +Except, -Blockers): the movable bodies (the robot
%   and Except aside) overlapping Box in S; fails when a fixed one does.

in_the_way(S, Box, Except, Blockers) :-
    bodies_overlapping(S, Box, Except, Found),
    \+ ( member(overlap(B, Anchored, _), Found), always_fixed(B, Anchored) ),
    findall(B, member(overlap(B, _, _), Found), Blockers).

%   bodies_overlapping(+S, +Box, +Except, -Found): overlap(Body, Anchored, BodyBox) for each body (the robot
%   and Except aside) whose footprint BodyBox in S overlaps Box, in the world's order.

bodies_overlapping(S, Box, Except, Found) :-
    task_knowledge(Robot, _, _, _),
    S = s(Moved, _, _),
    findall(B, member(B-_, Moved), MovedBodies),   % near Box in S, perhaps not in the world
    findall(overlap(B, Anchored, BodyBox),
            ( world_body_near(Box, MovedBodies, B, Pose0, size(Hx, Hy, _), _, Anchored),
              B \== Robot, \+ memberchk(B, Except),
              moved_pose(S, B, Pose0, pose(X, Y, Yaw)),
              BodyBox = box(X, Y, Yaw, Hx, Hy),
              boxes_overlap(Box, BodyBox) ),
            Found).

%   needed_push(+S, +Body, +Element, +Target, +Dx, +Dy, +Margin, -Distance):
%   how far Body must be pushed along (Dx, Dy) to clear Target by Margin.

needed_push(S, Body, Element, goal, _, _, Margin, Distance) :-
    manipulation_region(Body, Element, box(_, _, FaceYaw, _, _), _),
    body_pose(S, Body, Pose),
    world_body(Body, _, size(Hx, Hy, _), _, _),
    Nx is -cos(FaceYaw), Ny is -sin(FaceYaw),
    remaining_push(Pose, Hx, Hy, Nx, Ny, Travel),
    Distance is Travel + Margin.
needed_push(S, Body, _, box(Box), Dx, Dy, Margin, Distance) :-
    footprint(S, Body, Footprint),
    projection(Footprint, Dx, Dy, MinB, _),
    projection(Box, Dx, Dy, _, MaxBox),
    Distance is MaxBox - MinB + Margin.

%   push_geometry(+S, +Body, +Element, -Region, -Dx, -Dy): the manipulation
%   region of Element in S (world) and the push direction (world, unit).

push_geometry(S, Body, Element, Region, Dx, Dy) :-
    manipulation_region(Body, Element, Local, _),
    body_pose(S, Body, Pose),
    box_to_world(Pose, Local, Region),
    Region = box(_, _, FaceYaw, _, _),
    Dx is -cos(FaceYaw), Dy is -sin(FaceYaw).

sweep(box(Cx, Cy, Yaw, Hx, Hy), Dx, Dy, Distance, box(SCx, SCy, Yaw, SHx, SHy)) :-
    SCx is Cx + Dx*Distance/2, SCy is Cy + Dy*Distance/2,
    Along is cos(Yaw)*Dx + sin(Yaw)*Dy, Across is -sin(Yaw)*Dx + cos(Yaw)*Dy,
    SHx is Hx + abs(Along)*Distance/2,
    SHy is Hy + abs(Across)*Distance/2.

body_pose(s(Moved, _, _), Body, Pose) :-
    (   memberchk(Body-P, Moved)
    ->  Pose = P
    ;   world_body(Body, Pose, _, _, _)
    ).

%   moved_pose(+S, +Body, +WorldPose, -Pose): Body's pose in S, given its pose in the world.
moved_pose(s(Moved, _, _), Body, WorldPose, Pose) :-
    (   memberchk(Body-P, Moved)
    ->  Pose = P
    ;   Pose = WorldPose
    ).

footprint(S, Body, box(X, Y, Yaw, Hx, Hy)) :-
    body_pose(S, Body, pose(X, Y, Yaw)),
    world_body(Body, _, size(Hx, Hy, _), _, _).

off_goal(S, Body) :-
    body_pose(S, Body, Pose),
    \+ on_goal(Body, Pose).

on_goal(Body, pose(X, Y, Yaw)) :-
    world_body(Body, _, size(Hx, Hy, _), _, _),
    world_goal(Gx, Gy),
    task_knowledge(_, R, _, _),
    box_circle_overlap(box(X, Y, Yaw, Hx, Hy), Gx, Gy, R).

%!  purpose_text(+Purpose, -Text) is det.
%
%   What a step of a clearing plan is for, in words.

purpose_text(free_goal, "to clear the goal").
purpose_text(clear_region(Of, Element), Text) :-
    format(string(Text), "to clear ~w of '~w'", [Element, Of]).
purpose_text(clear_path(Of, Element), Text) :-
    format(string(Text), "out of the way of '~w' pushed from ~w", [Of, Element]).
