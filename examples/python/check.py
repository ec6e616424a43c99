#!/usr/bin/env python3
"""A Python client of tsep (docs/python.md): reads an assembly file, runs one query and prints
the verdict, the plan and, for a disassembly, the tree of groups.

    check.py FILE [--query QUERY] [--time-limit SECONDS] [--fixed PART ...] [--json]

Exit status as the command's: 0 separable, 1 not separable, 2 undecided, 65 bad input, 66 file
missing, 64 not available (the message on stderr). Needs the package on the path (installed, or
PYTHONPATH=python) and libtsep (installed, or TSEP_LIBRARY=build/capi/libtsep.so.1).
"""
import argparse
import json
import sys

import tsep


def show_tree(node, depth=0):
    print(f"{'  ' * depth}{{{', '.join(node['parts'])}}}: {node['verdict'].replace('_', ' ')}")
    for k, step in enumerate((node.get("plan") or {}).get("steps", []), 1):
        for move in step["moves"]:
            print(f"{'  ' * depth}  step {k}: {move['part']} by {tuple(move['translation'])}")
    for child in node.get("children", []):
        show_tree(child, depth + 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--query", default="disassemble",
                    choices=["single", "oneshot", "sequence", "disassemble", "expand"])
    ap.add_argument("--time-limit", type=float)
    ap.add_argument("--fixed", action="append", default=[])
    ap.add_argument("--json", action="store_true", help="print the tsep-result document")
    args = ap.parse_args()
    def progress(p):
        # On a terminal: one line, rewritten (returning nothing goes on; True would cancel).
        print(f"\r{p.seconds:.1f} s, {p.cells} cells, {p.door_tests} door tests",
              end="", file=sys.stderr, flush=True)

    try:
        with tsep.Context() as ctx:
            assembly = ctx.load(args.file)
            result = assembly.check(args.query, time_limit=args.time_limit, fixed=args.fixed,
                                    progress=progress if sys.stderr.isatty() else None)
        if sys.stderr.isatty():
            print("\r\033[K", end="", file=sys.stderr)
    except tsep.FileError as e:
        print(f"check.py: {e}", file=sys.stderr)
        return 66
    except tsep.BadInputError as e:
        print(f"check.py: {e}", file=sys.stderr)
        return 65
    except tsep.UnsupportedError as e:
        print(f"check.py: {e}", file=sys.stderr)
        return 64
    if args.json:
        print(json.dumps(result.document))
    else:
        print(result.verdict.replace("_", " ") +
              (f" ({result.reason})" if result.reason else ""))
        if result.disassembly:
            show_tree(result.disassembly)
        else:
            for k, step in enumerate(result.plan, 1):
                for move in step:
                    print(f"  step {k}: {move['part']} by {tuple(move['translation'])}")
    return {"separable": 0, "not_separable": 1}.get(result.verdict, 2)


if __name__ == "__main__":
    sys.exit(main())
