"""Generates reference/cli.md, the reference of the ``flexmbd`` command, at build time from the command itself
(``flexmbd.cli.app`` through ``typer.main.get_command``): each subcommand's usage, help, arguments and options."""

import inspect

import mkdocs_gen_files
import typer
import typer.main
from flexmbd import cli
from typer.core import TyperArgument

command = typer.main.get_command(cli.app)
root = typer.Context(command, info_name="flexmbd")
lines = ["# Command line", "", command.help or "", "", inspect.cleandoc(cli.__doc__ or ""), ""]
for name, sub in command.commands.items():
    context = typer.Context(sub, info_name=name, parent=root)
    usage = " ".join(["flexmbd", name, *sub.collect_usage_pieces(context)])
    lines += [f"## `flexmbd {name}`", "", "```", usage, "```", "", inspect.cleandoc(sub.help or ""), ""]
    for title, arguments in (("Arguments", True), ("Options", False)):
        rows = [p.get_help_record(context) for p in sub.params if isinstance(p, TyperArgument) == arguments]
        if rows:
            lines += [f"**{title}**", "", "| | |", "|---|---|"]
            lines += [f"| `{record[0]}` | {record[1].replace('|', '&#124;')} |" for record in rows if record]
            lines.append("")

with mkdocs_gen_files.open("reference/cli.md", "w") as page:
    page.write("\n".join(lines))
