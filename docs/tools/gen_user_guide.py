#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Keep docs/user-guide.md in step with the command line.

    gen_user_guide.py GOUGE [--guide docs/user-guide.md] [--check]

Runs `GOUGE --help`, follows every subcommand listed under "Subcommands:" (recursively), and writes the
verbatim help of each command (options, scene keys, defaults, ranges) between the markers
    <!-- BEGIN GENERATED: gouge --help -->  ...  <!-- END GENERATED -->
of the guide (paths into the source tree, and the plotting scripts' paths, shown as SRC/...). With --check it writes nothing and exits 1 if the generated part differs from what the
binary prints, or if a command has no row in the hand-written command table (a line outside the
generated part that names it as `gouge CMD ...`). Regenerate: cmake --build BUILD --target user_guide.
"""
import argparse
import os
import re
import subprocess
import sys

BEGIN = "<!-- BEGIN GENERATED: gouge --help -->"
END = "<!-- END GENERATED -->"


SOURCE_ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def help_of(gouge, path):
    env = dict(os.environ, CI="1", COLUMNS="120")
    out = subprocess.run([gouge, *path, "--help"], capture_output=True, text=True, env=env, check=False)
    if out.returncode != 0:
        sys.exit(f"gen_user_guide: `gouge {' '.join(path)} --help` exited {out.returncode}: {out.stderr}")
    # CLI11 prints argv[0] in the usage line: show it as `gouge`, whatever the build path.
    # Defaults that are paths into the source tree (GOUGE_SOURCE_DIR) are shown as SRC/...; so are the plotting
    # scripts' defaults of a binary built from another tree (its own source path) or installed
    # (PREFIX/share/gouge/examples/, apps/gouge/scripts.hpp), so that --check compares the options only.
    text = out.stdout.replace(gouge, "gouge").replace(SOURCE_ROOT, "SRC")
    text = re.sub(r"(?<=[=\s])/[^\s=]*?/(?:share/gouge/)?examples/(?=plot\w*\.py)", "SRC/examples/", text)
    return text.rstrip() + "\n"


def subcommands(text):
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
            continue
        if inside:
            m = re.match(r"^  (\S+)", line)
            if m:
                names.append(m.group(1))
            elif line.strip() == "" or not line.startswith(" "):
                inside = False
    return names


def collect(gouge, path=()):
    text = help_of(gouge, list(path))
    out = [(path, text)]
    for name in subcommands(text):
        out += collect(gouge, (*path, name))
    return out


def generated(commands):
    parts = [BEGIN, "",
             "## Reference: every command's `--help`",
             "",
             "Generated from the binary by `docs/tools/gen_user_guide.py` (`cmake --build BUILD --target user_guide`);",
             "the test `docs.user_guide` fails when this part and the binary disagree. Do not edit by hand.",
             ""]
    for path, text in commands:
        title = "gouge" + ("".join(" " + p for p in path))
        parts += [f"### `{title}`", "", "```text", text.rstrip(), "```", ""]
    parts.append(END)
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gouge")
    ap.add_argument("--guide", default=os.path.join(os.path.dirname(__file__), "..", "user-guide.md"))
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    gouge = os.path.abspath(a.gouge)
    guide = open(a.guide, encoding="utf-8").read()
    if BEGIN not in guide or END not in guide:
        sys.exit(f"gen_user_guide: {a.guide} lacks the markers {BEGIN} ... {END}")
    head, rest = guide.split(BEGIN, 1)
    old, tail = rest.split(END, 1)
    commands = collect(gouge)
    new = head + generated(commands) + tail
    if not a.check:
        if new != guide:
            open(a.guide, "w", encoding="utf-8").write(new)
            print(f"gen_user_guide: {a.guide} updated ({len(commands)} commands)")
        else:
            print(f"gen_user_guide: {a.guide} is up to date ({len(commands)} commands)")
        return 0
    problems = []
    if new != guide:
        old_blocks = set(re.findall(r"^### `(gouge[^`]*)`", old, re.M))
        for path, text in commands:
            title = "gouge" + "".join(" " + p for p in path)
            block = f"### `{title}`\n\n```text\n{text.rstrip()}\n```"
            if block not in old:
                problems.append(f"the --help of `{title}` changed or is missing" +
                                ("" if title in old_blocks else " (new command)"))
        if not problems:
            problems.append("the generated part differs from the binary's help (order or framing)")
    prose = head + tail
    for path, text in commands:
        if not path or re.search(r"^Usage: .* SUBCOMMAND$", text, re.M):
            continue  # `gouge` itself and pure groups (`gouge dem`, `gouge bench`) need no row
        title = "gouge" + "".join(" " + p for p in path)
        if f"`{title}" not in prose:
            problems.append(f"`{title}` has no row in the hand-written part of the guide")
    if problems:
        print(f"gen_user_guide: {a.guide} is out of date:", *("  - " + p for p in problems), sep="\n")
        print("regenerate with: cmake --build BUILD --target user_guide   (then add prose for new commands)")
        return 1
    print(f"gen_user_guide: {a.guide} matches the binary ({len(commands)} commands)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
