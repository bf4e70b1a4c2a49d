#!/usr/bin/python3
"""The Debian package, made and installed as a user would: `cpack -G DEB` in
the build tree, then the .deb installed by dpkg into a clean root and run.

Usage: deb_package_test.py --cpack CPACK --build BUILD_DIR --version VERSION
                           --python-module yes|no

What it proves, in two parts:

1. On this machine, with the package unpacked by `dpkg-deb -x` into a
   temporary folder (always):
   - the control fields: name, the project's version, this machine's
     architecture, the Depends that dpkg-shlibdeps cannot find (OSMesa,
     opened with dlopen; the font; the Python packages; python3 within the
     minor version the extension was built for);
   - the files: the command, the Python package with its extension and its
     `_installed.py`, the assets, the report's code and a man page that
     groff formats without a warning and that documents every subcommand;
     nothing outside /usr, no test or benchmark, no byte code, every file
     owned by root;
   - every Depends is satisfied by a package installed here (so `apt
     install ./tooluse_*.deb` needs nothing that is not in Debian);
   - the unpacked /usr/bin/tooluse finds the assets unpacked beside it (a
     profile only they hold), and /usr/bin/python3, with PYTHONPATH=<the
     unpacked dist-packages>, imports the unpacked module, which uses the
     unpacked assets, not the source tree's.

2. In a clean root (as root, where unshare, chroot and overlayfs work): a
   root that holds only the files of the Debian packages that a minimal
   Debian 12 has (those of priority "required" and the essential ones, as
   `debootstrap --variant=minbase` installs) and of the package's Depends,
   recursively (not its Recommends: it must work without them), as they
   are installed on this machine, with their dpkg database and the
   alternatives they chose; hard links to the machine's files under an
   overlay, so nothing in the root can write into them. In a private mount
   and PID namespace, chrooted there, with an empty environment:
   - that root's own dpkg installs the .deb (its dependencies are checked
     against that root's database; postinst byte-compiles the Python code);
   - `tooluse --version`, `execute`, a 200-iteration `run` of H1, `render`
     (OSMesa and the font) and `report` (the report's Python with scipy and
     matplotlib) work, and /usr/bin/python3 imports tooluse from
     /usr/lib/python3/dist-packages, executes, renders, runs a trial and
     finds the installed report's code: with no source or build tree in
     sight;
   - `dpkg -r tooluse` then leaves no file or folder of it behind (byte
     code included), and nothing else of the root was changed but dpkg's
     database and log, /tmp, the linker's cache and other packages' byte
     code (written by the Python runs as root).

What it does not prove: that apt resolves and downloads the dependencies
on a machine that lacks them (no network here: the root is made of what
this machine has installed, at its versions, which may be newer than a
fresh Debian 12's point release); the maintainer scripts' triggers of other
packages (man-db's index is not in the root); that a Debian 12 with other
packages installed has no conflict with it. Without root, or where
namespaces or overlayfs are not allowed (some containers), part 2 is left
out and said so: part 1 still runs. Exit 77 (skipped) only when cpack or
dpkg's tools are missing.
"""
from __future__ import annotations

import argparse
import functools
import gzip
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SKIP = 77
# The Depends that dpkg-shlibdeps cannot find (cmake/packaging.cmake says why each).
DECLARED = ["libosmesa6", "fonts-dejavu-core", "python3", "python3-numpy", "python3-pandas",
            "python3-scipy", "python3-matplotlib"]
PACKAGE_FILES = [
    "usr/bin/tooluse",
    "usr/share/man/man1/tooluse.1.gz",
    "usr/share/tooluse/assets/profiles/paper.toml",
    "usr/share/tooluse/assets/render/style.toml",
    "usr/share/tooluse/assets/conditions/H1.toml",
    "usr/share/tooluse/report/tooluse_report/report.py",
    "usr/share/tooluse/report/tooluse_report/__main__.py",
]
MODULE_FILES = ["__init__.py", "_installed.py", "environment.py", "runs.py", "compare.py",
                "py.typed"]
SITE = "usr/lib/python3/dist-packages"
MOTOR = "0.924197,-0.569363,-0.875116,-0.910702,0.439348,0.291507,-0.806210,-0.388741," \
        "0.269785,-0.623245,-0.310115,-0.730651\n"
STARTED = time.monotonic()


def log(message: str) -> None:
    print(f"[{time.monotonic() - STARTED:5.1f} s] {message}", flush=True)


class Failure(Exception):
    pass


def check(condition: bool, message: str) -> None:
    if not condition:
        raise Failure(message)


def run(args, what: str, **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(args, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise Failure(f"{what}: exit {r.returncode}\n$ {' '.join(map(str, args))}\n"
                      f"{r.stdout[-3000:]}{r.stderr[-3000:]}")
    return r


# --- the package ---------------------------------------------------------------------

def make_package(cpack: str, build: Path, out: Path) -> Path:
    r = run([cpack, "-G", "DEB", "--config", str(build / "CPackConfig.cmake"), "-B", str(out)],
            "cpack -G DEB", cwd=build)
    debs = sorted(out.glob("tooluse_*.deb"))
    check(len(debs) == 1, f"cpack made {[d.name for d in debs]}, not one tooluse_*.deb:\n"
                          f"{r.stdout}")
    return debs[0]


def control_fields(deb: Path) -> dict[str, str]:
    text = run(["dpkg-deb", "--field", str(deb)], "dpkg-deb --field").stdout
    fields: dict[str, str] = {}
    for line in text.splitlines():
        if line[:1] in (" ", "\t") and fields:
            key = list(fields)[-1]
            fields[key] += "\n" + line
        elif ":" in line:
            key, value = line.split(":", 1)
            fields[key] = value.strip()
    return fields


def relations(field: str) -> list[list[tuple[str, str, str]]]:
    """'a (>= 1) | b, c' -> [[(a, '>=', '1'), (b, '', '')], [(c, '', '')]]."""
    groups = []
    for group in filter(None, (g.strip() for g in field.split(","))):
        alternatives = []
        for alternative in group.split("|"):
            m = re.fullmatch(r"\s*([a-z0-9][a-z0-9+.-]*)(?::[a-z0-9-]+)?"
                             r"(?:\s*\(\s*(<<|<=|=|>=|>>)\s*([^)\s]+)\s*\))?\s*", alternative)
            check(m is not None, f"cannot read the relation '{alternative}' in '{field}'")
            alternatives.append((m.group(1), m.group(2) or "", m.group(3) or ""))
        groups.append(alternatives)
    return groups


def check_control(fields: dict[str, str], version: str, python_module: bool) -> None:
    arch = run(["dpkg", "--print-architecture"], "dpkg --print-architecture").stdout.strip()
    check(fields.get("Package") == "tooluse", f"Package: {fields.get('Package')}")
    check(fields.get("Version") == version,
          f"Version: {fields.get('Version')}, not the project's {version}")
    check(fields.get("Architecture") == arch, f"Architecture: {fields.get('Architecture')}")
    names = {name for group in relations(fields.get("Depends", "")) for name, _, _ in group}
    missing = [d for d in DECLARED if d not in names]
    check(not missing, f"Depends lacks {missing}: {fields.get('Depends')}")
    # Found by dpkg-shlibdeps: the C++ runtime and the libraries linked.
    for found in ("libc6", "libstdc++6", "libbox2d2", "libpng16-16", "libfreetype6"):
        check(found in names, f"Depends lacks {found} (dpkg-shlibdeps?): {fields.get('Depends')}")
    if python_module:
        bounds = [(op, v) for group in relations(fields["Depends"]) for name, op, v in group
                  if name == "python3" and op]
        check({op for op, _ in bounds} == {">=", "<<"},
              f"Depends gives python3 no bounds for the extension's ABI: {fields['Depends']}")


def check_contents(deb: Path, root: Path, python_module: bool) -> list[str]:
    """The package's files, listed and unpacked (dpkg-deb -x into root)."""
    listing = run(["dpkg-deb", "--contents", str(deb)], "dpkg-deb --contents").stdout
    paths = []
    for line in listing.splitlines():
        parts = line.split(None, 5)
        check(len(parts) == 6, f"cannot read the listing line '{line}'")
        owner, path = parts[1], parts[5].split(" -> ")[0]
        check(owner == "root/root", f"{path} is owned by {owner}, not root/root")
        check(path.startswith("./usr/") or path in ("./", "./usr/"), f"{path} is outside /usr")
        paths.append(path[2:].rstrip("/"))
    for path in paths:
        name = path.rsplit("/", 1)[-1]
        check("__pycache__" not in path and not name.endswith(".pyc"), f"byte code: {path}")
        check(not re.search(r"(^|/)(tests?|bench(mark)?s?)(/|$)|_tests?$|_bench(mark)?$|"
                            r"_fuzz$|^usr/bin/(?!tooluse$)", path),
              f"a test, benchmark or other program is packaged: {path}")
    expected = list(PACKAGE_FILES)
    if python_module:
        expected += [f"{SITE}/tooluse/{f}" for f in MODULE_FILES]
    missing = [p for p in expected if p not in paths]
    check(not missing, f"the package lacks {missing}")
    if python_module:
        check(any(re.fullmatch(rf"{SITE}/tooluse/_tooluse\.cpython-.*\.so", p) for p in paths),
              "the package lacks the extension _tooluse.cpython-*.so")
    else:
        check(not any(p.startswith(f"{SITE}/tooluse") for p in paths),
              "the Python module is packaged although this build did not make it")
    run(["dpkg-deb", "-x", str(deb), str(root)], "dpkg-deb -x")
    return paths


def installed_packages() -> dict[str, dict[str, str]]:
    """This machine's installed packages: name -> fields (the native architecture's
    entry, or the only one)."""
    fmt = "${Package}\\t${Architecture}\\t${db:Status-Abbrev}\\t${Version}\\t${Essential}\\t" \
          "${Priority}\\t${Depends}\\t${Pre-Depends}\\t${Provides}\\n"
    native = run(["dpkg", "--print-architecture"], "dpkg").stdout.strip()
    packages: dict[str, dict[str, str]] = {}
    for line in run(["dpkg-query", "-W", "-f", fmt], "dpkg-query -W").stdout.splitlines():
        name, arch, status, version, essential, priority, depends, pre, provides = \
            line.split("\t")
        if not status.startswith("ii"):
            continue
        if name in packages and arch != native:
            continue
        packages[name] = {"arch": arch, "version": version, "essential": essential,
                          "priority": priority, "depends": depends, "pre": pre,
                          "provides": provides}
    return packages


@functools.cache
def version_holds(have: str, op: str, version: str) -> bool:
    relation = {"<<": "lt", "<=": "le", "=": "eq", ">=": "ge", ">>": "gt"}[op]
    return subprocess.run(["dpkg", "--compare-versions", have, relation, version]).returncode == 0


def satisfied_by(alternative, packages, providers) -> str | None:
    name, op, version = alternative
    candidates = []
    if name in packages:
        candidates.append((name, packages[name]["version"]))
    for provider, provided in providers.get(name, []):
        candidates.append((provider, provided))
    for package, have in candidates:
        if not op:
            return package
        if have and version_holds(have, op, version):
            return package
    return None


def providers_of(packages) -> dict[str, list[tuple[str, str]]]:
    providers: dict[str, list[tuple[str, str]]] = {}
    for name, p in packages.items():
        for group in relations(p["provides"]):
            for provided, _, version in group:
                providers.setdefault(provided, []).append((name, version))
    return providers


def check_depends_installed(fields, packages, providers) -> None:
    unmet = [" | ".join(f"{n} ({o} {v})" if o else n for n, o, v in group)
             for group in relations(fields.get("Depends", ""))
             if not any(satisfied_by(a, packages, providers) for a in group)]
    check(not unmet, f"Depends not installed on this machine: {', '.join(unmet)} "
                     "(scripts/install-deps installs what tooluse needs)")


# --- part 1: unpacked, on this machine -----------------------------------------------

def check_man_page(root: Path, subcommands: list[str]) -> None:
    page = root / "usr/share/man/man1/tooluse.1.gz"
    source = gzip.decompress(page.read_bytes()).decode("ascii")
    check(source.startswith(".\\\"") or source.startswith(".TH"), "the man page is not roff")
    if shutil.which("groff") is None:
        log("NOT CHECKED: the man page's formatting (groff not found: scripts/install-deps "
            "installs man-db, which brings it)")
        return
    r = subprocess.run(["groff", "-man", "-ww", "-z", "-Tutf8"], input=source,
                       capture_output=True, text=True)
    check(r.returncode == 0 and not r.stderr.strip(), f"groff on the man page:\n{r.stderr}")
    if shutil.which("man") is None:
        log("NOT CHECKED: the man page as man shows it (man not found: scripts/install-deps "
            "installs man-db)")
        return
    text = run(["man", "-l", str(page)], "man -l",
               env={**os.environ, "MANWIDTH": "80", "PAGER": "cat"}).stdout
    text = re.sub(r".\x08", "", text)  # overstrike (bold, underline), if any
    for heading in ("NAME", "SYNOPSIS", "DESCRIPTION", "COMMANDS", "ENVIRONMENT", "FILES",
                    "EXIT STATUS"):
        check(re.search(rf"^{heading}$", text, re.M) is not None,
              f"the man page has no {heading} section")
    for sub in subcommands:
        check(re.search(rf"^   tooluse {sub}$", text, re.M) is not None,
              f"the man page does not document 'tooluse {sub}'")
    check("--iterations" in text and "--condition" in text, "the man page lacks run's options")


def subcommands_of(tool: Path) -> list[str]:
    out = run([str(tool), "--help"], "tooluse --help").stdout
    block = out.split("Subcommands:", 1)[1]
    return re.findall(r"^  (\S+)", block, re.M)


def check_unpacked(root: Path, work: Path, version: str, python_module: bool) -> None:
    env = {k: v for k, v in os.environ.items()
           if k not in ("TOOLUSE_ASSETS", "TOOLUSE_REPORT_PATH", "PYTHONPATH")}
    tool = root / "usr/bin/tooluse"
    r = run([str(tool), "--version"], "unpacked tooluse --version", env=env)
    check(r.stdout.strip() == f"tooluse {version}", f"tooluse --version: {r.stdout!r}")
    # A profile only the unpacked assets hold: found only if they are the ones read.
    profiles = root / "usr/share/tooluse/assets/profiles"
    shutil.copy(profiles / "paper.toml", profiles / "unpacked-only.toml")
    r = run([str(tool), "execute", "--profile", "unpacked-only"],
            "the unpacked tooluse with its own assets", env=env, input=MOTOR, cwd=work)
    check(len(r.stdout.strip().split(",")) == 25, f"execute printed {r.stdout!r}")
    (profiles / "unpacked-only.toml").unlink()
    check_man_page(root, subcommands_of(tool))
    if not python_module:
        log("NOT CHECKED: the Python module (this build did not make it)")
        return
    site = root / SITE
    env["PYTHONPATH"] = str(site)
    code = ("import sys, tooluse, tooluse.compare\n"
            "print(tooluse.__file__)\n"
            "print(tooluse.assets_dir())\n"
            "print(tooluse._tooluse.__file__)\n"
            "print(sys.modules['tooluse.compare']._report_code().__file__)\n"
            "print(tooluse.__version__)\n")
    r = run(["/usr/bin/python3", "-c", code], "/usr/bin/python3 -c 'import tooluse' "
            "(PYTHONPATH=the unpacked dist-packages)", env=env, cwd=work)
    init, assets, extension, report, module_version = r.stdout.split("\n")[:5]
    check(Path(init).resolve() == (site / "tooluse/__init__.py").resolve(),
          f"tooluse was imported from {init}, not the unpacked package")
    check(Path(extension).resolve().parent == (site / "tooluse").resolve(),
          f"the extension was loaded from {extension}")
    check(Path(assets).resolve() == (root / "usr/share/tooluse/assets").resolve(),
          f"the unpacked module reads the assets in {assets}, not the unpacked ones")
    check(Path(report).resolve().is_relative_to((root / "usr/share/tooluse/report").resolve()),
          f"the unpacked module runs the report's code in {report}")
    check(module_version == version, f"tooluse.__version__ is {module_version}")


# --- part 2: a clean root ------------------------------------------------------------

def closure(fields, packages, providers) -> tuple[set[str], set[str]]:
    """A minimal Debian (priority required, essential) and the package's Depends,
    with their Depends and Pre-Depends, recursively: (all packages, the base)."""
    base = {n for n, p in packages.items()
            if p["essential"] == "yes" or p["priority"] == "required"}
    wanted: set[str] = set()
    todo = [[(name, "", "")] for name in base] + relations(fields["Depends"]) + \
        relations(fields.get("Pre-Depends", ""))
    while todo:
        group = todo.pop()
        chosen = next(filter(None, (satisfied_by(a, packages, providers) for a in group)), None)
        check(chosen is not None, f"no installed package satisfies {group}")
        if chosen in wanted:
            continue
        wanted.add(chosen)
        todo += relations(packages[chosen]["depends"]) + relations(packages[chosen]["pre"])
    return wanted, base


def link_tree(lower: Path, names: set[str]) -> int:
    """The packages' files, as on this machine, as hard links under lower."""
    # The top-level links of merged /usr (/bin -> usr/bin, ...), which no
    # package lists.
    for top in Path("/").iterdir():
        if top.is_symlink() and not os.readlink(top).startswith("/"):
            os.symlink(os.readlink(top), lower / top.name)
    listed = run(["dpkg-query", "-L", *sorted(names)], "dpkg-query -L").stdout.splitlines()
    count = 0
    for path in listed:
        if not path.startswith("/") or path in ("/", "/.") or not os.path.lexists(path):
            continue  # not a path, or excluded on this machine (dpkg's path-exclude)
        # Where the entry really is on this machine (/lib/x -> /usr/lib/x): its
        # folders are real ones, so nothing below follows a link in lower.
        where = os.path.join(os.path.realpath(os.path.dirname(path)), os.path.basename(path))
        target = lower / where[1:]
        if os.path.lexists(target):
            continue
        parent = target.parent
        parent.mkdir(parents=True, exist_ok=True)
        check(os.path.realpath(parent).startswith(str(lower) + os.sep) or parent == lower,
              f"{parent} leads out of the root")  # never write into the machine's files
        if os.path.islink(where):
            os.symlink(os.readlink(where), target)
        elif os.path.isdir(where):
            target.mkdir()
            shutil.copystat(where, target)
        elif os.path.isfile(where):
            os.link(where, target)  # read-only: the root is an overlay on lower
            count += 1
    return count


def alternatives(lower: Path) -> None:
    """The alternatives this machine chose (libblas.so.3 for numpy, ...), where the
    file chosen is in the root: update-alternatives' links, which no package lists."""
    names = run(["update-alternatives", "--get-selections"], "update-alternatives").stdout
    for line in names.splitlines():
        name = line.split()[0]
        query = subprocess.run(["update-alternatives", "--query", name], capture_output=True,
                               text=True).stdout
        links = []
        m = re.search(r"^Link: (\S+)$", query, re.M)
        if m:
            links.append((name, m.group(1)))
        block = re.search(r"^Slaves:\n((?: .*\n)*)", query, re.M)
        if block:
            links += [tuple(s.split()) for s in block.group(1).splitlines()]
        for alternative, link in links:
            # link -> /etc/alternatives/<alternative> -> the file chosen
            chosen = Path("/etc/alternatives") / alternative
            if not (chosen.is_symlink() and Path(link).is_symlink()):
                continue
            if not os.path.lexists(lower / str(chosen.resolve())[1:]):
                continue  # the file chosen belongs to a package not in the root
            for path in (chosen, Path(link)):
                target = lower / str(path)[1:]
                if not os.path.lexists(target):
                    target.parent.mkdir(parents=True, exist_ok=True)
                    os.symlink(os.readlink(path), target)


def dpkg_database(lower: Path, names: set[str], packages) -> None:
    """That root's dpkg database: this machine's entries of its packages only."""
    admin = Path("/var/lib/dpkg")
    db = lower / "var/lib/dpkg"
    for sub in ("info", "updates", "triggers", "alternatives"):
        (db / sub).mkdir(parents=True, exist_ok=True)
    (db / "available").write_text("")
    if (admin / "arch").exists():
        shutil.copy(admin / "arch", db / "arch")
    entries = []
    for paragraph in (admin / "status").read_text().split("\n\n"):
        m = re.search(r"^Package: (\S+)$", paragraph, re.M)
        a = re.search(r"^Architecture: (\S+)$", paragraph, re.M)
        if m and m.group(1) in names and a and a.group(1) == packages[m.group(1)]["arch"] \
                and re.search(r"^Status: install ok installed$", paragraph, re.M):
            entries.append(paragraph.strip("\n"))
    (db / "status").write_text("\n\n".join(entries) + "\n\n")
    for name in names:
        for stem in (name, f"{name}:{packages[name]['arch']}"):
            for kind in ("list", "md5sums", "shlibs", "symbols", "triggers", "conffiles"):
                f = admin / "info" / f"{stem}.{kind}"
                if f.exists() and not (db / "info" / f.name).exists():
                    os.link(f, db / "info" / f.name)


INSIDE = r"""
set -u
fail() { echo "deb_package: clean root: FAILED: $*" >&2; exit 1; }
step() { what=$1; shift; echo "== $what"; "$@" || fail "$what (exit $?)"; }
cd /tmp/work
step "ldconfig (as libc-bin's trigger would)" ldconfig
step "dpkg -i tooluse.deb (its own dpkg, its own database)" dpkg -i /tmp/package/tooluse.deb
command -v tooluse >/dev/null || fail "no tooluse on PATH after dpkg -i"
[ "$(tooluse --version)" = "tooluse @VERSION@" ] || fail "tooluse --version: $(tooluse --version)"
echo "@MOTOR@" > moves.csv
step "tooluse execute" sh -c 'tooluse execute --profile cogsci2016 --final-state < moves.csv > s.csv'
[ "$(tr ',' '\n' < s.csv | wc -l)" -eq 35 ] || fail "execute printed: $(cat s.csv)"
step "tooluse run H1 (200 iterations)" tooluse run --condition H1 --iterations 200 --seed 1 --measure-every 100 --out run
[ -s run/exploration.csv ] || fail "no run/exploration.csv"
step "tooluse render (OSMesa, the font)" tooluse render --motor "$(cat moves.csv)" --snapshots 4 --size 64x64 --output scene.png
[ "$(head -c 4 scene.png | tail -c 3)" = PNG ] || fail "scene.png is not a PNG"
step "tooluse report (scipy, matplotlib)" tooluse report run --out report
[ -s report/report.md ] || fail "no report/report.md"
@PYTHON@
step "dpkg -r tooluse" dpkg -r tooluse
echo "== done"
"""

PYTHON_INSIDE = r"""
step "python3 -c 'import tooluse'" python3 -c '
import sys, numpy as np, tooluse, tooluse.compare
assert tooluse.__file__ == "/usr/lib/python3/dist-packages/tooluse/__init__.py", tooluse.__file__
assert tooluse.assets_dir() == "/usr/share/tooluse/assets", tooluse.assets_dir()
report = sys.modules["tooluse.compare"]._report_code().__file__
assert report.startswith("/usr/share/tooluse/report/tooluse_report/"), report
env = tooluse.Environment("cogsci2016", "box2d")
s, f = env.execute(np.zeros(12))
assert s.shape == (25,), s.shape
assert env.render(size=(32, 32)).shape == (32, 32, 3)
r = tooluse.run("H1", 200, seed=2, out="/tmp/work/py-run", measure_every=100)
assert len(r.exploration) > 0
print("tooluse", tooluse.__version__, "from", tooluse.__file__, "assets", tooluse.assets_dir())
'
"""

# Run in the new namespaces by this machine's sh: the overlay, /dev and /proc, then
# the chroot; exit 90 = the root could not be made here (not a failure of the package).
OUTSIDE = r"""
set -u
cant() { echo "deb_package: cannot make the clean root here: $*" >&2; exit 90; }
mount -t tmpfs tmpfs "$STATE" || cant "mount tmpfs"
mkdir "$STATE/upper" "$STATE/work"
mount -t overlay overlay -o "lowerdir=$LOWER,upperdir=$STATE/upper,workdir=$STATE/work" "$ROOT" \
  || cant "mount overlay (overlayfs)"
mount --rbind /dev "$ROOT/dev" || cant "bind /dev"
mount -t proc proc "$ROOT/proc" || cant "mount proc"
chroot "$ROOT" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/tmp/work LC_ALL=C.UTF-8 \
  XDG_CACHE_HOME=/tmp/work/cache MPLBACKEND=Agg /bin/sh /tmp/inside.sh
status=$?
echo "== upper"
cd "$STATE/upper" && find . -printf '%y %p\n'
exit $status
"""


def clean_root(deb: Path, fields, packages, providers, tmp: Path, version: str,
               python_module: bool, package_paths: list[str]) -> None:
    if os.geteuid() != 0:
        log("NOT CHECKED: the clean root (part 2) needs root: a chroot, mounts, and hard "
            "links to the machine's files")
        return
    if os.stat(tmp).st_dev != os.stat("/usr").st_dev:
        log(f"NOT CHECKED: the clean root (part 2): {tmp} is not on /usr's file system, "
            "so it cannot hold hard links to the packages' files")
        return
    if shutil.which("unshare") is None or shutil.which("chroot") is None:
        log("NOT CHECKED: the clean root (part 2): unshare or chroot not found")
        return
    names, base = closure(fields, packages, providers)
    lower, root, state = tmp / "lower", tmp / "root", tmp / "state"
    for d in (lower, root, state):
        d.mkdir()
    files = link_tree(lower, names)
    alternatives(lower)
    dpkg_database(lower, names, packages)
    for d, mode in (("tmp", 0o1777), ("proc", 0o555), ("dev", 0o755), ("tmp/work", 0o755),
                    ("tmp/package", 0o755)):
        (lower / d).mkdir(exist_ok=True)
        os.chmod(lower / d, mode)
    # Users and groups as base-passwd installs them on a new system.
    for table in ("passwd", "group"):
        master = lower / f"usr/share/base-passwd/{table}.master"
        check(master.exists(), f"{master} missing: base-passwd is not installed here?")
        shutil.copy(master, lower / "etc" / table)
    shutil.copy(deb, lower / "tmp/package/tooluse.deb")
    script = INSIDE.replace("@VERSION@", version).replace("@MOTOR@", MOTOR.strip()) \
        .replace("@PYTHON@", PYTHON_INSIDE if python_module else
                 'echo "(the Python module: not built)"')
    (lower / "tmp/inside.sh").write_text(script)
    log(f"clean root: {len(names)} packages ({len(base)} of a minimal Debian, "
        f"{len(names) - len(base)} for tooluse's Depends), {files} files linked")
    env = {**os.environ, "LOWER": str(lower), "ROOT": str(root), "STATE": str(state)}
    r = subprocess.run(["unshare", "--mount", "--pid", "--fork", "--kill-child",
                        "--propagation", "private", "/bin/sh", "-c", OUTSIDE],
                       env=env, capture_output=True, text=True, timeout=900)
    for d in (root / "proc", root / "dev", root, state):
        check(not os.path.ismount(d), f"{d} is still mounted after the namespace ended")
    out, _, upper = r.stdout.partition("== upper\n")
    print(out, end="")
    if r.returncode == 90 or (r.returncode != 0 and "== ldconfig" not in out):
        log("NOT CHECKED: the clean root (part 2): " +
            (r.stderr.strip().splitlines() or ["unshare failed"])[-1])
        return
    check(r.returncode == 0 and "== done" in out,
          f"in the clean root (exit {r.returncode}):\n{r.stderr[-4000:]}")
    leftovers(upper, lower, package_paths)


# What may change in a root when a package is installed, used and removed:
# dpkg's database and log, what the commands wrote (/tmp), the linker's cache.
CHANGES_ALLOWED = re.compile(r"^(var/lib/dpkg|var/log|var/cache/ldconfig|tmp)(/|$)|"
                             r"^etc/ld\.so\.cache$|(^|/)__pycache__(/|$)")


def leftovers(upper: str, lower: Path, package_paths: list[str]) -> None:
    """After dpkg -r: nothing of the package, nothing else changed (the overlay's
    upper layer holds every change)."""
    ours = {p for p in package_paths if p}
    bad = []
    for line in upper.splitlines():
        kind, path = line.split(" ", 1)
        path = path[2:] if path.startswith("./") else path.lstrip(".")
        if not path:
            continue
        if kind == "d" and (lower / path).is_dir() and not (lower / path).is_symlink():
            continue  # a folder of the root the overlay copied up to change its contents
        if path in ours or any(path.startswith(p + "/") for p in ours
                               if p.startswith(("usr/share/tooluse", f"{SITE}/tooluse"))):
            bad.append(f"left by the package: /{path} ({kind})")
        elif CHANGES_ALLOWED.search(path):
            continue
        else:
            bad.append(f"changed: /{path} ({'removed' if kind == 'c' else kind})")
    check(not bad, "after dpkg -r tooluse in the clean root:\n  " + "\n  ".join(bad[:40]))
    log("clean root: installed, ran, removed; nothing of it left behind")


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--cpack", required=True)
    parser.add_argument("--build", required=True, type=Path)
    parser.add_argument("--version", required=True)
    parser.add_argument("--python-module", required=True, choices=("yes", "no"))
    a = parser.parse_args()
    a.build = a.build.resolve()
    python_module = a.python_module == "yes"
    # The tool -> the Debian package holding it. cpack runs dpkg-shlibdeps (and
    # file, to find the binaries) for the Depends.
    tools = {a.cpack: "cmake", "dpkg": "dpkg", "dpkg-deb": "dpkg",
             "dpkg-shlibdeps": "dpkg-dev", "file": "file"}
    absent = [f"{Path(tool).name} (Debian's {package})" for tool, package in tools.items()
              if shutil.which(tool) is None]
    if absent:
        print(f"deb_package: skipped: {', '.join(absent)} not found "
              "(scripts/install-deps installs them)")
        return SKIP
    # On /usr's file system if it can be (hard links), else the usual temporary folder.
    where = next((d for d in (tempfile.gettempdir(), str(a.build))
                  if os.stat(d).st_dev == os.stat("/usr").st_dev), None)
    tmp = Path(tempfile.mkdtemp(prefix="tooluse-deb-", dir=where))
    try:
        deb = make_package(a.cpack, a.build, tmp / "cpack")
        log(f"cpack made {deb.name} ({deb.stat().st_size / 1e6:.1f} MB)")
        fields = control_fields(deb)
        check_control(fields, a.version, python_module)
        log(f"Depends: {fields['Depends']}")
        unpacked = tmp / "unpacked"
        paths = check_contents(deb, unpacked, python_module)
        packages = installed_packages()
        providers = providers_of(packages)
        check_depends_installed(fields, packages, providers)
        work = tmp / "work"
        work.mkdir()
        check_unpacked(unpacked, work, a.version, python_module)
        log(f"unpacked: {len(paths)} entries; the command, its man page and the module "
            "work from there with their own assets")
        clean_root(deb, fields, packages, providers, tmp, a.version, python_module, paths)
    except Failure as e:
        print(f"deb_package: FAILED: {e}", file=sys.stderr)
        return 1
    finally:
        mounted = [d for d in (tmp / "root", tmp / "root/dev", tmp / "root/proc", tmp / "state")
                   if os.path.ismount(d)]
        if mounted:  # never remove through a mount
            print(f"deb_package: left {tmp}: {mounted} still mounted", file=sys.stderr)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    log("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
