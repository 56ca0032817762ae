"""The package's version, the ``[project] version`` of pyproject.toml (``tests/test_version.py``
checks that the two agree). Here, not in ``firescape/__init__.py``, so that a module that records the
version (a trace's ``firescape_version``) does not import the root package."""

__version__ = "0.2.0"
