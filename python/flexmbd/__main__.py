"""``python -m flexmbd`` is the ``flexmbd`` command."""

from flexmbd.cli import entry

entry()
