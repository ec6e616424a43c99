"""examples/python/check.py gives the command's verdicts, exit codes and plans.

    example_test.py SOURCE_DIR      (TSEP_LIBRARY, TSEP_CLI and PYTHONPATH set by ctest)
"""
import json
import os
import subprocess
import sys


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main(src):
    script = os.path.join(src, "examples", "python", "check.py")
    cli = os.environ["TSEP_CLI"]
    for rel, query in [("examples/2d/two_hands.json", "oneshot"),
                       ("examples/2d/fig6_3b_interlocked.json", "sequence"),
                       ("examples/2d/boxes_in_slots_4.json", "disassemble"),
                       ("examples/3d/box_in_cage.json", "single")]:
        path = os.path.join(src, rel)
        p = subprocess.run([sys.executable, script, path, "--query", query, "--json"],
                           capture_output=True, text=True)
        c = subprocess.run([cli, "check", path, "--query", query, "--json"],
                           capture_output=True, text=True)
        if p.returncode != c.returncode:
            fail(f"{rel}: exit {p.returncode}, the command's {c.returncode}: {p.stderr}")
        a, b = json.loads(p.stdout), json.loads(c.stdout)
        a.pop("stats"), b.pop("stats")
        if a != b:
            fail(f"{rel}: documents differ:\n{a}\n{b}")
    # A missing file: exit 66 with the library's message.
    p = subprocess.run([sys.executable, script, os.path.join(src, "missing.json")],
                       capture_output=True, text=True)
    if p.returncode != 66 or "missing.json" not in p.stderr:
        fail(f"missing file: exit {p.returncode}: {p.stderr}")
    print("ok")


if __name__ == "__main__":
    main(sys.argv[1])
