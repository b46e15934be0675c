"""What every command module of the ``rgraph`` command line shares: the root's ``--allow-path`` folders and the
``--set`` and ``--size`` options.

Its own module so that :mod:`rgraph.cli` (the group and the everyday commands) and :mod:`rgraph.cli.measure`
(the measuring ones) both import it and neither imports the other's names: the group takes the measuring
commands in with ``add_command``, no module reaches back into the package that imports it."""

from __future__ import annotations

import click

__all__ = ["allowed_paths", "set_option", "size_option"]


def allowed_paths() -> list[str]:
    """The --allow-path folders given before the command."""
    obj = click.get_current_context().find_root().obj or {}
    return list(obj.get("allow_paths", []))


set_option = click.option("--set", "overrides", multiple=True, metavar="NAME=VALUE", help="override a pipeline param")
size_option = click.option("--size", default="1280x720", show_default=True, help="output size WxH")
