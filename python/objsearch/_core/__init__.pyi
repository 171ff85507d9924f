"""
objsearch's C++ core (private: use the objsearch package)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
from . import generators
__all__: list[str] = ['Action', 'BaseOptions', 'BuildOptions', 'BuildReport', 'CellOptions', 'Error', 'HiddenWorld', 'Improvement', 'KeyplaceOptions', 'OcclusionOptions', 'ParameterInfo', 'PickOptions', 'PlacementOptions', 'Plan', 'PlanStats', 'PlannerInfo', 'Problem', 'ProblemBuilder', 'RayScene', 'RobotModel', 'Scene', 'SearchSession', 'SimpleManipulatorOptions', 'Status', 'Step', 'StopReason', 'Stopped', 'SweptOptions', 'apply_corrections', 'build_problem', 'evaluate', 'generators', 'load_plan', 'load_problem', 'load_scene', 'plan', 'planners', 'read_srdf', 'robot_named', 'save_problem', 'save_scene', 'simulate_hidden_searches', 'simulate_searches']
class Error(ValueError):
    pass
class Stopped(RuntimeError):
    pass
class Problem:
    """
    A search problem (objsearch.problem/1), validated
    """
    @staticmethod
    def from_dict(data: typing.Any) -> Problem:
        """
        A problem from the dict form of its JSON (validated)
        """
    @staticmethod
    def from_json(text: str, source: str = '<problem>') -> Problem:
        """
        Parse and validate a problem from JSON text (Ctrl-C stops it)
        """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict[str, typing.Any]:
        """
        The dict form of the problem's JSON (objsearch.problem/1)
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 1, cells: str = 'list') -> str:
        """
        The problem's JSON text; cells='runs' writes the compact form (cell_views + cell_runs)
        """
    def with_cell_weights(self, weights: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> Problem:
        """
        a copy with new cell weights (e.g. a semantic prior), validated
        """
    @property
    def cell_weights(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        cell weights as a read-only numpy view (no copy)
        """
    @property
    def extra_json(self) -> str:
        """
        The file's unknown top-level keys (meta, ...) as JSON object text
        """
    @property
    def keyplaces(self) -> list[tuple[str, str]]:
        """
        (id, kind) of each key-place
        """
    @property
    def meta(self) -> typing.Any:
        """
        The file's `meta` object (what the builder recorded), {} when absent
        """
    @property
    def name(self) -> str:
        ...
    @property
    def num_cells(self) -> int:
        ...
    @property
    def num_groups(self) -> int:
        """
        cells merged by identical views
        """
    @property
    def object_ids(self) -> list[str]:
        ...
    @property
    def single_keyplace(self) -> bool:
        ...
    @property
    def start(self) -> str:
        ...
    @property
    def total_weight(self) -> float:
        ...
    @property
    def travel_time(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        travel times as a new (K, K) array
        """
class Status:
    """
    What a plan is: proven optimal, bounded, feasible, or why there is none
    
    Members:
    
      optimal
    
      bounded
    
      feasible
    
      timeout
    
      infeasible
    
      out_of_memory
    
      cancelled
    """
    __members__: typing.ClassVar[dict[str, Status]]
    bounded: typing.ClassVar[Status]
    cancelled: typing.ClassVar[Status]
    feasible: typing.ClassVar[Status]
    infeasible: typing.ClassVar[Status]
    optimal: typing.ClassVar[Status]
    out_of_memory: typing.ClassVar[Status]
    timeout: typing.ClassVar[Status]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class StopReason:
    """
    Why a planner stopped before it finished (none: it finished)
    
    Members:
    
      none
    
      time
    
      expansions
    
      memory
    
      cancelled
    """
    __members__: typing.ClassVar[dict[str, StopReason]]
    cancelled: typing.ClassVar[StopReason]
    expansions: typing.ClassVar[StopReason]
    memory: typing.ClassVar[StopReason]
    none: typing.ClassVar[StopReason]
    time: typing.ClassVar[StopReason]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Improvement:
    """
    An improved solution of an anytime planner
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def bound(self) -> float:
        """
        proven: cost <= bound x the optimum of the searched space
        """
    @property
    def cost(self) -> float:
        ...
    @property
    def epsilon(self) -> float:
        """
        ARA*'s inflation when it was found
        """
    @property
    def expanded(self) -> int:
        ...
    @property
    def time_s(self) -> float:
        ...
class Step:
    """
    One step of a plan
    """
    __hash__: typing.ClassVar[None] = None  # type: ignore[assignment]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __str__(self) -> str:
        ...
    @property
    def action(self) -> str:
        """
        'move' or 'pick'
        """
    @property
    def duration(self) -> float:
        """
        seconds
        """
    @property
    def revealed(self) -> float:
        """
        weight revealed at the end of the step
        """
    @property
    def target(self) -> str:
        """
        key-place id for a move, object id for a pick
        """
class PlanStats:
    """
    What the search spent (no claim rests on these)
    """
    @property
    def counters(self) -> dict[str, float]:
        """
        planner-specific counts (components, containers, ...)
        """
    @property
    def expanded(self) -> int:
        ...
    @property
    def generated(self) -> int:
        ...
    @property
    def memory_bytes(self) -> int:
        ...
    @property
    def nodes(self) -> int:
        ...
    @property
    def planning_time_s(self) -> float:
        ...
class Plan:
    """
    A plan: its steps, cost, and what the planner proved
    """
    def __repr__(self) -> str:
        ...
    def step_pairs(self) -> list[tuple[str, str]]:
        """
        the steps as (action, id) pairs
        """
    def to_dict(self) -> dict[str, typing.Any]:
        """
        the dict form of the objsearch.plan/1 JSON
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 1) -> str:
        """
        objsearch.plan/1 text
        """
    @property
    def bound(self) -> float | None:
        """
        proven: cost <= bound x the optimum (1 when optimal), or None
        """
    @property
    def cost(self) -> float:
        ...
    @property
    def expected_time(self) -> float:
        """
        expected time to find the target (cost / total weight)
        """
    @property
    def fallback(self) -> str | None:
        """
        the planner this one handed the problem to, or None
        """
    @property
    def fallback_reason(self) -> str:
        ...
    @property
    def improvements(self) -> list[Improvement]:
        """
        anytime planners: every improved solution, in order
        """
    @property
    def lower_bound(self) -> float | None:
        """
        proven lower bound on the optimal cost, or None
        """
    @property
    def message(self) -> str:
        ...
    @property
    def planner(self) -> str:
        ...
    @property
    def space_bound(self) -> float | None:
        """
        Omega^2: the proven factor within the plans its hierarchy searches, or None
        """
    @property
    def stats(self) -> PlanStats:
        ...
    @property
    def status(self) -> Status:
        ...
    @property
    def steps(self) -> list[Step]:
        ...
    @property
    def stop_reason(self) -> StopReason:
        ...
class ParameterInfo:
    """
    A planner's setting
    """
    def to_dict(self) -> dict[str, typing.Any]:
        ...
    @property
    def choices(self) -> list[str]:
        ...
    @property
    def default(self) -> str:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def range(self) -> str:
        """
        the rule a value must meet, in words
        """
    @property
    def type(self) -> str:
        ...
class PlannerInfo:
    """
    A registered planner
    """
    def to_dict(self) -> dict[str, typing.Any]:
        ...
    @property
    def anytime(self) -> bool:
        ...
    @property
    def description(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def parameters(self) -> list[ParameterInfo]:
        ...
    @property
    def proves_optimality(self) -> bool:
        ...
    @property
    def single_keyplace_only(self) -> bool:
        ...
class RayScene:
    """
    Embree scene: one geometry per movable object plus the static world
    """
    def __init__(self, objects: list[tuple[typing.Annotated[numpy.typing.ArrayLike, numpy.float64], typing.Annotated[numpy.typing.ArrayLike, numpy.int32]]], static: tuple[typing.Annotated[numpy.typing.ArrayLike, numpy.float64], typing.Annotated[numpy.typing.ArrayLike, numpy.int32]] | None = None) -> None:
        ...
    def all_hits(self, origins: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], ends: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], method: str = 'coherent', threads: typing.SupportsInt | typing.SupportsIndex = 0) -> tuple[numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.bool]]:
        """
        Per segment origins[i] -> ends[i] (one origin or one per end): CSR (offsets, ids) of the distinct objects hit before the end, and whether static geometry is hit. 'coherent' ends a segment at a static hit (its ids are then empty); 'plain' is the one-ray-at-a-time baseline.
        """
    @property
    def num_objects(self) -> int:
        ...
class Scene:
    """
    A 3D scene (docs/scene-format.md)
    """
    def footprints(self) -> dict[str, list[tuple[str, numpy.typing.NDArray[numpy.float64], float, float]]]:
        """
        Top-down outlines for pictures: dict of lists of (id, (4, 2) corners, z_low, z_high) for 'statics', 'regions' (id: container), 'objects', 'floor'
        """
    def meshes(self) -> dict[str, list[tuple[str, numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.float64]]]]:
        """
        Triangle meshes for 3D viewers: dict of lists of (id, (n, 3) vertices in the part's frame, (m, 3) faces, 4x4 pose) for 'statics', 'regions' (id: container) and 'objects'
        """
    @property
    def container_ids(self) -> list[str]:
        ...
    @property
    def files(self) -> list[str]:
        """
        every file read to make it: the scene, its URDFs, meshes
        """
    @property
    def hidden_object_ids(self) -> list[str]:
        """
        the objects hidden at the start (docs/scene-format.md), in file order
        """
    @property
    def name(self) -> str:
        ...
    @property
    def num_containers(self) -> int:
        ...
    @property
    def num_objects(self) -> int:
        ...
    @property
    def object_ids(self) -> list[str]:
        ...
    @property
    def placement_surface_ids(self) -> list[str]:
        """
        the placement surfaces (docs/scene-format.md), in file order
        """
    @property
    def source(self) -> str:
        ...
    @property
    def start(self) -> list[float]:
        ...
class RobotModel:
    """
    A robot from URDF: links with collision geometry, a mobile base (x, y, yaw), an arm chain
    """
    @staticmethod
    def default_robot() -> RobotModel:
        """
        objsearch's mobile manipulator (built in)
        """
    @staticmethod
    def from_string(urdf: str, base_dir: str | os.PathLike[str] = '', base_link: str = '', tool_frame: str = '', camera_link: str = '', search_paths: collections.abc.Sequence[str | os.PathLike[str]] = [], load_meshes: bool = True) -> RobotModel:
        ...
    @staticmethod
    def load(path: str | os.PathLike[str], base_link: str = '', tool_frame: str = '', camera_link: str = '', search_paths: typing.Sequence[str | os.PathLike[str]] = tuple(), load_meshes: bool = True, srdf: str | os.PathLike[str] = '', group: str = '', rest_state: str = '', hull_vertices: int = 0) -> RobotModel:
        """
        load(path: str | os.PathLike[str], base_link: str = '', tool_frame: str = '', camera_link: str = '', search_paths: collections.abc.Sequence[str | os.PathLike[str]] = [], load_meshes: bool = True, srdf: str | os.PathLike[str] = '', group: str = '', rest_state: str = '', hull_vertices: typing.SupportsInt | typing.SupportsIndex = 0) -> objsearch._core.RobotModel
        
        Reads a URDF file (with an optional SRDF: its group's chain and end effector, a group_state as the rest, its disabled collision pairs) or a robot file (objsearch.robot/1, .yaml); package:// URIs resolve against search_paths, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH. hull_vertices > 0: each collision mesh collides as a convex polytope of at most that many vertices that contains it (docs/robot-format.md, "Bounded hulls")
        
        
        From Python, search_paths are followed by robot_data_paths() (example-robot-data's install prefix).
        """
    def arm_base_pose(self, base: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    def arm_fk(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        the tool frame in the arm base link frame (4x4)
        """
    def arm_jacobian(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (6, dof): linear then angular velocity of the tool, arm base frame
        """
    def displacement_bound(self, link: str, dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], extra_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
        ...
    def joint_types(self) -> dict[str, str]:
        ...
    def link_geometry(self, link: str) -> list[dict[str, typing.Any]]:
        """
        collision shapes of a link: kind, pose in the link frame, triangles, mesh_path, vertices (n, 3), faces (m, 3)
        """
    def link_poses(self, base: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> dict[str, numpy.typing.NDArray[numpy.float64]]:
        """
        {link name: 4x4 world pose} with the base at (x, y, yaw)
        """
    def link_radius(self, link: str) -> float:
        ...
    def solve_ik(self, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], seed_q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 1, restarts: typing.SupportsInt | typing.SupportsIndex = 30) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        """
        q reaching the 4x4 tool pose `target` (in the arm base frame), or None
        """
    def tool_pose(self, base: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        the tool frame in the world (4x4)
        """
    @property
    def approach_axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the grasp's approach in the tool frame
        """
    @property
    def arm_base_link(self) -> str | None:
        ...
    @property
    def arm_links(self) -> list[str]:
        """
        links that the arm joints move
        """
    @property
    def camera_link(self) -> str | None:
        ...
    @property
    def closing_axis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the fingers' closing direction in the tool frame
        """
    @property
    def disabled_collisions(self) -> list[tuple[str, str]]:
        """
        the SRDF's disabled pairs (link names, sorted by link index)
        """
    @property
    def dof(self) -> int:
        ...
    @property
    def files(self) -> list[str]:
        """
        every file read to make it: robot file, URDFs, SRDF, meshes
        """
    @property
    def gripper_opening(self) -> float:
        """
        m between the open fingers (0: not known)
        """
    @property
    def has_base_joint(self) -> bool:
        ...
    @property
    def has_srdf(self) -> bool:
        ...
    @property
    def head_pan_joint(self) -> str | None:
        ...
    @property
    def head_tilt_joint(self) -> str | None:
        ...
    @property
    def joint_names(self) -> list[str]:
        """
        the arm joints, in the order of q
        """
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def rest(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @rest.setter
    def rest(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def self_collision_rule(self) -> str:
        """
        which self pairs are checked: the SRDF's, or guessed
        """
    @property
    def speeds(self) -> dict[str, typing.Any]:
        """
        the robot file's speeds (given: it names them; they then replace the build's defaults): joint rad/s, prismatic m/s, base m/s, head rad/s, torso m/s
        """
    @property
    def tool_link(self) -> str | None:
        ...
    @property
    def torso_joint(self) -> str | None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class CellOptions:
    """
    Cells: where the target may be
    """
    def __init__(self) -> None:
        ...
    @property
    def support_clearance(self) -> float:
        ...
    @support_clearance.setter
    def support_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KeyplaceOptions:
    """
    Container key-places and viewpoints
    """
    def __init__(self) -> None:
        ...
    @property
    def candidates_per_voxel(self) -> int:
        ...
    @candidates_per_voxel.setter
    def candidates_per_voxel(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def container_coverage(self) -> float:
        ...
    @container_coverage.setter
    def container_coverage(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def container_min_gain(self) -> float:
        ...
    @container_min_gain.setter
    def container_min_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grid_step(self) -> float:
        ...
    @grid_step.setter
    def grid_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_per_container(self) -> int:
        ...
    @max_per_container.setter
    def max_per_container(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_rounds(self) -> int:
        ...
    @max_rounds.setter
    def max_rounds(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def open_coverage(self) -> float:
        ...
    @open_coverage.setter
    def open_coverage(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach(self) -> float:
        ...
    @reach.setter
    def reach(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_climb(self) -> int:
        ...
    @reach_climb.setter
    def reach_climb(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_tests(self) -> int:
        ...
    @reach_tests.setter
    def reach_tests(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def score_samples(self) -> int:
        ...
    @score_samples.setter
    def score_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class OcclusionOptions:
    """
    Occluder sets
    """
    container_cells_from_own_keyplaces: bool
    open_cells_unoccluded_only: bool
    def __init__(self) -> None:
        ...
    @property
    def trace_method(self) -> str:
        """
        'coherent' (packets, the default) or 'plain' (one ray at a time: the baseline); same results
        """
    @trace_method.setter
    def trace_method(self, arg1: str) -> None:
        ...
class PickOptions:
    """
    Pick motions of a robot arm
    """
    top_grasps: bool
    def __init__(self) -> None:
        ...
    @property
    def carry_lift(self) -> float:
        ...
    @carry_lift.setter
    def carry_lift(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def check_resolution(self) -> float:
        ...
    @check_resolution.setter
    def check_resolution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_depth(self) -> float:
        ...
    @edge_depth.setter
    def edge_depth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_grasp_max_height(self) -> float:
        ...
    @edge_grasp_max_height.setter
    def edge_grasp_max_height(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_pitches(self) -> list[float]:
        ...
    @edge_pitches.setter
    def edge_pitches(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def finger_clearance(self) -> float:
        ...
    @finger_clearance.setter
    def finger_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_and_place_time(self) -> float:
        ...
    @grasp_and_place_time.setter
    def grasp_and_place_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_top_margin(self) -> float:
        ...
    @grasp_top_margin.setter
    def grasp_top_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_yaw_spread(self) -> float:
        ...
    @grasp_yaw_spread.setter
    def grasp_yaw_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grasp_yaws(self) -> int:
        ...
    @grasp_yaws.setter
    def grasp_yaws(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def joint_speed(self) -> float:
        ...
    @joint_speed.setter
    def joint_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_grasps(self) -> int:
        ...
    @max_grasps.setter
    def max_grasps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def plan_iterations(self) -> int:
        ...
    @plan_iterations.setter
    def plan_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def plan_safety_time(self) -> float:
        ...
    @plan_safety_time.setter
    def plan_safety_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pregrasp_distance(self) -> float:
        ...
    @pregrasp_distance.setter
    def pregrasp_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def prismatic_speed(self) -> float:
        ...
    @prismatic_speed.setter
    def prismatic_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def retry_grasps(self) -> int:
        ...
    @retry_grasps.setter
    def retry_grasps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def support_clearance(self) -> float:
        ...
    @support_clearance.setter
    def support_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SweptOptions:
    """
    Swept-volume accessibility
    """
    def __init__(self) -> None:
        ...
    @property
    def distance_slack(self) -> float:
        ...
    @distance_slack.setter
    def distance_slack(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        ...
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class BaseOptions:
    """
    Base motions between key-places
    """
    def __init__(self) -> None:
        ...
    @property
    def check_resolution(self) -> float:
        ...
    @check_resolution.setter
    def check_resolution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def plan_iterations(self) -> int:
        ...
    @plan_iterations.setter
    def plan_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def plan_safety_time(self) -> float:
        ...
    @plan_safety_time.setter
    def plan_safety_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        ...
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SimpleManipulatorOptions:
    """
    Dogar Sec. 6's straight gripper
    """
    def __init__(self) -> None:
        ...
    @property
    def grasp_time(self) -> float:
        ...
    @grasp_time.setter
    def grasp_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gripper_margin(self) -> float:
        ...
    @gripper_margin.setter
    def gripper_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gripper_speed(self) -> float:
        ...
    @gripper_speed.setter
    def gripper_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlacementOptions:
    """
    Where each picked object is put down (Dogar Sec. 7; docs/execution.md)
    """
    def __init__(self) -> None:
        ...
    @property
    def clearance(self) -> float:
        """
        m between placed objects, and above the surface
        """
    @clearance.setter
    def clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def grid_step(self) -> float:
        """
        m between candidate positions on a surface
        """
    @grid_step.setter
    def grid_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def place_time(self) -> float:
        """
        s to set the object down
        """
    @place_time.setter
    def place_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        m/s carrying to the surface and back
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def strategy(self) -> str:
        """
        'surfaces' (fixed poses on the scene's placement_surfaces) or 'explored' (put back where it was, after looking: scenes without accessibility relations or joint occlusions)
        """
    @strategy.setter
    def strategy(self, arg1: str) -> None:
        ...
class BuildOptions:
    """
    What to build from a scene: each stage's parameters
    """
    base: BaseOptions
    cells: CellOptions
    keyplaces: KeyplaceOptions
    occlusion: OcclusionOptions
    picks: PickOptions
    placement: PlacementOptions
    simple: SimpleManipulatorOptions
    swept: SweptOptions
    def __init__(self) -> None:
        ...
class BuildReport:
    """
    What a build made and what it left out, and its seconds per stage
    """
    @staticmethod
    def from_dict(data: dict[str, typing.Any]) -> BuildReport:
        ...
    def base_path(self, a: typing.SupportsInt | typing.SupportsIndex, b: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        (m, 2): the polyline the base drives from key-place a to b (problem indices); its length is the drive's
        """
    def loss_summary(self) -> str:
        """
        one line: the share lost and the objects that cannot be picked
        """
    def loss_warning(self, threshold: typing.SupportsFloat | typing.SupportsIndex = 0.25) -> str:
        """
        '' unless share_lost > threshold or no object can be picked; else a line naming the main reason
        """
    def to_dict(self) -> dict[str, typing.Any]:
        """
        the dict form the build cache stores (from_dict reads it)
        """
    @property
    def base_closures(self) -> int:
        ...
    @property
    def cell_centres(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (n, 3): each problem cell's centre, in problem order
        """
    @property
    def cell_occluded(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (n,): is the cell behind objects in every view
        """
    @property
    def cells(self) -> int:
        ...
    @property
    def cells_dropped_colliding(self) -> int:
        ...
    @property
    def cells_seen_at_start(self) -> int:
        ...
    @property
    def cells_unreachable(self) -> int:
        ...
    @property
    def cells_unseen(self) -> int:
        ...
    @property
    def container_keyplaces(self) -> int:
        ...
    @property
    def containers(self) -> list[dict[str, typing.Any]]:
        """
        per container (then the open space): weight total, unseen, behind objects that cannot be picked
        """
    @property
    def grasps(self) -> int:
        ...
    @property
    def keyplace_positions(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (K, 2): where the base stands at each key-place, in problem order
        """
    @property
    def objects(self) -> int:
        ...
    @property
    def objects_replanned(self) -> int:
        ...
    @property
    def objects_unpickable(self) -> list[str]:
        ...
    @property
    def open_uncovered(self) -> float:
        ...
    @property
    def pick_motions(self) -> list[dict[str, typing.Any]]:
        """
        with a robot, per problem object and grasp: {object, grasp, base (x, y, yaw), approach (m, dof) and retreat joint waypoints, object_in_tool 4x4, time}
        """
    @property
    def placements(self) -> list[dict[str, typing.Any]]:
        """
        per placed problem object: {object, surface ('' : put back where it was), pose 4x4, seconds per grasp (inside the grasp's time)}; [] when no placement is modelled
        """
    @property
    def scan_seconds(self) -> list[float]:
        """
        seconds each key-place's scan takes (in its travel times)
        """
    @property
    def seconds(self) -> dict[str, float]:
        """
        seconds per stage (trace is inside views, swept inside picks)
        """
    @property
    def segments(self) -> int:
        ...
    @property
    def share_lost(self) -> float:
        """
        share of the prior's weight no plan can find (unseen or behind unpickable objects)
        """
    @property
    def unpickable_reasons(self) -> list[str]:
        """
        why, for each of objects_unpickable
        """
    @property
    def viewpoint_samples(self) -> int:
        ...
    @property
    def viewpoints(self) -> int:
        ...
    @property
    def weight_seen_at_start(self) -> float:
        ...
    @property
    def weight_total(self) -> float:
        ...
    @property
    def weight_unreachable(self) -> float:
        ...
    @property
    def weight_unseen(self) -> float:
        ...
class ProblemBuilder:
    """
    A scene's build kept stage by stage (C++ ProblemBuilder), for the objects a robot finds: set_revealed, then problem() rebuilds only what reads the objects (docs/execution.md, "Hidden objects")
    """
    def __init__(self, scene: Scene, *, options: BuildOptions | None = None, robot: str | os.PathLike[str] | RobotModel = 'scene', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, search_paths: collections.abc.Sequence[str | os.PathLike[str]] = []) -> None:
        """
        The builder of `scene` (nothing is built until problem()); options, robot, seed and threads as build_problem's, so its first problem() is build_problem's
        """
    def problem(self) -> tuple[Problem, BuildReport]:
        """
        (Problem, BuildReport) of the scene as now known; after set_revealed, the stages that read the objects are run again (with a robot, only the new objects' pick motions and the sweeps against what is new)
        """
    def set_corrections(self, corrections: typing.Any) -> None:
        """
        Known objects found elsewhere or not there, replacing those given before: a list of {'id': ..., 'pose': {'xyz': [x, y, z], 'quat': [w, x, y, z]}, 'container': ...} (container optional) or {'id': ..., 'missing': True} (dicts, or their YAML/JSON text); problem() then rebuilds what reads the objects
        """
    def set_revealed(self, objects: typing.Any) -> None:
        """
        The objects found beyond the known ones, replacing those given before: a list of the scene format's object entries (dicts, or their YAML/JSON text), e.g. {'id': 'can', 'shape': {'box': [0.04, 0.04, 0.08]}, 'pose': {'xyz': [x, y, z]}, 'container': 'shelf'}. Each must fit in the target (Dogar Sec. 9) and stand over a static part; problem() then rebuilds
        """
    @property
    def corrected_ids(self) -> list[str]:
        """
        the objects set_corrections gave, in its order
        """
    @property
    def hidden_ids(self) -> list[str]:
        """
        the scene's hidden objects (set aside until revealed), in file order
        """
    @property
    def revealed_ids(self) -> list[str]:
        """
        the objects set_revealed gave, in its order
        """
    @property
    def stages_run(self) -> list[str]:
        """
        the stages computed so far, in order
        """
class Action:
    """
    What the robot is to do next (SearchSession.next_step): a move, a pick, or done
    """
    def __repr__(self) -> str:
        ...
    @property
    def approach(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (m, dof): pick with a robot: the arm's joint waypoints from rest to the grasp
        """
    @property
    def base_path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (m, 2): move: the (x, y) polyline the base drives from here; (0, 2) without motions
        """
    @property
    def base_pose(self) -> list[float]:
        """
        pick with motions: the base pose (x, y, yaw) at the object's key-place; else []
        """
    @property
    def done_reason(self) -> str:
        """
        'found' or 'exhausted' (every cell seen, no target) when done; else ''
        """
    @property
    def duration(self) -> float:
        """
        seconds in the problem: the travel time, or the shortest grasp free now
        """
    @property
    def grasp(self) -> int:
        """
        pick: the grasp the duration is for (index into the object's grasps)
        """
    @property
    def has_motion(self) -> bool:
        """
        the session was given the build's motions for this step
        """
    @property
    def has_placement(self) -> bool:
        """
        pick: the session was given the build's placement of this object
        """
    @property
    def kind(self) -> str:
        """
        'move' (drive to a key-place and look), 'pick' (take an object away) or 'done'
        """
    @property
    def object_in_tool(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        4x4: pick with a robot: the carried object in the tool frame (identity otherwise)
        """
    @property
    def placement_bound(self) -> float:
        """
        pick with a chosen place: the planned place's seconds (the problem's, a bound)
        """
    @property
    def placement_chosen(self) -> bool:
        """
        pick: the place was chosen now, in explored space (use_explored_placement); duration is the problem's less placement_bound - placement_time
        """
    @property
    def placement_pose(self) -> list[float]:
        """
        pick with a placement: where to put the object down, [x, y, z, qw, qx, qy, qz]; else []
        """
    @property
    def placement_surface(self) -> str:
        """
        pick with a placement: the placement surface's id; '' when in its container (put back, or explored space)
        """
    @property
    def placement_time(self) -> float:
        """
        pick with a placement: the seconds of duration that carry, set down and come back
        """
    @property
    def retreat(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (m, dof): pick with a robot: the joint waypoints from the grasp back to rest, carrying
        """
    @property
    def step(self) -> int:
        """
        how many steps were done before this one
        """
    @property
    def target(self) -> str:
        """
        the key-place id (move) or the object id (pick); '' when done
        """
    @property
    def target_index(self) -> int:
        """
        the key-place or object index in the problem; -1 when done
        """
class SearchSession:
    """
    A search executed step by step (docs/execution.md); objsearch.Search builds one
    """
    @staticmethod
    def from_json(problem: Problem, text: str, report: BuildReport | None = None) -> SearchSession:
        """
        A session from to_json text, for the same problem
        """
    @staticmethod
    def load(problem: Problem, path: str | os.PathLike[str], report: BuildReport | None = None) -> SearchSession:
        """
        A session saved with save, for the same problem
        """
    @staticmethod
    def saved_corrected_objects(path: str | os.PathLike[str]) -> str:
        """
        The corrected_objects of a saved session file ('': none), to rebuild its problem before load
        """
    @staticmethod
    def saved_revealed_objects(path: str | os.PathLike[str]) -> str:
        """
        The revealed_objects of a saved session file ('': none), to rebuild its problem before load
        """
    def __init__(self, problem: Problem, *, planner: str = '', settings: dict[str, typing.Any] = {}, time_limit: float | None = None, max_expansions: typing.SupportsInt | typing.SupportsIndex = -1, seed: typing.SupportsInt | typing.SupportsIndex = 1, replan: bool = True, report: BuildReport | None = None, initial_plan: Plan | None = None) -> None:
        """
        Plans `problem` ('' planner: the default); `report`: the BuildReport of the build that made it (motions with every action); `initial_plan`: start from this plan of `problem` instead
        """
    def next_step(self) -> Action:
        """
        The next action (planning again first when an observation asked for it); twice without observe: the same
        """
    def observe(self, *, target_found: bool = False, pick_failed: bool = False, duration: typing.SupportsFloat | typing.SupportsIndex | None = None, placed_pose: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] | None = None) -> None:
        """
        What happened in the step next_step returned; placed_pose: where a pick's object was really put down ([x, y, z, qw, qx, qy, qz]; None: the action's placement_pose)
        """
    def residual_problem(self) -> Problem:
        """
        The problem left: objects not removed, cells not seen, starting where the robot stands
        """
    def save(self, path: str | os.PathLike[str]) -> None:
        """
        Writes the state atomically (a temporary file, then a rename)
        """
    def to_json(self, indent: typing.SupportsInt | typing.SupportsIndex = 1) -> str:
        """
        The state as objsearch.session/1 JSON
        """
    def update_problem(self, updated: Problem, report: BuildReport | None = None) -> None:
        """
        The world as now known (an object revealed: the problem rebuilt with it): the state carries over by id, the cells seen are replayed, and next_step plans again
        """
    def update_problem_moved(self, updated: Problem, cell_of_old: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], report: BuildReport | None = None) -> None:
        """
        As update_problem, for objects that may have moved at any moment of the search: cell_of_old[c] is the session's cell that cell c of `updated` is (-1: none); a cell keeps its state when its views are the same in both, else it is seen only if in view now
        """
    def use_explored_placement(self, builder: ProblemBuilder) -> None:
        """
        Each pick's place chosen when handed out, in explored space (placement strategy 'explored' with placement surfaces; docs/execution.md): `builder` is the ProblemBuilder whose problem the session plans (rebuilt with it on a reveal or correction). Not saved: call again after load
        """
    @property
    def corrected_objects(self) -> str:
        """
        The known objects corrected so far (moved, missing) as a JSON list of correction entries, as given to the builder ('': none); saved and loaded with the state, not read by the session
        """
    @corrected_objects.setter
    def corrected_objects(self, arg1: str) -> None:
        ...
    @property
    def elapsed(self) -> float:
        """
        seconds of the steps done
        """
    @property
    def finished(self) -> bool:
        ...
    @property
    def found(self) -> bool:
        ...
    @property
    def history(self) -> list[dict[str, typing.Any]]:
        """
        the steps done: {action, target, duration, pick_failed, target_found, cells_seen}, and placed_pose ([x, y, z, qw, qx, qy, qz]) for a pick whose object was put down
        """
    @property
    def keyplace(self) -> str:
        """
        the key-place the robot stands at
        """
    @property
    def plan_expected_time(self) -> float:
        """
        the current plan's expected time, from the state it was made in
        """
    @property
    def plan_position(self) -> int:
        """
        how many of plan_steps are done
        """
    @property
    def plan_steps(self) -> list[tuple[str, str]]:
        """
        the plan being executed, as (action, id) pairs
        """
    @property
    def planner(self) -> str:
        ...
    @property
    def planning_time_s(self) -> float:
        """
        seconds of every planning call
        """
    @property
    def problem(self) -> Problem:
        """
        the problem searched
        """
    @property
    def problem_updates(self) -> int:
        """
        update_problem calls so far
        """
    @property
    def remaining_share(self) -> float:
        """
        the prior's weight not seen yet, over its total
        """
    @property
    def removed(self) -> list[str]:
        """
        the ids of the objects removed, in problem order
        """
    @property
    def replan_pending(self) -> bool:
        """
        will next_step plan again first
        """
    @property
    def replans(self) -> int:
        """
        plans made after the first
        """
    @property
    def revealed_objects(self) -> str:
        """
        The objects revealed so far as a JSON list of the scene format's object entries, as given to the builder ('': none); saved and loaded with the state, not read by the session
        """
    @revealed_objects.setter
    def revealed_objects(self, arg1: str) -> None:
        ...
    @property
    def seen(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        (n,): per cell, has it been seen (the target is not there)
        """
class HiddenWorld:
    """
    A scene with hidden objects, or a map the world differs from, as the simulator sees it (docs/execution.md): the robot's problems per revealed set and reports, the truth, perfect perception
    """
    def __init__(self, scene: Scene, *, robot: str | os.PathLike[str] = 'scene', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, world: str = '', world_source: str = 'world') -> None:
        """
        Builds the truth (every object, the known ones where `world` puts them: a YAML or JSON list of corrections, {id, pose, container?} or {id, missing: true}, read as from `world_source`) and where each hidden or moved object, and each mapped place the world empties, is seen from
        """
    def known(self, revealed: collections.abc.Sequence[bool]) -> Problem:
        """
        The robot's problem with the hidden objects flagged revealed
        """
    def revealed_at_start(self) -> list[bool]:
        """
        Per hidden object: in plain view from where the robot starts (revealed before the first plan)
        """
    def start_corrections(self) -> list[dict[str, typing.Any]]:
        """
        The map's corrections the camera makes where the robot starts, {id, missing} (moved: missing False), in the world's order; start_problem() has them
        """
    def start_problem(self) -> Problem:
        """
        The robot's problem at the start (the hidden objects in view there revealed)
        """
    def visible(self, id: str, keyplace: str, removed: collections.abc.Sequence[str]) -> bool:
        """
        Is hidden object `id` entirely in view from `keyplace` with the objects `removed` (ids) gone?
        """
    @property
    def build_seconds(self) -> float:
        """
        their seconds
        """
    @property
    def build_stages(self) -> list[list[str]]:
        """
        the stages each build ran
        """
    @property
    def builds(self) -> int:
        """
        problems built so far (one per revealed set)
        """
    @property
    def hidden_ids(self) -> list[str]:
        """
        the hidden objects, in the scene's order
        """
    @property
    def truth(self) -> Problem:
        """
        the problem with every object: where the target may be
        """
    @property
    def world_ids(self) -> list[str]:
        """
        the objects the world has elsewhere than the map, or not at all, as given
        """
def apply_corrections(session: SearchSession, builder: ProblemBuilder, entries: str, *, moved_during_search: bool = False) -> None:
    """
    Known objects found elsewhere or missing (a JSON list of {id, pose, container?} / {id, missing: true}), after observe(): merged by id into the session's corrections, the builder rebuilt with them and its problem handed to update_problem (C++ session::apply_corrections); moved_during_search: they may have moved at any moment, so a cell whose views they change counts as seen only if in view now
    """
def build_problem(scene: Scene, *, options: BuildOptions | None = None, robot: str | os.PathLike[str] | RobotModel = 'scene', seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress: collections.abc.Callable[[str, int, int], None] | None = None, search_paths: collections.abc.Sequence[str | os.PathLike[str]] = [], method: str = 'coherent') -> tuple[Problem, BuildReport]:
    """
    Scene -> (Problem, BuildReport): cells, key-places, occluder sets, pick and base motions. robot: 'scene', 'default', 'simple', a URDF file or a RobotModel; progress(stage, done, total)
    """
@typing.overload
def evaluate(problem: Problem, plan: Plan) -> dict[str, typing.Any]:
    ...
@typing.overload
def evaluate(problem: Problem, steps: collections.abc.Sequence[tuple[str, str]]) -> dict[str, typing.Any]:
    """
    Cost, expected time, per-step durations and per-cell reveal times (numpy) of a Plan or of (action, id) steps; illegal or incomplete plans raise Error
    """
def load_plan(problem: Problem, path: str | os.PathLike[str]) -> Plan:
    """
    An objsearch.plan/1 file, its steps resolved against the problem
    """
def load_problem(path: str | os.PathLike[str], *, time_limit: float | None = None) -> Problem:
    """
    Read and validate a problem file; Ctrl-C stops it (KeyboardInterrupt), and so does time_limit (seconds: objsearch.Stopped)
    """
def load_scene(path: str | os.PathLike[str], search_paths: collections.abc.Sequence[str | os.PathLike[str]] = []) -> Scene:
    """
    Read and check an objsearch.scene/1 YAML file; search_paths resolve package:// URIs
    """
def plan(problem: Problem, planner: str, *, settings: dict[str, typing.Any] = {}, time_limit: float | None = None, max_expansions: typing.SupportsInt | typing.SupportsIndex = -1, memory_limit_mb: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 0, on_improvement: collections.abc.Callable[[Improvement], None] | None = None) -> Plan:
    """
    Plan with the named planner; the GIL is released and Ctrl-C stops it (KeyboardInterrupt)
    """
def planners() -> list[PlannerInfo]:
    """
    Every planner, in a fixed order
    """
def read_srdf(path: str | os.PathLike[str]) -> dict[str, typing.Any]:
    """
    What objsearch reads from an SRDF: groups, group_states, end_effectors, virtual_joints, disabled_collisions (link1, link2, reason), in file order
    """
def robot_named(name: str, scene: Scene, search_paths: collections.abc.Sequence[str | os.PathLike[str]] = []) -> RobotModel | None:
    """
    The robot build_problem uses for `name` (scene, default, simple, a robot file or URDF); None: Dogar's simple manipulator
    """
def save_problem(problem: Problem, path: str | os.PathLike[str], *, cells: str = 'runs') -> None:
    """
    Write a problem file atomically (never half-written): cells='runs', the compact form, or 'list'; a name ending in .gz is written gzip-compressed
    """
def save_scene(scene: Scene, path: str | os.PathLike[str]) -> None:
    """
    Write a scene as objsearch.scene/1 YAML, atomically; load_scene reads it back
    """
def simulate_hidden_searches(world: HiddenWorld, plan: Plan, target_cells: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], *, planner: str = '', settings: dict[str, typing.Any] = {}, time_limit: float | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 1, replan: bool = True, pick_failure: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> dict[str, typing.Any]:
    """
    One simulated search per target cell (of world.truth), each a session from `plan` (of world.start_problem()) with perfect perception from the scene: the simulate_searches arrays, first_plan, and per run the reveals and corrections {step, objects, moved, missing, plan_before, plan_after, rebuild_s, planning_s}
    """
def simulate_searches(plan: Plan, target_cells: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], *, planner: str = '', settings: dict[str, typing.Any] = {}, time_limit: float | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 1, replan: bool = True, pick_failure: typing.SupportsFloat | typing.SupportsIndex = 0.0, explored: ProblemBuilder | None = None) -> dict[str, typing.Any]:
    """
    One simulated search per target cell, each a session from `plan` with perfect perception from the problem's views: arrays time_to_find, found, steps, replans, pick_failures, planning_time_s, and expected_time, the plan's with the places chosen (objsearch.simulate draws the cells and sums up). `explored`: the ProblemBuilder that made the plan's problem (strategy 'explored' with placement surfaces): each pick's place is chosen in explored space, with its time
    """
__version__: str = '0.1.0'
