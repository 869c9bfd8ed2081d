:- module(world_state,
          [ replace_world/1,            % +World
            replace_world/2,            % +World, -Generation
            move_bodies/3,              % +Generation0, +Moves, -Generation
            clear_world/0,
            world_body/5,               % ?Name, ?Pose, ?HalfExtents, ?Mass, ?Anchored
            world_goal/2,               % -X, -Y
            world_physics/2,            % -Friction, -Gravity
            world_bounds/4              % -Xmin, -Ymin, -Xmax, -Ymax
          ]).
:- use_module(ontology).
:- use_module(library(ordsets)).

/** <module> Instantiated world facts at time t

Holds the current state of the world as told by the planner: for every body
its planar pose, bounding-box half extents (from its URDF), mass and whether
it is anchored to the world, plus the goal position and the friction and
gravity of the scene. replace_world/1 validates a whole new world first and
only then replaces the old one, so a bad update loses nothing.

World terms have the form

    world(Bodies, goal(X, Y), physics(Friction, Gravity))

with Bodies a list of body(Name, pose(X, Y, Yaw), size(Hx, Hy, Hz), Mass, Anchored),
or, with the bounds of the world the planner moves in,

    world(Bodies, goal(X, Y), physics(Friction, Gravity), bounds(Xmin, Ymin, Xmax, Ymax))
*/

:- dynamic body_fact/4, pose_fact/2, goal_fact/2, physics_fact/2, bounds_fact/4.

% body_fact(Name, Size, Mass, Anchored), in the order the world named the bodies (the order of world_body/5's
% answers), and pose_fact(Name, Pose): a world that only moves bodies replaces only the poses that changed.

%!  replace_world(+World) is det.
%
%   Replaces the current world facts by World.
%
%   @error type_error(world, World) if World is not a world/3 term.
%   @error domain_error(Domain, Culprit) naming the first invalid element.
%   @error existence_error(scene_individual, Name) for a body the loaded
%          scene does not describe, or a scene object missing from World.

replace_world(World) :-
    replace_world(World, _).

%!  replace_world(+World, -Generation) is det.
%
%   As replace_world/1; Generation names the world it set (see move_bodies/3).

replace_world(World, Generation) :-
    world_parts(World, Core, Bounds),
    validate_world(Core),
    validate_bounds(Bounds),
    with_mutex(world_state, store_world(Core, Bounds, Generation)).

store_world(world(Bodies, goal(GX, GY), physics(Mu, G)), Bounds, Generation) :-
    (   same_bodies(Bodies)
    ->  forall(member(body(N, P, _, _, _), Bodies), replace_pose(N, P))
    ;   retractall(body_fact(_, _, _, _)),
        retractall(pose_fact(_, _)),
        forall(member(body(N, P, S, M, A), Bodies),
               ( assertz(body_fact(N, S, M, A)), assertz(pose_fact(N, P)) ))
    ),
    replace_fact(goal_fact(GX, GY)),
    replace_fact(physics_fact(Mu, G)),
    (   Bounds = bounds(X0, Y0, X1, Y1)
    ->  replace_fact(bounds_fact(X0, Y0, X1, Y1))
    ;   retractall(bounds_fact(_, _, _, _))
    ),
    next_generation(Generation).

%!  move_bodies(+Generation0, +Moves, -Generation) is semidet.
%
%   Moves bodies of the world named Generation0 (by replace_world/2 or an
%   earlier move_bodies/3): Moves is a list of move(Name, pose(X, Y, Yaw)), and
%   every other fact stays. Generation names the world that results. Fails,
%   changing nothing, when the current world is not Generation0 (another
%   client changed it since, or a scene was loaded): the caller then sends
%   the whole world with replace_world/2.
%
%   @error type_error(move, Move) if a move is not a move/2 term.
%   @error existence_error(world_body, Name) for a body the world lacks.
%   @error domain_error(finite_number(pose(Name)), V) for a bad pose.

move_bodies(Generation0, Moves, Generation) :-
    must_be(list, Moves),
    maplist(validate_move, Moves),
    with_mutex(world_state,
               (   current_generation(Generation0),
                   forall(member(move(N, P), Moves), replace_pose(N, P)),
                   next_generation(Generation)
               )).

validate_move(Move) :-
    (   Move = move(Name, pose(X, Y, Yaw)), atom(Name)
    ->  true
    ;   type_error(move, Move)
    ),
    (   body_fact(Name, _, _, _)
    ->  true
    ;   existence_error(world_body, Name)
    ),
    validate_pose(Name, X, Y, Yaw).

% Worlds are numbered: every change of the facts above gives the next number.
current_generation(G) :-
    flag(world_generation, G, G).

next_generation(G) :-
    flag(world_generation, G0, G0 + 1),
    G is G0 + 1.

%   same_bodies(+Bodies): Bodies are the bodies of the current world, in its order, with the same sizes, masses and
%   anchoring (their poses aside).

same_bodies(Bodies) :-
    findall(body(N, S, M, A), body_fact(N, S, M, A), Current),
    Current \== [],
    maplist(same_body, Bodies, Current).

same_body(body(N, _, S, M, A), body(N0, S0, M0, A0)) :-
    N == N0, S == S0, M == M0, A == A0.

replace_pose(Name, Pose) :-
    (   pose_fact(Name, Pose0), Pose0 == Pose
    ->  true
    ;   retractall(pose_fact(Name, _)),
        assertz(pose_fact(Name, Pose))
    ).

replace_fact(Fact) :-
    (   clause(Fact, true)
    ->  true
    ;   functor(Fact, Name, Arity),
        functor(Any, Name, Arity),
        retractall(Any),
        assertz(Fact)
    ).

world_parts(world(Bodies, Goal, Physics, Bounds), world(Bodies, Goal, Physics), Bounds) :- !.
world_parts(World, World, none).

validate_bounds(none) :- !.
validate_bounds(bounds(X0, Y0, X1, Y1)) :-
    forall(member(V, [X0, Y0, X1, Y1]), finite_number(bounds, V)),
    X0 < X1, Y0 < Y1,
    !.
validate_bounds(Bounds) :-
    domain_error(bounds(xmin_ymin_xmax_ymax_increasing), Bounds).

%!  clear_world is det.
%
%   Forgets the current world (e.g. when another scene is loaded).

clear_world :-
    with_mutex(world_state,
               (   next_generation(_),
                   retractall(body_fact(_, _, _, _)),
                   retractall(pose_fact(_, _)),
                   retractall(goal_fact(_, _)),
                   retractall(physics_fact(_, _)),
                   retractall(bounds_fact(_, _, _, _))
               )).

validate_world(World) :-
    (   World = world(Bodies, goal(GX, GY), physics(Mu, G)), is_list(Bodies)
    ->  true
    ;   type_error(world, World)
    ),
    (   scene_loaded(_) -> true ; existence_error(scene, loaded) ),
    maplist(validate_body, Bodies),
    findall(N, member(body(N, _, _, _, _), Bodies), Names),
    (   msort(Names, Sorted), sort(Names, Sorted)
    ->  true
    ;   domain_error(unique_body_names, Names)
    ),
    forall(member(V, [GX, GY]), finite_number(goal, V)),
    non_negative(friction, Mu),
    non_negative(gravity, G),
    members_of_class('ObjectsType', Objects),
    members_of_class('Robot', Robots),
    ord_union(Objects, Robots, Required),
    ord_subtract(Required, Sorted, Missing),
    (   Missing = [Obj|_]
    ->  existence_error(world_body, Obj)
    ;   true
    ).

validate_body(Body) :-
    (   Body = body(Name, pose(X, Y, Yaw), size(Hx, Hy, Hz), Mass, Anchored)
    ->  true
    ;   type_error(body, Body)
    ),
    must_be(atom, Name),
    (   ( individual_of(Name, 'ObjectsType') ; individual_of(Name, 'Robot') )
    ->  true
    ;   existence_error(scene_individual, Name)
    ),
    (   body_fact(Name, Size0, Mass0, Anchored0),
        Size0 == size(Hx, Hy, Hz), Mass0 == Mass, Anchored0 == Anchored
    ->  (   pose_fact(Name, Pose0), Pose0 == pose(X, Y, Yaw)
        ->  true                        % as the current world holds it: its numbers were checked
        ;   validate_pose(Name, X, Y, Yaw)
        )
    ;   validate_pose(Name, X, Y, Yaw),
        forall(member(V, [Hx, Hy, Hz]), positive(size(Name), V)),
        non_negative(mass(Name), Mass),
        must_be(boolean, Anchored)
    ).

validate_pose(Name, X, Y, Yaw) :-
    forall(member(V, [X, Y, Yaw]), finite_number(pose(Name), V)).

finite_number(What, V) :-
    (   rational(V)                     % integers too
    ->  true
    ;   float(V), float_class(V, Class), Class \== nan, Class \== infinite
    ->  true
    ;   domain_error(finite_number(What), V)
    ).

positive(What, V) :-
    finite_number(What, V),
    (   V > 0 -> true ; domain_error(positive(What), V) ).

non_negative(What, V) :-
    finite_number(What, V),
    (   V >= 0 -> true ; domain_error(non_negative(What), V) ).

%!  world_body(?Name, ?Pose, ?HalfExtents, ?Mass, ?Anchored) is nondet.
%
%   A body of the current world.

world_body(Name, Pose, Size, Mass, Anchored) :-
    body_fact(Name, Size, Mass, Anchored),
    pose_fact(Name, Pose).

%!  world_goal(-X, -Y) is det.
%
%   The goal position of the current world.
%
%   @error existence_error(world_state, current) when no world was set.

world_goal(X, Y) :-
    (   goal_fact(X, Y) -> true ; no_world ).

%!  world_physics(-Friction, -Gravity) is det.
%
%   Friction coefficient and gravity of the current world.
%
%   @error existence_error(world_state, current) when no world was set.

world_physics(Mu, G) :-
    (   physics_fact(Mu, G) -> true ; no_world ).

%!  world_bounds(-Xmin, -Ymin, -Xmax, -Ymax) is semidet.
%
%   The bounds of the current world; fails when the world was given without.

world_bounds(X0, Y0, X1, Y1) :-
    bounds_fact(X0, Y0, X1, Y1).

no_world :-
    throw(error(existence_error(world_state, current),
                context(_, 'no world yet: ~update_world sets it, or ~load_scene with a scene_file, or the ~scene parameter at start'))).
