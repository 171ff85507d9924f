"""The `start_bound` counter (h at the start of flat-astar's and the
Omega^2 searches, which bench/omega2_gap.py compares with optima) is what
an admissible bound must be: positive and never above the optimal cost
(`exact`'s), on seeded problems with several containers and viewpoints."""
import pytest

import objsearch


@pytest.mark.parametrize("seed", range(12))
def test_start_bound_is_a_lower_bound_on_the_optimum(seed):
    p = objsearch.generators.multi_container(seed, num_containers=2 + seed % 2, num_objects=5 + seed % 3,
                                             num_viewpoints=1 + seed % 3)
    best = objsearch.plan(p, "exact")
    assert best.status == "optimal"
    for planner in ("flat-astar", "omega2-astar", "omega2-arastar"):
        plan = objsearch.plan(p, planner)
        h = plan.stats.counters["start_bound"]
        assert 0 < h <= best.cost * (1 + 1e-9), (planner, h, best.cost)
