"""The ``tankarena`` command line."""
