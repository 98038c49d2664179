#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Code shown in docs/*.md is cut from compiled files, so it cannot rot.

    check_snippets.py [--fix] [DOC.md ...]

A snippet in a page is a marker line followed by a fenced block:
    <!-- snippet: examples/api/new_law.cpp law -->
    ```cpp
    ...
    ```
and the named file (relative to the repository root) holds the region between the lines
`// [snippet:law]` and `// [/snippet:law]`. The check fails (exit 1) when a block differs from its region,
or a region is missing. --fix rewrites
the blocks from the files.
"""
import glob
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
MARK = re.compile(r"^<!-- snippet: (\S+) (\S+) -->\n```(\w*)\n(.*?)^```$", re.M | re.S)


def region(path, name):
    text = open(os.path.join(ROOT, path), encoding="utf-8").read()
    m = re.search(rf"^[ \t]*// \[snippet:{re.escape(name)}\]\n(.*?)^[ \t]*// \[/snippet:{re.escape(name)}\]", text,
                  re.M | re.S)
    if not m:
        return None
    lines = m.group(1).splitlines()
    indent = min((len(l) - len(l.lstrip()) for l in lines if l.strip()), default=0)
    return "\n".join(l[indent:] for l in lines) + "\n"


def main():
    args = sys.argv[1:]
    fix = "--fix" in args
    docs = [a for a in args if a != "--fix"] or sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    bad, count = [], 0
    for doc in docs:
        text = open(doc, encoding="utf-8").read()

        def repl(m):
            nonlocal count
            count += 1
            path, name, lang, body = m.groups()
            want = region(path, name)
            if want is None:
                bad.append(f"{os.path.relpath(doc, ROOT)}: {path} has no region [snippet:{name}]")
                return m.group(0)
            if body != want:
                bad.append(f"{os.path.relpath(doc, ROOT)}: snippet {path} {name} differs from the file")
            return f"<!-- snippet: {path} {name} -->\n```{lang}\n{want}```"

        new = MARK.sub(repl, text)
        if fix and new != text:
            open(doc, "w", encoding="utf-8").write(new)
    if bad and not fix:
        print("check_snippets:", *("  - " + b for b in bad), sep="\n")
        print("fix with: python3 docs/tools/check_snippets.py --fix")
        return 1
    if count == 0:
        print("check_snippets: no snippets found (expected some in docs/api.md)")
        return 1
    print(f"check_snippets: {count} snippets {'rewritten' if fix else 'match their files'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
