:- module(world_state,
          [ replace_world/1,            % +World
            replace_world/2,            % +World, -Generation
            move_bodies/3,              % +Generation0, +Moves, -Generation
            clear_world/0,
            world_body/5,               % ?Name, ?Pose, ?HalfExtents, ?Mass, ?Anchored
            world_body_near/7,          % +Box, +Extra, ?Name, ?Pose, ?HalfExtents, ?Mass, ?Anchored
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

:- dynamic body_fact/4, pose_fact/2, goal_fact/2, physics_fact/2, bounds_fact/4,
           gridded/0, body_index/2, grid_member/3, body_cells/2, grid_everywhere/2.

% body_fact(Name, Size, Mass, Anchored), in the order the world named the bodies (the order of world_body/5's
% answers), and pose_fact(Name, Pose): a world that only moves bodies replaces only the poses that changed.
%
% In a world of more than grid_least_bodies/1 bodies, a grid of square cells indexes the bodies' footprints for
% world_body_near/7: grid_member(Key, Index, Name) for every cell the bounding box of the body's footprint touches,
% body_cells(Name, Keys) for the cells of a body, and body_index(Name, Index), its place in the world's order. A body
% wider than grid_most_cells/1 cells is grid_everywhere(Index, Name) instead, among the bodies near any box.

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
    ;   forget_bodies,
        length(Bodies, Count),
        grid_least_bodies(Least),
        (   Count > Least -> assertz(gridded) ; true ),
        forall(nth1(I, Bodies, body(N, P, S, M, A)),
               ( assertz(body_fact(N, S, M, A)),
                 assertz(pose_fact(N, P)),
                 (   gridded
                 ->  assertz(body_index(N, I)),
                     index_body(N, I, P, S)
                 ;   true
                 ) ))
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
        assertz(pose_fact(Name, Pose)),
        (   gridded
        ->  body_fact(Name, Size, _, _),
            body_index(Name, I),
            reindex_body(Name, I, Pose, Size)
        ;   true
        )
    ).

forget_bodies :-
    retractall(body_fact(_, _, _, _)),
    retractall(pose_fact(_, _)),
    retractall(body_index(_, _)),
    retractall(gridded),
    retractall(grid_member(_, _, _)),
    retractall(body_cells(_, _)),
    retractall(grid_everywhere(_, _)).

%!  world_body_near(+Box, +Extra, ?Name, ?Pose, ?HalfExtents, ?Mass, ?Anchored) is nondet.
%
%   A body of the current world (as world_body/5) that may overlap Box,
%   box(X, Y, Yaw, Hx, Hy), or that Extra names, in the world's order: every
%   body whose footprint overlaps Box is among the answers, a few others may
%   be (the caller tests the overlap). In a world of more than
%   grid_least_bodies/1 bodies it looks in the grid of the bodies' footprints
%   instead of at every body.

world_body_near(Box, Extra, Name, Pose, Size, Mass, Anchored) :-
    (   gridded, box_keys(Box, Keys)
    ->  findall(I-N, ( member(K, Keys), grid_member(K, I, N) ), Gridded),
        findall(I-N, grid_everywhere(I, N), Wide),
        findall(I-N, ( member(N, Extra), body_index(N, I) ), Added),
        append([Gridded, Wide, Added], All),
        sort(All, Near),
        member(_-Name, Near),
        world_body(Name, Pose, Size, Mass, Anchored)
    ;   world_body(Name, Pose, Size, Mass, Anchored)
    ).

index_body(Name, I, pose(X, Y, Yaw), size(Hx, Hy, _)) :-
    (   box_keys(box(X, Y, Yaw, Hx, Hy), Keys)
    ->  forall(member(K, Keys), assertz(grid_member(K, I, Name))),
        assertz(body_cells(Name, Keys))
    ;   assertz(grid_everywhere(I, Name)),
        assertz(body_cells(Name, everywhere))
    ).

reindex_body(Name, I, pose(X, Y, Yaw), size(Hx, Hy, Hz)) :-
    body_cells(Name, Old),
    (   box_keys(box(X, Y, Yaw, Hx, Hy), New), New == Old
    ->  true
    ;   retract(body_cells(Name, Old)),
        (   Old == everywhere
        ->  retractall(grid_everywhere(I, Name))
        ;   forall(member(K, Old), retractall(grid_member(K, I, Name)))
        ),
        index_body(Name, I, pose(X, Y, Yaw), size(Hx, Hy, Hz))
    ).

%   box_keys(+Box, -Keys): the keys of the grid cells the bounding box of Box touches, fails when they are more than
%   grid_most_cells/1.

box_keys(box(X, Y, Yaw, Hx, Hy), Keys) :-
    grid_cell(Cell),
    grid_most_cells(Most),
    C is abs(cos(Yaw)), S is abs(sin(Yaw)),
    X0 is floor((X - (C*Hx + S*Hy))/Cell), X1 is floor((X + (C*Hx + S*Hy))/Cell),
    Y0 is floor((Y - (S*Hx + C*Hy))/Cell), Y1 is floor((Y + (S*Hx + C*Hy))/Cell),
    (X1 - X0 + 1)*(Y1 - Y0 + 1) =< Most,
    findall(K, ( between(X0, X1, CX), between(Y0, Y1, CY), K is CX*1000003 + CY ), Keys).

% A world of at most this many bodies is scanned: its grid would cost more than it saves (task_reasoning_benchmark).
% grid_least_bodies_override/1 changes it (the plunit tests grid every world).
:- dynamic grid_least_bodies_override/1.
grid_least_bodies(Least) :-
    (   grid_least_bodies_override(Least0) -> Least = Least0 ; Least = 32 ).
grid_cell(0.5).                 % m, the side of a cell
grid_most_cells(64).            % cells of a body or box, beyond which it is near everything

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
                   forget_bodies,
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
