"""The docs' generated pages: the command-line reference, the HTTP API and the import contracts.

They are made from the code at every build (``mkdocs build`` loads this file as a hook,
see ``mkdocs.yml``), not written by hand, so a new command, option or route cannot be
missing from the docs: the command-line reference from the typer app in ``app/cli/``,
the HTTP API from the console's OpenAPI document (the FastAPI app built without a
server, robots or recording behind it: building it only lays out its routes), the
architecture's contracts from ``.importlinter``. The built site also carries the
results' pictures, which live in ``results/`` beside the tables they belong to.

``python docs/reference.py cli|api|contracts`` prints a generated part.
"""

from __future__ import annotations

import configparser
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:  # the checkout's app, also where mkdocs runs from elsewhere
    sys.path.insert(0, str(REPO))
MARKERS = {
    "<!-- generated: cli -->": "cli",
    "<!-- generated: api -->": "api",
    "<!-- generated: contracts -->": "contracts",
}
"""A docs page's line that the hook replaces with a generated part."""


def _cell(text: object) -> str:
    """Text fit for one cell of a Markdown table: one line, its pipes escaped, and its
    angle brackets (``<db>.log``) shown rather than read as HTML."""
    return " ".join(str(text).split()).replace("|", "\\|").replace("<", "&lt;")


def _code(text: str) -> str:
    """Text shown as code in a table cell (a code span keeps its pipes and brackets)."""
    return f"`{text}`" if text else ""


# -- the command line -------------------------------------------------------------------


def cli_commands() -> list[tuple[list[str], object]]:
    """Every command of ``askhelp`` as (its words after ``askhelp``, the click command),
    groups before their commands, in the order ``askhelp --help`` lists them."""
    import typer

    from app.cli import app

    root = typer.main.get_command(app)
    found: list[tuple[list[str], object]] = []

    def walk(path: list[str], cmd) -> None:
        found.append((path, cmd))
        if _is_group(cmd):
            ctx = typer.Context(cmd, info_name=path[-1] if path else "askhelp")
            for name in cmd.list_commands(ctx):
                sub = cmd.get_command(ctx, name)
                if sub is not None and not sub.hidden:
                    walk([*path, name], sub)

    walk([], root)
    return found


def _is_group(cmd) -> bool:
    """A command with commands under it (typer's commands are of the click it carries,
    so they are told by what they do, not by click's classes)."""
    return hasattr(cmd, "list_commands")


def cli_markdown() -> str:
    """The reference of every command: what it does, its usage line, and each argument
    and option with its type and help, default and limits included, in the words
    ``--help`` gives them (both come from the same help records)."""
    import typer

    lines: list[str] = []
    for path, cmd in cli_commands():
        name = " ".join(["askhelp", *path])
        lines += [f"## {name}", ""]
        if cmd.help:
            lines += [" ".join(cmd.help.split()), ""]
        ctx = typer.Context(cmd, info_name=name)
        pieces = cmd.collect_usage_pieces(ctx)
        lines += ["```text", f"{name} {' '.join(pieces)}".rstrip(), "```", ""]
        if _is_group(cmd):
            subs = [(n, cmd.get_command(ctx, n)) for n in cmd.list_commands(ctx)]
            lines += ["| command | what it does |", "|---|---|"]
            for sub_name, sub in subs:
                if sub is None or sub.hidden:
                    continue
                anchor = "-".join(["askhelp", *path, sub_name])
                lines.append(f"| [`{sub_name}`](#{anchor}) | {_cell(sub.get_short_help_str(200))} |")
            lines.append("")
        rows = [(p, p.get_help_record(ctx)) for p in cmd.params if not getattr(p, "hidden", False)]
        rows = [(p, r) for p, r in rows if r is not None and "--help" not in p.opts]
        args = [(p, r) for p, r in rows if p.param_type_name == "argument"]
        opts = [(p, r) for p, r in rows if p.param_type_name == "option"]
        if args:
            lines += ["| argument | type | help |", "|---|---|---|"]
            for p, (decl, text) in args:
                kind = decl.split(" ", 1)[1] if " " in decl else ""
                lines.append(f"| `{p.name.upper()}` | {_code(kind)} | {_cell(text)} |")
            lines.append("")
        if opts:
            lines += ["| option | type | help |", "|---|---|---|"]
            for p, (decl, text) in opts:
                # the declaration as --help shows it: the names (a flag's two), then the type
                words = decl.replace(" / ", " ").split()
                names = [w.rstrip(",") for w in words if w.startswith("-")]
                kind = " ".join(w for w in words if not w.startswith("-"))
                lines.append(f"| {' / '.join(f'`{n}`' for n in names)} | {_code(kind) or 'flag'} | {_cell(text)} |")
            lines.append("")
    return "\n".join(lines)


# -- the console's HTTP API ---------------------------------------------------------------


def openapi() -> dict:
    """The console's OpenAPI document, as ``GET /openapi.json`` serves it, from the app
    object alone: the routes read the desk and the recording only when a request comes,
    so none is made here (with the coordinator's routes, which a console always has)."""
    from app.console.web.api import create_app
    from app.console.web.context import ConsoleContext

    app = create_app(ConsoleContext(desk=None, store=None, viser_port=0), make_session=lambda protocol, who: None)
    return app.openapi()


def _schema_name(schema: dict) -> str:
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[-1]
        return f"[`{name}`](#{name.lower()})"
    if "anyOf" in schema:
        return " or ".join(_schema_name(s) for s in schema["anyOf"])
    if schema.get("type") == "array":
        return f"array of {_schema_name(schema.get('items', {}))}"
    return f"`{schema.get('type', 'any')}`"


def api_markdown() -> str:
    """Each route with its method, summary, parameters, request body and responses, then
    every schema with its fields."""
    doc = openapi()
    lines: list[str] = []
    for path, methods in sorted(doc["paths"].items()):
        for method, op in methods.items():
            lines += [f"### `{method.upper()} {path}`", ""]
            text = op.get("description") or op.get("summary") or ""
            if text:
                lines += [" ".join(text.split()), ""]
            params = op.get("parameters", [])
            if params:
                lines += ["| parameter | in | type | required | description |", "|---|---|---|---|---|"]
                for p in params:
                    lines.append(f"| `{p['name']}` | {p['in']} | {_schema_name(p.get('schema', {}))} | "
                                 f"{'yes' if p.get('required') else 'no'} | {_cell(p.get('description', ''))} |")
                lines.append("")
            body = op.get("requestBody", {}).get("content", {})
            for media, content in body.items():
                lines += [f"Request body ({media}): {_schema_name(content.get('schema', {}))}", ""]
            lines += ["| status | meaning | body |", "|---|---|---|"]
            for status, resp in op.get("responses", {}).items():
                shown = [f"{media}: {_schema_name(c.get('schema', {}))}" for media, c in resp.get("content", {}).items()]
                lines.append(f"| {status} | {_cell(resp.get('description', ''))} | {_cell(', '.join(shown))} |")
            lines.append("")
    schemas = doc.get("components", {}).get("schemas", {})
    if schemas:
        lines += ["## Schemas", ""]
        for name, schema in sorted(schemas.items()):
            lines += [f"### {name}", ""]
            if schema.get("description"):
                lines += [" ".join(schema["description"].split()), ""]
            props = schema.get("properties", {})
            if props:
                required = set(schema.get("required", []))
                lines += ["| field | type | required | description |", "|---|---|---|---|"]
                for field, prop in props.items():
                    lines.append(f"| `{field}` | {_schema_name(prop)} | {'yes' if field in required else 'no'} | "
                                 f"{_cell(prop.get('description', prop.get('title', '')))} |")
                lines.append("")
    return "\n".join(lines)


# -- the architecture's contracts ---------------------------------------------------------


def contracts_markdown() -> str:
    """Each import-linter contract of ``.importlinter``: its name, its kind, and the
    modules it names."""
    cfg = configparser.ConfigParser()
    cfg.read(REPO / ".importlinter")
    lines: list[str] = []
    for section in cfg.sections():
        if not section.startswith("importlinter:contract:"):
            continue
        c = cfg[section]
        lines += [f"### {c.get('name', section)}", "", f"`{section.split(':')[-1]}`, a `{c.get('type')}` contract.", ""]
        for key, label in (("layers", "layers, from the top (`|`: siblings that may not import each other; "
                                      "`:`: siblings that may)"),
                           ("source_modules", "these modules"), ("forbidden_modules", "may not import"),
                           ("ignore_imports", "except"), ("ancestors", "below each of")):
            values = [v.strip() for v in c.get(key, "").splitlines() if v.strip()]
            if values:
                lines += [f"- {label}: " + ", ".join(f"`{v}`" for v in values)]
        lines.append("")
    return "\n".join(lines)


GENERATORS = {"cli": cli_markdown, "api": api_markdown, "contracts": contracts_markdown}


# -- the mkdocs hook ----------------------------------------------------------------------


def on_files(files, config):
    """Adds the results' pictures (``results/**/*.png``) to the site under ``results/``,
    so the pages link them where they lie in the repository and no copy can go stale."""
    from mkdocs.structure.files import File

    for png in sorted((REPO / "results").rglob("*.png")):
        uri = "results/" + png.relative_to(REPO / "results").as_posix()
        if files.get_file_from_path(uri) is None:
            files.append(File.generated(config, uri, abs_src_path=str(png)))
    return files


def on_page_markdown(markdown, page, config, files):
    """Replaces each generator's marker line with what it generates."""
    for marker, what in MARKERS.items():
        if marker in markdown:
            markdown = markdown.replace(marker, GENERATORS[what]())
    return markdown


if __name__ == "__main__":
    print(GENERATORS[sys.argv[1]]())
