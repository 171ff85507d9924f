"""
seeded problem generators
"""
from __future__ import annotations
import collections.abc
import objsearch._core
import typing
__all__: list[str] = ['cabinet_scene', 'fridge_scene', 'home_scene', 'multi_container', 'omega2_domain', 'omega2_domains', 'random_structured', 'shelf_scene', 'side_by_side', 'tabletop', 'tabletop_scene']
def cabinet_scene() -> objsearch._core.Scene:
    """
    Dogar et al. Sec. 6.2's cabinet with a framed door opening: 2 levels, 7 objects, one key-place
    """
def fridge_scene() -> objsearch._core.Scene:
    """
    Dogar et al. Sec. 6.2's fridge: 3 shelves under a freezer, 9 objects, one key-place
    """
def home_scene(domain: str, seed: typing.SupportsInt | typing.SupportsIndex = 1) -> objsearch._core.Scene:
    """
    A 3D home shaped like one of Cho et al.'s domains (omega2_domains()): fixed furniture, objects drawn from seed
    """
def multi_container(seed: typing.SupportsInt | typing.SupportsIndex, num_containers: typing.SupportsInt | typing.SupportsIndex = 2, num_objects: typing.SupportsInt | typing.SupportsIndex = 6, num_viewpoints: typing.SupportsInt | typing.SupportsIndex = 2, container_weights: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], tabletop_containers: bool = False, cross_container_blocking: bool = False, occluded_viewpoint_views: bool = False, shared_container_cells: bool = False) -> objsearch._core.Problem:
    """
    A seeded problem with several containers (a key-place each, objects spread over them) and viewpoints seeing open volume; container_weights is the prior per container (default 1). The last four flags break Omega^2's assumptions on purpose, for the general planners' tests
    """
def omega2_domain(domain: str, seed: typing.SupportsInt | typing.SupportsIndex) -> objsearch._core.Problem:
    """
    A problem shaped like one of Cho et al.'s four domains
    """
def omega2_domains() -> list[str]:
    """
    The names omega2_domain knows: Cho et al. Sec. V-A's pomaria2, merom0, benevolence2, merom1
    """
def random_structured(seed: typing.SupportsInt | typing.SupportsIndex, num_objects: typing.SupportsInt | typing.SupportsIndex, connected: bool = False, p_block: typing.SupportsFloat | typing.SupportsIndex = 0.15, joint_cells: typing.SupportsFloat | typing.SupportsIndex = 1.0, p_multiview: typing.SupportsFloat | typing.SupportsIndex = 0.1, p_grasps: typing.SupportsFloat | typing.SupportsIndex = 0.1, min_time: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_time: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> objsearch._core.Problem:
    """
    A seeded single-key-place problem with structure: cells hidden by one object, joint occlusions (joint_cells per object on average), cells with a second view (p_multiview), blocking chains (p_block per earlier object; connected links every object to an earlier one), alternative grasps (p_grasps), pick times uniform in [min_time, max_time)
    """
def shelf_scene() -> objsearch._core.Scene:
    """
    Dogar et al. Sec. 6.2's open bookshelf: 3 levels, 8 hand-placed objects, one key-place
    """
def side_by_side(parts: collections.abc.Sequence[objsearch._core.Problem], name: str) -> objsearch._core.Problem:
    """
    One single-key-place problem holding the given ones side by side (objects renamed 's<i>_...')
    """
def tabletop(seed: typing.SupportsInt | typing.SupportsIndex, num_objects: typing.SupportsInt | typing.SupportsIndex) -> objsearch._core.Problem:
    """
    Dogar et al. Sec. 6's 2D tabletop as a problem: a 1.4 x 0.8 m table, half bottles and half boxes placed without overlap, a straight-in gripper; exact 2D occlusion and sweeping (redrawn when no plan can finish)
    """
def tabletop_scene(seed: typing.SupportsInt | typing.SupportsIndex, num_objects: typing.SupportsInt | typing.SupportsIndex = 6) -> objsearch._core.Scene:
    """
    Dogar et al. Sec. 6's tabletop as a 3D scene (objects placed without overlap; redrawn when they cannot be)
    """
