"""PDDL domains (srp_domain_*) and task planning (srp_plan, srp_task_plan_*)."""
from __future__ import annotations

import ctypes
from typing import List, Optional, Sequence, Tuple

import numpy as np

from . import _ffi
from ._core import (Handle, Options, bad, check, get_count, get_string, handle_arg, int_pairs,
                    path_arg, sized, text, to_record)
from ._core import PathLike
from .catalog import Catalog
from .robot import Robot
from .scene import Scene
from .graph import SceneGraph, SceneGraphOptions
from ._lib import lib


class Domain(Handle):
    """srp_domain: an immutable PDDL domain (may be shared between threads)."""

    _ctype = _ffi.srp_domain
    _destroy = "srp_domain_destroy"

    @classmethod
    def load(cls, path: PathLike) -> Domain:
        """srp_domain_load: a user PDDL domain file."""
        out = cls._out()
        check(lib().srp_domain_load(path_arg(path), ctypes.byref(out)))
        return cls._adopt(out)

    @classmethod
    def default(cls) -> Domain:
        """srp_domain_default: the built-in pick-and-place domain."""
        out = cls._out()
        check(lib().srp_domain_default(ctypes.byref(out)))
        return cls._adopt(out)

    def to_pddl(self) -> str:
        """srp_domain_to_pddl."""
        return get_string(lib().srp_domain_to_pddl, self._handle)


class PlanOptions(Options, _ffi.srp_plan_options):
    """srp_plan_options, filled by srp_plan_options_init. Fields: planner (SRP_PLANNER_*),
    max_nodes, time_limit_s, table_goals; graph=SceneGraphOptions; goal_near_pairs=[(parent_id,
    child_id), ...]; motion: robot=Robot, use_table_from_base, table_from_base (set from a
    7-array pose; reads back as the raw srp_pose),
    table_size_x, table_size_y, velocity_scale, motion_time_limit_s, motion_seed, max_replans.
    graph, the pairs and the robot are kept alive by this object."""
    _init = "srp_plan_options_init"

    def _set(self, name, value):
        if name == "graph":
            self.set_graph(value)
        elif name == "goal_near_pairs":
            self.set_goal_near_pairs(value)
        elif name == "robot":
            self.set_robot(value)
        elif name == "num_goal_near_pairs":
            raise bad("PlanOptions: set goal_near_pairs, not num_goal_near_pairs")
        else:
            Options._set(self, name, value)

    def set_graph(self, graph: Optional[SceneGraph]) -> None:
        """Scene graph options for both scenes (SceneGraphOptions) or None for the defaults."""
        if graph is not None and not isinstance(graph, SceneGraphOptions):
            raise bad("PlanOptions.graph must be srp.SceneGraphOptions")
        self._graph = graph
        self.graph = None if graph is None else ctypes.cast(
            ctypes.pointer(graph), ctypes.POINTER(_ffi.srp_scene_graph_options))

    def set_robot(self, robot: Optional[Robot]) -> None:
        """The robot whose motions the plan gets (srp.Robot), or None for a task plan only."""
        if robot is not None and not isinstance(robot, Robot):
            raise bad("PlanOptions.robot must be srp.Robot")
        self._robot = robot
        self.robot = None if robot is None else robot._handle

    def set_goal_near_pairs(self, pairs: Sequence[Tuple[int, int]]) -> None:
        """The goal's declared near pairs [(parent_id, child_id), ...] or None."""
        arr, n = int_pairs(pairs, "PlanOptions.goal_near_pairs")
        self._pairs = arr
        self.goal_near_pairs = arr
        self.num_goal_near_pairs = n


class TaskPlan(Handle):
    """srp_task_plan: an immutable plan (may be read from many threads)."""

    _ctype = _ffi.srp_task_plan
    _destroy = "srp_task_plan_destroy"

    def action_count(self) -> int:
        """srp_task_plan_action_count."""
        return get_count(lib().srp_task_plan_action_count, self._handle)

    __len__ = action_count

    def action(self, index: int) -> tuple:
        """srp_task_plan_action as a PlanAction record (object indices into the initial scene)."""
        a = sized(_ffi.srp_plan_action)
        check(lib().srp_task_plan_action(self._handle, int(index), ctypes.byref(a)))
        return to_record(a, "PlanAction")

    def actions(self) -> List[tuple]:
        return [self.action(i) for i in range(self.action_count())]

    def action_arg(self, index: int, arg_index: int) -> str:
        """srp_task_plan_action_arg: (PDDL object name, catalog id or -1)."""
        name = ctypes.c_char_p()
        object_id = ctypes.c_int32(-1)
        check(lib().srp_task_plan_action_arg(self._handle, int(index), int(arg_index), ctypes.byref(name),
                                             ctypes.byref(object_id)))
        return text(name.value), object_id.value

    def stats(self) -> tuple:
        """srp_task_plan_stats as a PlanStats record."""
        s = sized(_ffi.srp_plan_stats)
        check(lib().srp_task_plan_stats(self._handle, ctypes.byref(s)))
        return to_record(s, "PlanStats")

    def problem_pddl(self) -> str:
        """srp_task_plan_problem_pddl."""
        return get_string(lib().srp_task_plan_problem_pddl, self._handle)

    def write_pddl(self, directory: PathLike) -> None:
        """srp_task_plan_write_pddl: domain.pddl and problem.pddl into directory."""
        check(lib().srp_task_plan_write_pddl(self._handle, path_arg(directory)))

    # ---- motion of a plan made with a robot (PlanOptions.robot) ----
    def motion(self, action: int) -> tuple:
        """srp_task_plan_motion as an ActionMotion record (NotFoundError without a robot)."""
        m = sized(_ffi.srp_action_motion)
        check(lib().srp_task_plan_motion(self._handle, int(action), ctypes.byref(m)))
        return to_record(m, "ActionMotion")

    def segment(self, action: int, segment: int) -> tuple:
        """srp_task_plan_segment as a MotionSegment record; action -1 = the return home."""
        s = sized(_ffi.srp_motion_segment)
        check(lib().srp_task_plan_segment(self._handle, int(action), int(segment), ctypes.byref(s)))
        return to_record(s, "MotionSegment")

    def segment_points(self, action: int, segment: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """srp_task_plan_segment_points: (times (n,), positions (n, dof), velocities (n, dof)),
        float64, seconds and joint units."""
        info = self.segment(action, segment)
        times = np.zeros(info.num_points, np.float64)
        pos = np.zeros((info.num_points, info.dof), np.float64)
        vel = np.zeros((info.num_points, info.dof), np.float64)
        dp = ctypes.POINTER(ctypes.c_double)
        check(lib().srp_task_plan_segment_points(self._handle, int(action), int(segment),
                                                 times.ctypes.data_as(dp), pos.ctypes.data_as(dp),
                                                 vel.ctypes.data_as(dp), info.num_points))
        return times, pos, vel

    def replans(self) -> int:
        """srp_task_plan_replans: task-level replans the motion needed."""
        n = ctypes.c_int32(0)
        check(lib().srp_task_plan_replans(self._handle, ctypes.byref(n)))
        return n.value


def plan(catalog: Catalog, initial: Scene, goal: Scene, domain: Optional[Domain] = None,
         options: Optional[PlanOptions] = None) -> TaskPlan:
    """srp_plan: a TaskPlan from the initial Scene to the relations of the goal Scene. domain: a
    Domain or None (built-in); options: PlanOptions or None."""
    if options is not None and not isinstance(options, PlanOptions):
        raise bad("plan: options must be srp.PlanOptions")
    out = TaskPlan._out()
    args = (handle_arg(catalog, Catalog, "plan: catalog"), handle_arg(initial, Scene, "plan: initial"),
            handle_arg(goal, Scene, "plan: goal"), handle_arg(domain, Domain, "plan: domain", True))
    check(lib().srp_plan(*args, options, ctypes.byref(out)))
    return TaskPlan._adopt(out)


class Goal(Handle):
    """srp_goal: declared goal relations (immutable; may be shared between threads)."""

    _ctype = _ffi.srp_goal
    _destroy = "srp_goal_destroy"

    @classmethod
    def create(cls, relations: Sequence[Tuple[int, int, int]]) -> Goal:
        """srp_goal_create from [(kind SRP_GOAL_*, child_id, parent_id), ...]."""
        arr = (_ffi.srp_goal_relation * max(1, len(relations)))()
        for i, (kind, child, parent) in enumerate(relations):
            arr[i] = _ffi.srp_goal_relation(int(kind), int(child), int(parent))
        out = cls._out()
        check(lib().srp_goal_create(arr, len(relations), ctypes.byref(out)))
        return cls._adopt(out)

    @classmethod
    def parse(cls, catalog: Catalog, text_: str) -> Goal:
        """srp_goal_parse: JSON ([{"on": ["mug", "plate"]}, ...]) or PDDL ((:goal (and ...)))."""
        out = cls._out()
        check(lib().srp_goal_parse(handle_arg(catalog, Catalog, "Goal.parse: catalog"), text_.encode(),
                                   ctypes.byref(out)))
        return cls._adopt(out)

    def relation_count(self) -> int:
        """srp_goal_relation_count."""
        return get_count(lib().srp_goal_relation_count, self._handle)

    __len__ = relation_count

    def relation(self, index: int) -> Tuple[int, int, int]:
        """srp_goal_relation_at: (kind, child_id, parent_id)."""
        r = _ffi.srp_goal_relation()
        check(lib().srp_goal_relation_at(self._handle, int(index), ctypes.byref(r)))
        return r.kind, r.child_id, r.parent_id


class Problem(Handle):
    """srp_problem: a PDDL problem read against a Domain (immutable)."""

    _ctype = _ffi.srp_problem
    _destroy = "srp_problem_destroy"

    @classmethod
    def load(cls, domain: Domain, path: PathLike) -> Problem:
        """srp_problem_load: a PDDL problem file."""
        out = cls._out()
        check(lib().srp_problem_load(handle_arg(domain, Domain, "Problem.load: domain"), path_arg(path),
                                     ctypes.byref(out)))
        return cls._adopt(out)

    @classmethod
    def parse(cls, domain: Domain, text_: str) -> Problem:
        """srp_problem_parse: PDDL problem text."""
        out = cls._out()
        check(lib().srp_problem_parse(handle_arg(domain, Domain, "Problem.parse: domain"), text_.encode(),
                                      ctypes.byref(out)))
        return cls._adopt(out)


def _options_arg(options: Optional[PlanOptions], what: str) -> Optional[PlanOptions]:
    if options is not None and not isinstance(options, PlanOptions):
        raise bad(what + ": options must be srp.PlanOptions")
    return options


def plan_goal(catalog: Catalog, initial: Scene, goal: Goal, domain: Optional[Domain] = None,
              options: Optional[PlanOptions] = None) -> TaskPlan:
    """srp_plan_goal: a TaskPlan from the initial Scene until the declared Goal holds."""
    out = TaskPlan._out()
    args = (handle_arg(catalog, Catalog, "plan_goal: catalog"), handle_arg(initial, Scene, "plan_goal: initial"),
            handle_arg(goal, Goal, "plan_goal: goal"), handle_arg(domain, Domain, "plan_goal: domain", True))
    check(lib().srp_plan_goal(*args, _options_arg(options, "plan_goal"), ctypes.byref(out)))
    return TaskPlan._adopt(out)


def plan_pddl(domain: Domain, problem: Problem, options: Optional[PlanOptions] = None) -> TaskPlan:
    """srp_plan_pddl: a TaskPlan for a PDDL Problem in its Domain."""
    out = TaskPlan._out()
    check(lib().srp_plan_pddl(handle_arg(domain, Domain, "plan_pddl: domain"),
                              handle_arg(problem, Problem, "plan_pddl: problem"),
                              _options_arg(options, "plan_pddl"), ctypes.byref(out)))
    return TaskPlan._adopt(out)
