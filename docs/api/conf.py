"""Sphinx configuration of the Python API reference (docs/api/).

Build it with the package importable (installed, or PYTHONPATH=python with the
compiled _core beside it), from the repository's root:

    sphinx-build -W -b html docs/api build/python-api

tests/python/test_docs_api.py builds it so into a temporary folder; -W makes
a docstring Sphinx cannot read fail the build.
"""
import sys

import objsearch

# objsearch.generators is a submodule of the compiled extension; pybind11 does
# not enter it in sys.modules, where automodule looks for it.
sys.modules.setdefault("objsearch.generators", objsearch.generators)

project = "objsearch"
author = "the objsearch authors"
copyright = "the objsearch authors, BSD 3-Clause"
version = release = objsearch.__version__

extensions = ["sphinx.ext.autodoc"]
# The reference is these .rst pages only; the Markdown pages of docs/ are read
# on their own (README, tutorial, formats).
source_suffix = {".rst": "restructuredtext"}
exclude_patterns = ["_build"]
# Signatures as written in the docstrings (pybind11 puts them on the first line).
autodoc_docstring_signature = True
autodoc_default_options = {"members": True, "undoc-members": True, "member-order": "bysource"}
autodoc_typehints = "signature"
html_theme = "alabaster"
html_static_path = []
