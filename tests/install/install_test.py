"""The installed package, used the way a client uses it (docs/capi.md, "Installing").

    install_test.py MODE BUILD_DIR SOURCE_DIR

Installs BUILD_DIR into a temporary prefix (cmake --install --prefix), then per MODE:
  files        the layout: headers, libraries, CMake package, pkg-config file, command, docs
  find_package examples/capi (a C and a C++ client) configured with find_package(tsep) against
               the prefix, built, and run: the same verdicts and plans as the installed command
  pkg_config   examples/capi/check.c compiled as C99 with the flags of pkg-config alone, run
  cad          the installed command reads a BREP file through the installed libtsep_occt
  python       the installed Python package finds the installed libtsep by itself and gives
               the installed command's answers
  deb          cpack -G DEB: the packages tsep and tsep-occt (only this one needs OpenCASCADE),
               unpacked into a root of their own, the command run from there
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def expect(cond, message):
    if not cond:
        fail(message)


def run(cmd, env=None, cwd=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def must(cmd, env=None, cwd=None):
    rc, out, err = run(cmd, env, cwd)
    expect(rc == 0, f"{' '.join(cmd)}: exit {rc}\n{out}\n{err}")
    return out


def install(build, prefix):
    must(["cmake", "--install", build, "--prefix", prefix])
    libdirs = [d for d in ("lib", "lib64") if os.path.isdir(os.path.join(prefix, d))]
    expect(libdirs, "no lib directory installed")
    libdir = os.path.join(prefix, libdirs[0])
    # GNUInstallDirs may put the libraries in a multiarch directory below lib.
    for root, _dirs, files in os.walk(libdir):
        if "libtsep.so.1" in files:
            return root
    fail("libtsep.so.1 not installed")


# Examples with a verdict each: separable (with a plan), not separable.
EXAMPLES = [("examples/2d/block_on_table.json", "single"),
            ("examples/2d/fig2_6a.json", "sequence"),
            ("examples/2d/boxes_in_slots_3_closed.json", "disassemble"),
            ("examples/3d/box_in_cage.json", "disassemble")]


def cli_answer(prefix, path, query):
    rc, out, err = run([os.path.join(prefix, "bin", "tsep"), "check", path, "--query", query,
                        "--json"])
    expect(rc in (0, 1, 2), f"installed tsep on {path}: exit {rc}: {err}")
    doc = json.loads(out)
    steps = (doc.get("plan") or {}).get("steps") or []
    moves = [(m["part"], m["translation"]) for s in steps for m in s["moves"]]
    return rc, doc["verdict"], moves


def client_moves(out):
    """The moves `check` prints: 'step k: NAME by (x, y[, z])'."""
    moves = []
    for line in out.splitlines():
        if line.startswith("step "):
            head, vec = line.split(" by (")
            name = head.split(": ", 1)[1]
            moves.append((name, [float(x) for x in vec.rstrip(")").split(", ")]))
    return moves


def same_answers(check_exe, prefix, src, env=None):
    for rel, query in EXAMPLES:
        path = os.path.join(src, rel)
        rc, verdict, moves = cli_answer(prefix, path, query)
        crc, out, err = run([check_exe, path, query], env=env)
        expect(crc == rc, f"{rel} {query}: client exit {crc}, command exit {rc}: {out} {err}")
        words = {0: "separable", 1: "not separable", 2: "undecided"}
        expect(words[crc] in out and verdict.replace("_", " ") in out,
               f"{rel}: client says {out!r}, command {verdict}")
        got = client_moves(out)
        expect(len(got) == len(moves), f"{rel}: {len(got)} moves, command {len(moves)}")
        for (name, t), (cname, ct) in zip(got, moves):
            expect(name == cname and all(abs(a - b) <= 1e-9 * (1 + abs(b)) for a, b in zip(t, ct)),
                   f"{rel}: move {name} {t} vs {cname} {ct}")


def mode_files(build, src, prefix, libdir):
    for rel in ("include/tsep/tsep.h", "include/tsep/tsep_export.h", "bin/tsep",
                "share/doc/tsep/capi.md", "share/doc/tsep/README.md", "share/doc/tsep/LICENSE"):
        expect(os.path.exists(os.path.join(prefix, rel)), rel + " not installed")
    for name in ("libtsep.so", "libtsep.so.1", "cmake/tsep/tsepConfig.cmake",
                 "cmake/tsep/tsepConfigVersion.cmake", "cmake/tsep/tsepTargets.cmake",
                 "pkgconfig/tsep.pc"):
        expect(os.path.exists(os.path.join(libdir, name)), name + " not installed in " + libdir)
    # No static core, no private headers: the package is the C ABI.
    for root, _dirs, files in os.walk(prefix):
        for f in files:
            expect(not f.endswith(".a"), "a static archive installed: " + os.path.join(root, f))
            expect(not f.endswith(".hpp"), "a C++ header installed: " + os.path.join(root, f))
    # The installed command finds its library without LD_LIBRARY_PATH (RPATH $ORIGIN/../lib).
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    out = must([os.path.join(prefix, "bin", "tsep"), "--version"], env=env)
    expect("0." in out, out)


def mode_find_package(build, src, prefix, libdir):
    with tempfile.TemporaryDirectory() as b:
        must(["cmake", "-S", os.path.join(src, "examples", "capi"), "-B", b,
              "-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_BUILD_TYPE=Release"])
        must(["cmake", "--build", b, "-j2"])
        same_answers(os.path.join(b, "check"), prefix, src)
        # The C++ client's tree on a disassembly.
        rc, out, err = run([os.path.join(b, "plan"),
                            os.path.join(src, "examples/2d/boxes_in_slots_3_closed.json")])
        crc, verdict, _moves = cli_answer(prefix, os.path.join(
            src, "examples/2d/boxes_in_slots_3_closed.json"), "disassemble")
        expect(rc == crc, f"plan exit {rc}, command {crc}: {out} {err}")
        expect(out.splitlines()[0].startswith("{") and verdict.replace("_", " ") in out, out)


def mode_pkg_config(build, src, prefix, libdir):
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.join(libdir, "pkgconfig"))
    flags = must(["pkg-config", "--cflags", "--libs", "tsep"], env=env).split()
    expect(any(f.startswith("-I") for f in flags) and "-ltsep" in flags, " ".join(flags))
    version = must(["pkg-config", "--modversion", "tsep"], env=env).strip()
    expect(version.startswith("0."), version)
    with tempfile.TemporaryDirectory() as b:
        exe = os.path.join(b, "check")
        cc = os.environ.get("CC", "cc")
        must([cc, "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror",
              os.path.join(src, "examples", "capi", "check.c"), "-o", exe] + flags)
        env = dict(os.environ, LD_LIBRARY_PATH=libdir)
        same_answers(exe, prefix, src, env)


PY_CHECK = '''
import json, sys, tsep
with tsep.Context() as ctx:
    r = ctx.load(sys.argv[1]).check(sys.argv[2])
    print(json.dumps({"library": tsep.library_path(), "document": r.document}))
'''


def python_answer(site, path, query):
    env = {k: v for k, v in os.environ.items() if k not in ("TSEP_LIBRARY", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = site
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    out = must([sys.executable, "-c", PY_CHECK, path, query], env=env, cwd=tempfile.gettempdir())
    return json.loads(out)


def same_as_command(prefix, site, src):
    for rel, query in EXAMPLES:
        path = os.path.join(src, rel)
        got = python_answer(site, path, query)
        expect(os.path.realpath(got["library"]).startswith(os.path.realpath(prefix)),
               f"the package loaded {got['library']}, not the installed library")
        rc, out, err = run([os.path.join(prefix, "bin", "tsep"), "check", path, "--query", query,
                            "--json"])
        want = json.loads(out)
        got["document"].pop("stats")
        want.pop("stats")
        expect(got["document"] == want, f"{rel}: {got['document']} vs {want}")


def mode_python(build, src, prefix, libdir):
    site = os.path.join(prefix, "lib", "python3", "dist-packages")
    expect(os.path.exists(os.path.join(site, "tsep", "__init__.py")), "tsep not in " + site)
    same_as_command(prefix, site, src)


def mode_cad(build, src, prefix, libdir):
    expect(os.path.exists(os.path.join(libdir, "libtsep_occt.so.1")), "libtsep_occt not installed")
    # Motor-c: two overlapping solid pairs, named; the adapter was found next to libtsep.
    rc, out, err = run([os.path.join(prefix, "bin", "tsep"), "check",
                        os.path.join(src, "tests", "data", "cad", "Motor-c.brep")])
    expect(rc == 65, f"exit {rc}: {err}")
    expect('"solid5" and "solid14"' in err, err)


def mode_deb(build, src, prefix, libdir):
    with tempfile.TemporaryDirectory() as out:
        must(["cpack", "--config", os.path.join(build, "CPackConfig.cmake"), "-G", "DEB",
              "-B", out])
        debs = {}
        for f in os.listdir(out):
            if f.endswith(".deb"):
                debs[must(["dpkg-deb", "-f", os.path.join(out, f), "Package"]).strip()] = f
        expect("tsep" in debs, f"no package tsep: {sorted(debs)}")
        main = os.path.join(out, debs["tsep"])
        depends = must(["dpkg-deb", "-f", main, "Depends"])
        expect("libgmp10" in depends and "libglpk40" in depends, depends)
        expect("libocct" not in depends, "tsep needs OpenCASCADE: " + depends)
        files = must(["dpkg-deb", "-c", main])
        for want in ("./usr/bin/tsep", "/libtsep.so.1", "/include/tsep/tsep.h",
                     "/cmake/tsep/tsepConfig.cmake", "/pkgconfig/tsep.pc"):
            expect(want in files, want + " not in the package")
        root = os.path.join(out, "root")
        must(["dpkg-deb", "-x", main, root])
        tsep = os.path.join(root, "usr", "bin", "tsep")
        rc, verdict, moves = cli_answer(os.path.join(root, "usr"),
                                        os.path.join(src, "examples/2d/fig2_6a.json"), "sequence")
        expect(rc == 0 and verdict == "separable" and moves, f"{rc} {verdict} {moves}")
        expect("/python3/dist-packages/tsep/__init__.py" in files, "no Python package")
        same_as_command(os.path.join(root, "usr"),
                        os.path.join(root, "usr", "lib", "python3", "dist-packages"), src)
        brep = os.path.join(src, "tests", "data", "cad", "Motor-c.brep")
        if "tsep-occt" in debs:
            occt = os.path.join(out, debs["tsep-occt"])
            odeps = must(["dpkg-deb", "-f", occt, "Depends"])
            expect("tsep (= " in odeps and "libocct" in odeps, odeps)
            # Without the adapter a BREP file is refused as not available, with it read.
            rc, _out, err = run([tsep, "check", brep])
            expect(rc == 64 and "libtsep_occt" in err, f"exit {rc}: {err}")
            must(["dpkg-deb", "-x", occt, root])
            rc, _out, err = run([tsep, "check", brep])
            expect(rc == 65 and '"solid5" and "solid14"' in err, f"exit {rc}: {err}")


def main(argv):
    if len(argv) != 4:
        fail(__doc__)
    mode, build, src = argv[1], argv[2], argv[3]
    modes = {"files": mode_files, "find_package": mode_find_package,
             "pkg_config": mode_pkg_config, "cad": mode_cad, "deb": mode_deb,
             "python": mode_python}
    if mode not in modes:
        fail("unknown mode " + mode)
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "prefix")
        libdir = install(build, prefix)
        modes[mode](build, src, prefix, libdir)
    print("ok")


if __name__ == "__main__":
    main(sys.argv)
