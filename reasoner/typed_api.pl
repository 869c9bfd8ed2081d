:- module(typed_api,
          [ region_row/7,               % ?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy
            grasp_region_row/7,         % ?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy
            place_region_row/7,         % ?Obj, -Kind, -Cx, -Cy, -Yaw, -Hx, -Hy
            gripper_row/4,              % -HasGripper, -MaxPayload, -MaxGraspWidth, -GraspRegionDepth
            goal_object_row/1,          % -Obj ('' for the robot's goal)
            infeasibility_row/3,        % ?Obj, -ReasonText, -Explanation
            clearing_step_row/13        % the steps of clearing_plan/2, in order
          ]).
:- use_module(manipulation).
:- use_module(task).

/** <module> Flat answers for the reasoner's typed services

Answers whose terms are compound, flattened to atoms and numbers so that the
C++ side reads them argument by argument.
*/

%!  region_row(?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy) is nondet.
%
%   The manipulation region of Element in the frame of Obj, flattened.

region_row(Obj, Element, Cx, Cy, Yaw, Hx, Hy) :-
    manipulation_region(Obj, Element, box(Cx, Cy, Yaw, Hx, Hy), _).

%!  grasp_region_row(?Obj, ?Element, -Cx, -Cy, -Yaw, -Hx, -Hy) is nondet.
%
%   The grasp region of Element in the frame of Obj, flattened.

grasp_region_row(Obj, Element, Cx, Cy, Yaw, Hx, Hy) :-
    grasp_region(Obj, Element, box(Cx, Cy, Yaw, Hx, Hy), _).

%!  place_region_row(?Obj, -Kind, -Cx, -Cy, -Yaw, -Hx, -Hy) is nondet.
%
%   A place region of Obj in the world, flattened.

place_region_row(Obj, Kind, Cx, Cy, Yaw, Hx, Hy) :-
    place_region(Obj, Kind, box(Cx, Cy, Yaw, Hx, Hy)).

%!  gripper_row(-HasGripper, -MaxPayload, -MaxGraspWidth, -GraspRegionDepth) is det.
%
%   gripper/3, or HasGripper = false and zeros for a robot without one.

gripper_row(Has, Payload, Width, Depth) :-
    (   gripper(Payload, Width, Depth)
    ->  Has = true
    ;   Has = false, Payload = 0.0, Width = 0.0, Depth = 0.0
    ).

%!  goal_object_row(-Obj) is det.
%
%   goal_object/1, or '' when the goal is the robot's.

goal_object_row(Obj) :-
    (   goal_object(O) -> Obj = O ; Obj = '' ).

%!  infeasibility_row(?Obj, -ReasonText, -Explanation) is nondet.
%
%   An answer of goal_infeasible/2 with its reason written as text and
%   explained in words.

infeasibility_row(Obj, ReasonText, Explanation) :-
    goal_infeasible(Obj, Reason),
    format(string(ReasonText), "~q", [Reason]),
    infeasibility_message(Obj, Reason, Explanation).

%!  clearing_step_row(-Body, -Element, -Dx, -Dy, -Distance, -Purpose, -TargetIsGoal, -Cx, -Cy, -Yaw, -Hx, -Hy,
%!                    -Cost) is nondet.
%
%   The steps of clearing_plan/2, in order, flattened: TargetIsGoal is true
%   when the step frees the goal, false when Body must leave the box.

clearing_step_row(Body, Element, Dx, Dy, Distance, Purpose, TargetIsGoal, Cx, Cy, Yaw, Hx, Hy, Cost) :-
    clearing_plan(Steps, _),
    member(push(Body, Element, Dx, Dy, Distance, Why, Target, Cost), Steps),
    purpose_text(Why, Purpose),
    (   Target == goal
    ->  TargetIsGoal = true, Cx = 0.0, Cy = 0.0, Yaw = 0.0, Hx = 0.0, Hy = 0.0
    ;   TargetIsGoal = false, Target = box(Cx, Cy, Yaw, Hx, Hy)
    ).
