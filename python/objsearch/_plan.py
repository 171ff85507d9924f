"""The plan a planner returns, as plain Python data."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Dict, List, Tuple


@dataclass(frozen=True)
class Step:
    action: str      #: "move" or "pick"
    target: str      #: key-place id for a move, object id for a pick
    duration: float  #: seconds
    revealed: float  #: weight revealed at the end of the step

    def __str__(self) -> str:
        return f"{self.action} {self.target}"


@dataclass(frozen=True)
class Plan:
    planner: str
    status: str  #: optimal, bounded, feasible, timeout, infeasible, out_of_memory, cancelled
    steps: List[Step]
    cost: float
    expected_time: float
    stats: Dict[str, Any] = field(default_factory=dict)
    message: str = ""
    #: anytime planners: every improved solution (time_s, cost, bound, epsilon, expanded)
    improvements: List[Dict[str, Any]] = field(default_factory=list)
    _json: str = field(default="", repr=False)

    @classmethod
    def _from_core(cls, raw: Dict[str, Any]) -> "Plan":
        steps = [Step(s["action"], s.get("keyplace", s.get("object")), s["duration"], s["revealed"])
                 for s in raw["steps"]]
        return cls(raw["planner"], raw["status"], steps, raw["cost"], raw["expected_time"],
                   dict(raw["stats"]), raw["message"], list(raw["improvements"]), raw["json"])

    def step_pairs(self) -> List[Tuple[str, str]]:
        return [(s.action, s.target) for s in self.steps]

    def to_json(self) -> str:
        """objsearch.plan/1 text."""
        return self._json

    def to_dict(self) -> Dict[str, Any]:
        return json.loads(self._json)
