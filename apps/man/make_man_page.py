#!/usr/bin/env python3
"""Writes the tooluse(1) man page from the command's own help texts.

    make_man_page.py TOOLUSE TEMPLATE OUTPUT

TOOLUSE is the built command; TEMPLATE (apps/man/tooluse.1.in) holds the
hand-written sections (environment, files, exit status) and the places
where the generated ones go: @VERSION@, @DESCRIPTION@, @COMMAND_LIST@,
@OPTIONS@, @COMMANDS@. OUTPUT is the page, gzip-compressed if it ends in
.gz (Debian's man pages are), reproducibly (no time stamp, no name in the
header).

Generated rather than written by hand so the page cannot drift from the
options: every command's --help (CLI11's layout: a description, a Usage
line, Positionals/Options/Subcommands blocks of "  NAME  description"
items, then a footer of free text) is turned into roff, item for item.
"""

from __future__ import annotations

import gzip
import re
import subprocess
import sys
from pathlib import Path

SECTIONS = ("Positionals:", "Options:", "Subcommands:")
# CLI11's annotations after an option's name, kept as plain words.
PLAIN_WORDS = {"REQUIRED", "Excludes:", "Needs:", "..."}


def esc(text: str) -> str:
    """Text -> roff: backslashes and hyphens as escapes (so options copy as
    ASCII '-'), other characters than ASCII by code point (the page must not
    depend on the reader's locale)."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "".join(c if ord(c) < 128 else f"\\[u{ord(c):04X}]" for c in text)


def line(text: str) -> str:
    """One input line of text: a leading '.' or "'" would be a request."""
    text = esc(text)
    return "\\&" + text if text[:1] in (".", "'") else text


def help_text(tool: str, *args: str) -> str:
    # argv[0] "tooluse": CLI11 prints it in the Usage lines.
    r = subprocess.run(["tooluse", *args, "--help"], executable=tool, capture_output=True,
                       text=True)
    if r.returncode != 0 or not r.stdout.strip():
        sys.exit(f"make_man_page: error: tooluse {' '.join(args)} --help failed "
                 f"(exit {r.returncode}): {r.stderr.strip()}")
    return r.stdout


class Help:
    """One --help text, split into CLI11's parts."""

    def __init__(self, text: str):
        lines = text.rstrip("\n").split("\n")
        usage = next((i for i, s in enumerate(lines) if s.startswith("Usage: ")), None)
        if usage is None:
            raise ValueError("no 'Usage:' line in the help text")
        self.description = [s for s in lines[:usage] if s.strip()]
        self.usage = lines[usage][len("Usage: "):]
        self.sections: list[tuple[str, list[tuple[str, list[str]]]]] = []
        self.footer: list[str] = []
        rest = lines[usage + 1:]
        i = 0
        while i < len(rest):
            if not rest[i].strip():
                i += 1
            elif rest[i] in SECTIONS:
                title = rest[i].rstrip(":")
                items: list[tuple[str, list[str]]] = []
                i += 1
                while i < len(rest) and rest[i].strip():
                    s = rest[i]
                    m = re.match(r"^  (\S(?:.*?\S)?)(?: {2,}(\S.*))?$", s)
                    if m:  # "  NAME  description" (or the NAME alone, when it is long)
                        items.append((m.group(1), [m.group(2)] if m.group(2) else []))
                    elif items:  # the description on a line of its own, or a continuation
                        items[-1][1].append(s.strip())
                    else:
                        raise ValueError(f"unexpected line under {title}: {s!r}")
                    i += 1
                self.sections.append((title, items))
            else:
                self.footer = rest[i:]
                break

    def section(self, title: str) -> list[tuple[str, list[str]]]:
        return next((items for t, items in self.sections if t == title), [])


def signature(name: str) -> str:
    """'--step T Excludes: --snapshots' -> options bold, values italic."""
    out = []
    for word in name.split(" "):
        if word.startswith("-"):
            out.append(f"\\fB{esc(word)}\\fR")
        elif word in PLAIN_WORDS:
            out.append(esc(word))
        else:
            out.append(f"\\fI{esc(word)}\\fR")
    return " ".join(out)


def items_roff(items: list[tuple[str, list[str]]]) -> list[str]:
    out = []
    for name, description in items:
        out += [".TP", signature(name)]
        for k, d in enumerate(description):
            if k:
                out.append(".br")  # CLI11 broke the line on purpose (lists of values)
            out.append(line(d))
    return out


def footer_roff(footer: list[str]) -> list[str]:
    """Free text: its paragraphs filled, its indented lines (tables, lists)
    kept as they are, a line starting 'Example:' on a line of its own."""
    out: list[str] = [".PP"]
    verbatim = False
    for s in footer:
        indented = s.startswith(" ")
        if not s.strip():
            if verbatim:
                out.append(".fi")
                verbatim = False
            out.append(".PP")
            continue
        if indented and not verbatim:
            out += [".nf"]
            verbatim = True
        elif not indented and verbatim:
            out += [".fi"]
            verbatim = False
        if not indented and s.startswith("Example:"):
            out.append(".br")
        out.append(line(s))
    if verbatim:
        out.append(".fi")
    return out


def usage_roff(usage: str) -> str:
    words = usage.split(" ")
    command = [w for w in words if re.fullmatch(r"[a-z][a-z0-9-]*", w)]
    head = len(command) if words[:len(command)] == command else 1
    return (f"\\fB{esc(' '.join(words[:head]))}\\fR " + esc(" ".join(words[head:]))).rstrip()


def page(tool: str, template: str) -> str:
    version = subprocess.run(["tooluse", "--version"], executable=tool, capture_output=True,
                             text=True).stdout.strip()
    if not re.fullmatch(r"tooluse \S+", version):
        sys.exit(f"make_man_page: error: unexpected 'tooluse --version' output {version!r}")
    top = Help(help_text(tool))
    commands = top.section("Subcommands")
    if not commands:
        sys.exit("make_man_page: error: 'tooluse --help' lists no subcommands")
    sections = []
    for name, _ in commands:
        sub = Help(help_text(tool, name))
        sections += [f'.SS "tooluse {esc(name)}"']
        sections += [line(s) for s in sub.description]
        sections += [".PP", usage_roff(sub.usage)]
        for title, items in sub.sections:
            sections += [".PP", f"\\fI{esc(title)}:\\fR", ".RS 4"] + items_roff(items) + [".RE"]
        if sub.footer:
            sections += footer_roff(sub.footer)
    filled = {
        "@VERSION@": esc(version.split(" ", 1)[1]),
        "@DESCRIPTION@": "\n".join(line(s) for s in top.description),
        "@COMMAND_LIST@": "\n".join(items_roff(commands)),
        "@OPTIONS@": "\n".join(items_roff(top.section("Options"))),
        "@COMMANDS@": "\n".join(sections),
    }
    text = template
    for key, value in filled.items():
        if key not in text:
            sys.exit(f"make_man_page: error: the template has no {key}")
        text = text.replace(key, value)
    return text


def main() -> None:
    if len(sys.argv) != 4:
        sys.exit("usage: make_man_page.py TOOLUSE TEMPLATE OUTPUT")
    tool, template, output = sys.argv[1:]
    text = page(tool, Path(template).read_text(encoding="utf-8")).encode("ascii")
    out = Path(output)
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_name(out.name + ".part")
    if out.suffix == ".gz":
        with open(partial, "wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw,
                                                      mtime=0, compresslevel=9) as z:
            z.write(text)
    else:
        partial.write_bytes(text)
    partial.replace(out)


if __name__ == "__main__":
    main()
