:- module(test_world,
          [ load_fixture/0,
            load_object_goal_fixture/0,
            set_fixture_world_in_bounds/1, % +Moves
            fixture_world/1,            % -World
            fixture_world/2,            % +Moves, -World
            set_fixture_world/1         % +Moves
          ]).
:- use_module(ontology).
:- use_module(world_state).

/** <module> Fixture for the reasoner's plunit tests

Loads the TBox and owl/test/fixture_scene.owl and builds world terms in which
bodies can be moved: Moves is a list of Name-pose(X, Y, Yaw).
*/

load_fixture :-
    load_fixture_scene('fixture_scene.owl').

%   The same bodies, with a GoalState that asks for the crate in the goal region.
load_object_goal_fixture :-
    load_fixture_scene('fixture_object_goal.owl').

load_fixture_scene(SceneFile) :-
    module_property(test_world, file(File)),
    file_directory_name(File, Dir),
    atomic_list_concat([Dir, '/../owl/manipulation.owl'], TBox),
    atomic_list_concat([Dir, '/../owl/test/', SceneFile], Scene),
    load_ontology(TBox),
    load_scene(Scene),
    set_fixture_world([]).

fixture_world(World) :-
    fixture_world([], World).

fixture_world(Moves, world(Bodies, goal(0.0, 0.0), physics(0.5, 9.81))) :-
    findall(body(N, Pose, S, M, A),
            ( fixture_body(N, Pose0, S, M, A),
              ( memberchk(N-Pose, Moves) -> true ; Pose = Pose0 ) ),
            Bodies).

set_fixture_world(Moves) :-
    fixture_world(Moves, World),
    replace_world(World).

%   The fixture world, moved, inside the bounds [-4, 4] x [-4, 4].
set_fixture_world_in_bounds(Moves) :-
    fixture_world(Moves, world(Bodies, Goal, Physics)),
    replace_world(world(Bodies, Goal, Physics, bounds(-4.0, -4.0, 4.0, 4.0))).

fixture_body(gripper_robot, pose(-2.0, -2.0, 0.0), size(0.2, 0.2, 0.2), 1.0, false).
fixture_body(crate,         pose(0.0, 0.0, 0.0),   size(0.1, 0.1, 0.1), 1.0, false).
fixture_body(trolley,       pose(2.0, 0.0, 0.0),   size(0.3, 0.5, 0.3), 1.5, false).
fixture_body(pillar,        pose(0.0, 2.0, 0.0),   size(0.2, 0.2, 0.5), 5.0, false).
fixture_body(safe_box,      pose(-2.0, 1.0, 0.0),  size(0.3, 0.3, 0.3), 100.0, false).
fixture_body(wagon,         pose(3.0, -2.0, 0.0),  size(0.3, 0.2, 0.3), 1.0, false).
fixture_body(shelf,         pose(2.0, 2.5, 0.0),   size(0.5, 0.2, 0.8), 20.0, true).
