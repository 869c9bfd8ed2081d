:- module(manipulation,
          [ object_classification/3,    % ?Obj, ?ObjType, ?ManipType
            action_type/3,              % ?Obj, ?ObjElement, ?Action
            determine_goal_region/1,    % ?Obj
            valid_region/3,             % ?Obj, ?ObjElement, ?ValidRegion
            fixed_because/2,            % ?Obj, ?Reason
            manipulation_region/4,      % ?Obj, ?ObjElement, -LocalBox, -WorldBox
            grasp_region/4,             % ?Obj, ?ObjElement, -LocalBox, -WorldBox
            place_region/3,             % ?Obj, -Kind, -WorldBox
            gripper/3,                  % -MaxPayload, -MaxGraspWidth, -GraspRegionDepth
            goal_object/1,              % -Obj
            task_knowledge/4            % -Robot, -GoalRadius, -MaxPushForce, -MaxSpeed
          ]).
:- set_prolog_flag(optimise, true).
:- use_module(ontology).
:- use_module(world_state).
:- use_module(geometry).

/** <module> Manipulation reasoning of the ontological physics-based planner

The four predicates of the paper (section IV-B), inferred from the abstract
knowledge K (the OWL TBox and the scene ABox) and from the instantiated world
facts of module world_state:

  - an object is *fixed* when the ontology predefines it as FixedObject, when
    it is anchored to the world, or when its sliding friction is more than
    the robot can push; otherwise it is *manipulatable*, and then
    *constrained* when one of its elements restricts its motion (a wheel
    drive lets it move only along the rolling direction) and *free*
    otherwise;
  - a part admits *push* when the object is free, or when the part's face
    normal is parallel to an allowed motion direction; it admits *pick*
    (and *place*) when the robot's gripper spans the object across that part
    and can carry its mass;
  - each pushable part has a manipulation region: a box adjacent to the
    part's face, as wide as the face and manipulationRegionDepth deep,
    computed from the object's bounding box; each part that admits pick has
    a grasp region, the same box graspRegionDepth (the robot's) deep;
  - a part's regions are valid when no other body (the robot aside)
    overlaps them; the goal region is occupied by every object whose bounding
    box intersects it (the object a GoalState names aside: its goal is to be
    there);
  - a held object may be put down in a place region: the task's target
    region when the goal names that object, and free floor: cells of the
    world bounds where the object's footprint, turned any way, overlaps
    neither the goal region, nor another body.

Object and element names are the local names of the scene's individuals.
Atoms bound to names the scene does not know raise existence errors.
*/

%!  object_classification(?Obj, ?ObjType, ?ManipType) is nondet.
%
%   ObjType is `fixed` or `manipulatable`; ManipType is `none` for fixed
%   objects and `free` or `constrained` for manipulatable ones.
%
%   @error existence_error(object, Obj) if Obj is bound to an unknown object.
%   @error existence_error(world_body, Obj) if the world lacks Obj.

object_classification(Obj, ObjType, ManipType) :-
    scene_object(Obj),
    classify(Obj, Type, Manip),
    ObjType = Type,
    ManipType = Manip.

classify(Obj, fixed, none) :-
    fixed_because(Obj, _),
    !.
classify(Obj, manipulatable, constrained) :-
    motion_direction(Obj, _, _),
    !.
classify(_, manipulatable, free).

%!  fixed_because(?Obj, ?Reason) is nondet.
%
%   Reason is why Obj is fixed: `predefined`, `anchored` or `too_heavy`.

fixed_because(Obj, Reason) :-
    scene_object(Obj),
    fixed_reason(Obj, Reason).

fixed_reason(Obj, predefined) :-
    individual_of(Obj, 'FixedObject').
fixed_reason(Obj, anchored) :-
    body(Obj, _, _, _, true).
fixed_reason(Obj, too_heavy) :-
    body(Obj, _, _, Mass, _),
    world_physics(Mu, G),
    task_knowledge(_, _, MaxForce, _),
    Mass*G*Mu > MaxForce.

motion_direction(Obj, Dx, Dy) :-
    atom(Obj),
    !,
    inferred_from_k(motion_direction, Obj, X-Y, motion_direction_in_k(Obj, X, Y), Directions),
    member(Dx-Dy, Directions).
motion_direction(Obj, Dx, Dy) :-
    motion_direction_in_k(Obj, Dx, Dy).

motion_direction_in_k(Obj, Dx, Dy) :-
    related(Obj, hasElement, Drive),
    individual_of(Drive, 'WheelDrive'),
    unit_vector(Drive, rollingDirectionX, rollingDirectionY, Dx, Dy).

%!  action_type(?Obj, ?ObjElement, ?Action) is nondet.
%
%   Obj can be manipulated from its element ObjElement with Action (`push`,
%   `pick` or `place`).
%
%   @error existence_error(object, Obj) if Obj is bound to an unknown object.

action_type(Obj, Element, Action) :-
    object_classification(Obj, manipulatable, Manip),
    part(Obj, Element, Nx, Ny),
    part_action(Obj, Manip, Nx, Ny, Action).

part_action(Obj, Manip, Nx, Ny, push) :-
    pushable(Obj, Manip, Nx, Ny).
part_action(Obj, _, Nx, Ny, Pick) :-
    graspable(Obj, Nx, Ny),
    member(Pick, [pick, place]).

pushable(_, free, _, _).
pushable(Obj, constrained, Nx, Ny) :-
    once(( motion_direction(Obj, Dx, Dy),
           abs(Nx*Dx + Ny*Dy) >= cos(pi/12) )).

graspable(Obj, Nx, Ny) :-
    gripper(Payload, GraspWidth, _),
    body(Obj, _, Size, Mass, _),
    Mass =< Payload,
    once(( part(Obj, _, Ox, Oy), Nx*Ox + Ny*Oy =< -cos(pi/12) )),
    extent_along(Size, Nx, Ny, Half),
    2*Half =< GraspWidth.

part(Obj, Part, Nx, Ny) :-
    atom(Obj),
    !,
    inferred_from_k(part, Obj, P-X-Y, part_in_k(Obj, P, X, Y), Parts),
    member(Part-Nx-Ny, Parts).
part(Obj, Part, Nx, Ny) :-
    part_in_k(Obj, Part, Nx, Ny).

part_in_k(Obj, Part, Nx, Ny) :-
    related(Obj, hasElement, Part),
    individual_of(Part, 'ObjectPart'),
    unit_vector(Part, faceNormalX, faceNormalY, Nx, Ny).

unit_vector(Individual, PropX, PropY, Ux, Uy) :-
    required_value(Individual, PropX, X),
    required_value(Individual, PropY, Y),
    Norm is sqrt(X*X + Y*Y),
    (   Norm > 0
    ->  Ux is X/Norm, Uy is Y/Norm
    ;   domain_error(non_zero_vector(Individual, PropX, PropY), (X, Y))
    ).

required_value(Individual, Property, Value) :-
    (   value(Individual, Property, V), number(V)
    ->  Value = V
    ;   existence_error(numeric_property(Property), Individual)
    ).

extent_along(size(Hx, Hy, _), Nx, Ny, Extent) :-
    Extent is abs(Nx)*Hx + abs(Ny)*Hy.

%!  manipulation_region(?Obj, ?ObjElement, -LocalBox, -WorldBox) is nondet.
%
%   The manipulation region of a pushable element, as box(Cx, Cy, Yaw, Hx, Hy)
%   in the object's frame (LocalBox) and in the world at the current pose
%   (WorldBox). Hx is the half depth along the face normal.

manipulation_region(Obj, Element, Local, World) :-
    action_type(Obj, Element, push),
    required_value(Element, manipulationRegionDepth, Depth),
    face_region(Obj, Element, Depth, Local, World).

%!  grasp_region(?Obj, ?ObjElement, -LocalBox, -WorldBox) is nondet.
%
%   The grasp region of an element that admits pick: where the robot's centre
%   must be to grasp Obj there, a box adjacent to the element's face,
%   graspRegionDepth deep, in the object's frame and in the world.

grasp_region(Obj, Element, Local, World) :-
    action_type(Obj, Element, pick),
    gripper(_, _, Depth),
    face_region(Obj, Element, Depth, Local, World).

face_region(Obj, Element, Depth, Local, World) :-
    body(Obj, Pose, Size, _, _),
    part(Obj, Element, Nx, Ny),
    extent_along(Size, Nx, Ny, Along),
    extent_along(Size, Ny, Nx, Across),
    Distance is Along + Depth/2,
    Cx is Nx*Distance, Cy is Ny*Distance,
    Yaw is atan2(Ny, Nx),
    HalfDepth is Depth/2,
    Local = box(Cx, Cy, Yaw, HalfDepth, Across),
    box_to_world(Pose, Local, World).

%!  gripper(-MaxPayload, -MaxGraspWidth, -GraspRegionDepth) is semidet.
%
%   The task robot's gripper; fails when the robot has none (it lacks one of
%   maxPayload, maxGraspWidth and graspRegionDepth).

gripper(Payload, Width, Depth) :-
    task_knowledge(Robot, _, _, _),
    value(Robot, maxPayload, P), number(P),
    value(Robot, maxGraspWidth, W), number(W),
    value(Robot, graspRegionDepth, D), number(D),
    !,
    Payload = P, Width = W, Depth = D.

%!  valid_region(?Obj, ?ObjElement, ?ValidRegion) is nondet.
%
%   ValidRegion is `true` when the regions of ObjElement (its manipulation
%   region when it admits push, its grasp region when it admits pick) are
%   free of other bodies (the robot does not count), `false` otherwise.
%
%   @error type_error(boolean, ValidRegion) if bound to another term.

valid_region(Obj, Element, Valid) :-
    (   var(Valid) -> true ; must_be(boolean, Valid) ),
    element_regions(Obj, Element, Regions),
    (   member(Region, Regions), region_occupied(Obj, Region)
    ->  V = false
    ;   V = true
    ),
    Valid = V.

element_regions(Obj, Element, Regions) :-
    object_classification(Obj, manipulatable, _),
    part(Obj, Element, _, _),
    findall(World, manipulation_region(Obj, Element, _, World), Push),
    findall(World, grasp_region(Obj, Element, _, World), Grasp),
    append(Push, Grasp, Regions),
    Regions \== [].

region_occupied(Obj, Region) :-
    task_knowledge(Robot, _, _, _),
    world_body_near(Region, [], Other, pose(X, Y, Yaw), size(Hx, Hy, _), _, _),
    Other \== Obj,
    Other \== Robot,
    Box = box(X, Y, Yaw, Hx, Hy),
    boxes_overlap(Region, Box),
    !.

%!  place_region(?Obj, -Kind, -WorldBox) is nondet.
%
%   Where Obj, once picked, may be put down: Kind `target` for the task's
%   target region when the goal names Obj (the square inside the goal
%   circle), then Kind `floor` for every free cell of the world bounds: a
%   square of side twice the radius of Obj's footprint whose every point is a
%   centre at which Obj, turned any way, lies inside the bounds and overlaps
%   neither the goal region nor another body (the robot and Obj aside).
%   Nothing for an object no part of which admits pick; no floor without
%   world bounds.

place_region(Obj, target, box(Cx, Cy, 0.0, Half, Half)) :-
    scene_object(Obj),
    goal_object(Obj),
    once(action_type(Obj, _, pick)),
    goal_region(Cx, Cy, Radius),
    Half is Radius/sqrt(2).
place_region(Obj, floor, Box) :-
    scene_object(Obj),
    once(action_type(Obj, _, pick)),
    world_bounds(X0, Y0, X1, Y1),
    body(Obj, _, size(Hx, Hy, _), _, _),
    R is sqrt(Hx*Hx + Hy*Hy),
    Step is 2*R,
    goal_region(Gx, Gy, GoalRadius),
    task_knowledge(Robot, _, _, _),
    findall(box(X, Y, Yaw, BHx, BHy),
            ( world_body(Other, pose(X, Y, Yaw), size(BHx, BHy, _), _, _),
              Other \== Obj, Other \== Robot ),
            Obstacles),
    cell_centre(X0, X1, R, Step, Cx),
    cell_centre(Y0, Y1, R, Step, Cy),
    Reach = box(Cx, Cy, 0.0, Step, Step),
    \+ box_circle_overlap(Reach, Gx, Gy, GoalRadius),
    \+ ( member(Obstacle, Obstacles), boxes_overlap(Reach, Obstacle) ),
    Box = box(Cx, Cy, 0.0, R, R).

%   Centres of cells of side Step = 2R from Low + 2R to High - 2R: a centre
%   anywhere in such a cell keeps a footprint of radius R inside [Low, High].
cell_centre(Low, High, R, Step, C) :-
    Count is floor((High - Low - 4*R)/Step + 1.0e-9),
    between(0, Count, K),
    C is Low + 2*R + K*Step.

%!  determine_goal_region(?Obj) is nondet.
%
%   Obj is an object occupying the goal region at the current poses, or
%   `null` when the goal region is free.

determine_goal_region(Obj) :-
    (   ( var(Obj) ; Obj == null ) -> true ; scene_object_check(Obj) ),
    goal_region(Cx, Cy, Radius),
    findall(O, world_body_near(box(Cx, Cy, 0.0, Radius, Radius), [], O, _, _, _, _), Near),
    sort(Near, NearSet),                % the scene's objects in their order, the order of scene_object/1
    findall(O, ( member(O, NearSet),
                 individual_of(O, 'ObjectsType'),
                 \+ goal_object(O),
                 body_box(O, Box),
                 box_circle_overlap(Box, Cx, Cy, Radius) ),
            Occupants),
    (   Occupants == []
    ->  Obj = null
    ;   member(Obj, Occupants)
    ).

goal_region(Cx, Cy, Radius) :-
    task_knowledge(_, Radius, _, _),
    world_goal(Cx, Cy).

%!  task_knowledge(-Robot, -GoalRadius, -MaxPushForce, -MaxSpeed) is det.
%
%   The robot of the scene's goal state, the goal region's radius and the
%   robot's push force and speed limits.
%
%   @error existence_error(goal_state, Scene) if the scene has no goal state
%          with a robot, or existence_error(goal_region, Scene) without a
%          goal region around it.

task_knowledge(Robot, Radius, MaxForce, MaxSpeed) :-
    inferred_from_k(task_knowledge, scene, t(R, Ra, F, S), task_knowledge_in_k(R, Ra, F, S), [t(Robot, Radius, MaxForce, MaxSpeed)]).

task_knowledge_in_k(Robot, Radius, MaxForce, MaxSpeed) :-
    (   individual_of(Goal, 'GoalState'), related(Goal, stateOfRobot, R)
    ->  Robot = R
    ;   scene_name(Scene), existence_error(goal_state, Scene)
    ),
    (   individual_of(Region, 'GoalRegion'), related(Region, regionAround, Goal)
    ->  required_value(Region, regionRadius, Radius)
    ;   scene_name(Scene), existence_error(goal_region, Scene)
    ),
    required_value(Robot, maxPushForce, MaxForce),
    required_value(Robot, maxSpeed, MaxSpeed).

%!  goal_object(-Obj) is semidet.
%
%   The object the scene's GoalState asks for (stateOfObject): then the goal
%   is Obj resting in the goal region, not the robot reaching it. Fails for a
%   goal of the robot.

goal_object(Obj) :-
    individual_of(Goal, 'GoalState'),
    related(Goal, stateOfObject, O),
    !,
    Obj = O.

scene_name(Scene) :-
    (   scene_loaded(Scene) -> true ; existence_error(scene, loaded) ).

scene_object(Obj) :-
    (   var(Obj)
    ->  individual_of(Obj, 'ObjectsType')
    ;   scene_object_check(Obj)
    ).

scene_object_check(Obj) :-
    must_be(atom, Obj),
    (   individual_of(Obj, 'ObjectsType')
    ->  true
    ;   existence_error(object, Obj)
    ).

body(Obj, Pose, Size, Mass, Anchored) :-
    (   world_body(Obj, P, S, M, A)
    ->  Pose = P, Size = S, Mass = M, Anchored = A
    ;   existence_error(world_body, Obj)
    ).

body_box(Obj, box(X, Y, Yaw, Hx, Hy)) :-
    body(Obj, pose(X, Y, Yaw), size(Hx, Hy, _), _, _).
