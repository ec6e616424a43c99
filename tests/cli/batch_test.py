"""tsep batch (docs/batch.md): many files, each checked in its own process, one JSON line each.

- a folder (recursively, readable suffixes only), @list files and quoted globs; each file once;
- every line's result is the document `tsep check --json` gives for that file alone (timings
  aside), valid against the result schema; bad input, missing files and a failing check are
  lines with their status and the check's message, and the batch goes on;
- resumable: files already in the output are skipped, a line cut off by a killed batch is
  ignored and its file run again, --restart starts afresh;
- a file whose process is killed for its time is "timeout", one that dies of a signal
  "crashed", one that prints no result document "internal_error" (TSEP_BATCH_COMMAND runs a
  wrapper that does so for files of those names), and none of them stops the others;
- --time-limit reaches the check (undecided, reason time_limit); -j 1 and -j 2 give the same
  lines; usage errors.

    batch_test.py TSEP SOURCE_DIR
"""
import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

TSEP = sys.argv[1]
SRC = sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "tests", "cli"))
import schema_check  # noqa: E402

with open(os.path.join(SRC, "docs", "schema", "tsep-result.schema.json")) as _f:
    SCHEMA = json.load(_f)

EX2 = os.path.join(SRC, "examples", "2d")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(args, env=None, cwd=None):
    e = dict(os.environ)
    if env:
        e.update(env)
    return subprocess.run([TSEP] + args, capture_output=True, text=True, env=e, cwd=cwd,
                          timeout=600)


def lines_of(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def alive(pid_file):
    """Whether the process whose id the file holds still runs 5 s on (no file: never started):
    a SIGKILL takes a moment to end a process."""
    for _ in range(50):
        if not running(pid_file):
            return False
        time.sleep(0.1)
    return True


def running(pid_file):
    try:
        pid = int(open(pid_file).read())
    except (OSError, ValueError):
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is dead: reaped by init sooner or later.
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except OSError:
        return False


def without_timings(doc):
    doc = json.loads(json.dumps(doc))
    if isinstance(doc, dict) and isinstance(doc.get("stats"), dict):
        doc["stats"]["seconds"] = 0
    return doc


def alone(path, extra=()):
    p = run(["check", path, "--json"] + list(extra))
    return p.returncode, (json.loads(p.stdout) if p.stdout.strip() else None)


with tempfile.TemporaryDirectory() as tmp:
    data = os.path.join(tmp, "data")
    os.makedirs(os.path.join(data, "sub"))
    for name in ("block_on_table.json", "block_in_frame.json", "fig6_4c.json"):
        shutil.copy(os.path.join(EX2, name), data)
    shutil.copy(os.path.join(EX2, "lock_bolt_removable.json"), os.path.join(data, "sub"))
    with open(os.path.join(data, "broken.json"), "w") as f:
        f.write('{"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": [')
    with open(os.path.join(data, "notes.txt"), "w") as f:
        f.write("not a file tsep reads: the folder scan skips it\n")
    with open(os.path.join(data, "sub", "a.plan.json"), "w") as f:
        json.dump({"format": "tsep-plan", "version": 1, "steps": []}, f)  # skipped too
    with open(os.path.join(data, "sub", "c.result.json"), "w") as f:
        json.dump({"schema": "tsep-result", "schema_version": 1}, f)  # and so is a result
    out = os.path.join(tmp, "results.jsonl")

    # ---- a folder --------------------------------------------------------------------------
    p = run(["batch", data, "-o", out, "-j", "2"])
    check(p.returncode == 1, f"folder with a broken file: exit 1 (got {p.returncode}: {p.stderr})")
    lines = lines_of(out)
    files = sorted(line["file"] for line in lines)
    expected = sorted(os.path.join(data, n) for n in
                      ("block_on_table.json", "block_in_frame.json", "fig6_4c.json",
                       "broken.json", os.path.join("sub", "lock_bolt_removable.json")))
    check(files == expected, f"one line per readable file, recursively: {files}")
    check(list(lines[0].keys())[:3] == ["file", "status", "exit_code"], "keys: file first")
    by_file = {line["file"]: line for line in lines}
    for f in expected:
        line = by_file.get(f)
        if line is None:
            continue
        code, doc = alone(f)
        check(line["exit_code"] == code, f"{os.path.basename(f)}: exit code {code} as alone")
        if doc is not None:
            check(line["status"] == "ok" and line["error"] is None,
                  f"{os.path.basename(f)}: status ok")
            check(without_timings(line["result"]) == without_timings(doc),
                  f"{os.path.basename(f)}: the result document of check alone")
            check(line["verdict"] == doc["verdict"], f"{os.path.basename(f)}: verdict")
            errs = schema_check.validate(line["result"], SCHEMA)
            check(not errs, f"{os.path.basename(f)}: result valid against the schema {errs[:2]}")
        else:
            check(line["status"] == "bad_input" and line["result"] is None,
                  f"{os.path.basename(f)}: status bad_input, no result")
            check("malformed JSON" in (line["error"] or ""),
                  f"{os.path.basename(f)}: the check's message: {line['error']}")
        check(line["seconds"] >= 0 and line["max_rss_mb"] > 0,
              f"{os.path.basename(f)}: seconds and max_rss_mb")
    check("status: bad_input 1 ok 4" in p.stdout, f"summary on stdout: {p.stdout}")
    check("broken.json: bad_input: " in p.stdout, "summary names the file not checked")

    # ---- resuming --------------------------------------------------------------------------
    before = open(out).read()
    p = run(["batch", data, "-o", out])
    check(open(out).read() == before, "a second run appends nothing")
    check("0 files checked, 5 already in the output (skipped)" in p.stdout, p.stdout.strip())
    shutil.copy(os.path.join(EX2, "fig6_4a.json"), data)
    with open(out, "a") as f:
        f.write('{"file": "' + os.path.join(data, "cut off"))  # a batch killed mid-line
    p = run(["batch", data, "-o", out])
    check("1 line(s)" in p.stderr and "not result lines" in p.stderr,
          f"the cut line is reported: {p.stderr.strip()}")
    with open(out) as f:
        raw = [line for line in f.read().split("\n") if line]
    check(len(raw) == 7 and raw[5].startswith('{"file": "') and "cut off" in raw[5],
          "the cut line stays, the new line starts on a line of its own")
    check(json.loads(raw[6])["file"] == os.path.join(data, "fig6_4a.json"),
          "only the new file is checked")
    p = run(["batch", data, "-o", out, "--restart"])
    check(len(lines_of(out)) == 6, "--restart truncates and checks every file again")

    # ---- lists, globs, duplicates, stdout ------------------------------------------------
    listing = os.path.join(tmp, "list.txt")
    with open(listing, "w") as f:
        f.write("# the list\n\n" + os.path.join(data, "block_on_table.json") + "\n" +
                os.path.join(data, "block_in_frame.json") + "  \n")
    p = run(["batch", "@" + listing, os.path.join(data, "block_*.json"),
             os.path.join(data, "block_on_table.json")])
    got = [json.loads(line)["file"] for line in p.stdout.splitlines() if line.strip()]
    check(sorted(got) == sorted([os.path.join(data, "block_on_table.json"),
                                 os.path.join(data, "block_in_frame.json")]),
          f"@list, a glob and a repeated file: each file once, on stdout: {got}")
    check(p.returncode == 0 and "status: ok 2" in p.stderr,
          f"summary on stderr when the lines go to stdout: {p.stderr.strip()}")

    # ---- the per-file time limit reaches the check -----------------------------------------
    slow = os.path.join(EX2, "partition_13356.json")
    p = run(["batch", slow, "--time-limit", "0.3", "--query", "expand"])
    line = json.loads(p.stdout)
    check(line["status"] == "ok" and line["verdict"] == "undecided" and
          line["result"]["reason"] == "time_limit" and line["exit_code"] == 2,
          f"--time-limit passed to check: undecided, time_limit ({line['verdict']})")
    check(line["result"]["query"] == "expand", "--query passed to check")

    # ---- the other options reach the check too ----------------------------------------------
    overlapping = os.path.join(tmp, "overlapping.json")
    with open(overlapping, "w") as f:
        json.dump({"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": [
            {"name": "table", "fixed": True, "boxes": [[0, 0, 10, 1]]},
            {"name": "block", "boxes": [[2, 0.75, 4, 3]]}]}, f)  # 0.25 into the table
    line = json.loads(run(["batch", overlapping]).stdout)
    check(line["status"] == "bad_input", "an overlap of 0.25 is bad input at tolerance 0")
    line = json.loads(run(["batch", overlapping, "--tolerance", "0.5", "--query", "single"]).stdout)
    check(line["status"] == "ok" and line["verdict"] == "separable",
          f"--tolerance passed to check: within it, a contact ({line['status']})")
    line = json.loads(run(["batch", slow, "--max-cells", "3", "--query", "expand",
                           "--time-limit", "0"]).stdout)
    check(line["verdict"] == "undecided" and line["result"]["reason"] == "cell_limit",
          f"--max-cells passed to check: cell_limit ({line['result'] and line['result']['reason']})")

    # ---- timeouts, crashes and garbage: a wrapper as the command of each file -------------
    wrapper = os.path.join(tmp, "wrapper.sh")
    with open(wrapper, "w") as f:
        f.write("#!/bin/sh\n"
                "case \"$2\" in\n"
                "  *sleep*) sleep 60 & echo $! > \"$2.pid\"; wait ;;\n"
                "  *crash*) kill -SEGV $$ ;;\n"
                "  *garbage*) echo 'not a result'; exit 0 ;;\n"
                "esac\n"
                f"exec '{TSEP}' \"$@\"\n")
    os.chmod(wrapper, os.stat(wrapper).st_mode | stat.S_IEXEC)
    odd = os.path.join(tmp, "odd")
    os.makedirs(odd)
    for name in ("sleep.json", "crash.json", "garbage.json", "fine.json"):
        shutil.copy(os.path.join(EX2, "block_on_table.json"), os.path.join(odd, name))
    out2 = os.path.join(tmp, "odd.jsonl")
    p = run(["batch", odd, "-o", out2, "--kill-after", "1", "-j", "2"],
            env={"TSEP_BATCH_COMMAND": wrapper})
    by = {os.path.basename(line["file"]): line for line in lines_of(out2)}
    check(sorted(by) == ["crash.json", "fine.json", "garbage.json", "sleep.json"],
          f"every file has its line: {sorted(by)}")
    if len(by) == 4:
        check(by["sleep.json"]["status"] == "timeout" and by["sleep.json"]["signal"] == "SIGKILL"
              and by["sleep.json"]["seconds"] < 20,
              f"killed for its time: timeout ({by['sleep.json']})")
        check(not alive(os.path.join(odd, "sleep.json.pid")),
              "what the file's process started is killed with it (its process group)")
        check(by["crash.json"]["status"] == "crashed" and by["crash.json"]["signal"] == "SIGSEGV",
              f"a signal: crashed, SIGSEGV ({by['crash.json']})")
        check(by["garbage.json"]["status"] == "internal_error" and
              "no result document" in by["garbage.json"]["error"],
              f"exit 0 without a document: internal_error ({by['garbage.json']})")
        check(by["fine.json"]["status"] == "ok" and by["fine.json"]["verdict"] == "separable",
              "the others are checked")
    check(p.returncode == 1, f"exit 1 when a file was not checked (got {p.returncode})")

    # ---- Ctrl-C: the running checks are killed, their files have no line -----------------
    calm = os.path.join(tmp, "calm")
    os.makedirs(calm)
    for name in ("sleep_1.json", "sleep_2.json"):
        shutil.copy(os.path.join(EX2, "block_on_table.json"), os.path.join(calm, name))
    out3 = os.path.join(tmp, "calm.jsonl")
    e = dict(os.environ, TSEP_BATCH_COMMAND=wrapper)
    proc = subprocess.Popen([TSEP, "batch", calm, "-o", out3, "-j", "2", "--kill-after", "0"],
                            env=e, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    pids = [os.path.join(calm, n + ".pid") for n in ("sleep_1.json", "sleep_2.json")]
    for _ in range(100):
        if all(os.path.exists(p) and open(p).read().strip() for p in pids):
            break
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    o, err = proc.communicate(timeout=60)
    check(proc.returncode == 130 and "stopped by SIGINT" in err,
          f"SIGINT: exit 130, said so ({proc.returncode}: {err.strip()})")
    check(not any(alive(p) for p in pids), "the running checks and what they started are killed")
    check(not os.path.exists(out3) or lines_of(out3) == [], "no line for a file not finished")

    # ---- jobs do not change the lines ----------------------------------------------------
    one, two = os.path.join(tmp, "j1.jsonl"), os.path.join(tmp, "j2.jsonl")
    run(["batch", data, "-o", one, "-j", "1"])
    run(["batch", data, "-o", two, "-j", "2"])

    def comparable(path):
        out = {}
        for line in lines_of(path):
            line = dict(line, seconds=0, max_rss_mb=0, result=without_timings(line["result"]))
            out[line["file"]] = line
        return out
    check(comparable(one) == comparable(two), "-j 1 and -j 2: the same lines")

    # ---- usage ----------------------------------------------------------------------------
    empty = os.path.join(tmp, "empty")
    os.makedirs(empty)
    for args, code, needle in (
            (["batch"], 64, "INPUT"),
            (["batch", empty], 64, "no files"),
            (["batch", "@" + os.path.join(tmp, "no_list.txt")], 64, "cannot read the list file"),
            (["batch", data, "-o", os.path.join(tmp, "no", "dir", "r.jsonl")], 66,
             "cannot be written"),
            (["batch", data, "--query", "bogus"], 64, "bogus"),
            (["batch", data, "-j", "0"], 64, "jobs"),
            (["batch", data, "--time-limit", "inf"], 64, "finite"),
            (["batch", data, "--max-cells", "1.5"], 64, "max-cells"),
            (["batch", data, "--tolerance", "nan"], 64, "finite")):
        p = run(args)
        check(p.returncode == code and needle in p.stderr and p.stdout == "",
              f"{' '.join(args[1:]) or 'no input'}: exit {code} naming {needle!r} "
              f"(got {p.returncode}: {p.stderr.strip()})")

if failures:
    print(f"{len(failures)} failure(s)")
    sys.exit(1)
print("all passed")
