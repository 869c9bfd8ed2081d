:- module(manipulation,
          [ object_classification/3,    % ?Obj, ?ObjType, ?ManipType
            action_type/3,              % ?Obj, ?ObjElement, ?Action
            determine_goal_region/1,    % ?Obj
            valid_region/3,             % ?Obj, ?ObjElement, ?ValidRegion
            fixed_because/2,            % ?Obj, ?Reason
            manipulation_region/4,      % ?Obj, ?ObjElement, -LocalBox, -WorldBox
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
    computed from the object's bounding box;
  - a manipulation region is valid when no other body (the robot aside)
    overlaps it; the goal region is occupied by every object whose bounding
    box intersects it.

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
    task_knowledge(Robot, _, _, _),
    value(Robot, maxPayload, Payload),
    value(Robot, maxGraspWidth, GraspWidth),
    body(Obj, _, Size, Mass, _),
    Mass =< Payload,
    once(( part(Obj, _, Ox, Oy), Nx*Ox + Ny*Oy =< -cos(pi/12) )),
    extent_along(Size, Nx, Ny, Half),
    2*Half =< GraspWidth.

part(Obj, Part, Nx, Ny) :-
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
    body(Obj, Pose, Size, _, _),
    part(Obj, Element, Nx, Ny),
    required_value(Element, manipulationRegionDepth, Depth),
    extent_along(Size, Nx, Ny, Along),
    extent_along(Size, Ny, Nx, Across),
    Distance is Along + Depth/2,
    Cx is Nx*Distance, Cy is Ny*Distance,
    Yaw is atan2(Ny, Nx),
    HalfDepth is Depth/2,
    Local = box(Cx, Cy, Yaw, HalfDepth, Across),
    box_to_world(Pose, Local, World).

%!  valid_region(?Obj, ?ObjElement, ?ValidRegion) is nondet.
%
%   ValidRegion is `true` when the manipulation region of ObjElement is free
%   of other bodies (the robot does not count), `false` otherwise.
%
%   @error type_error(boolean, ValidRegion) if bound to another term.

valid_region(Obj, Element, Valid) :-
    (   var(Valid) -> true ; must_be(boolean, Valid) ),
    manipulation_region(Obj, Element, _, Region),
    (   region_occupied(Obj, Region)
    ->  V = false
    ;   V = true
    ),
    Valid = V.

region_occupied(Obj, Region) :-
    task_knowledge(Robot, _, _, _),
    world_body(Other, pose(X, Y, Yaw), size(Hx, Hy, _), _, _),
    Other \== Obj,
    Other \== Robot,
    Box = box(X, Y, Yaw, Hx, Hy),
    boxes_overlap(Region, Box),
    !.

%!  determine_goal_region(?Obj) is nondet.
%
%   Obj is an object occupying the goal region at the current poses, or
%   `null` when the goal region is free.

determine_goal_region(Obj) :-
    (   ( var(Obj) ; Obj == null ) -> true ; scene_object_check(Obj) ),
    goal_region(Cx, Cy, Radius),
    findall(O, ( scene_object(O),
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
