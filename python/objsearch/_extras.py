"""How to install each optional extra of pyproject.toml, for the one-line
errors that name a missing one (the command line, bench, the viewer)."""
from typing import Dict

EXTRAS: Dict[str, str] = {name: f"pip install 'objsearch[{name}]'" for name in ("picture", "ray", "view")}
