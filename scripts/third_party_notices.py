"""Writes NOTICE: the licences of the shared libraries objsearch's Python
module loads that a wheel bundles (auditwheel copies every library outside
the manylinux policy's own: glibc, libstdc++, libgcc_s, ...), each copied
from its Debian package's copyright file, so the notice says what the
libraries' authors say, not our summary of it.

    python scripts/third_party_notices.py [path/to/_core*.so] [-o NOTICE]
"""
from __future__ import annotations

import argparse
import pathlib
import subprocess
import sys

# Provided by the system under every manylinux policy: never bundled.
SYSTEM = ("libc.so", "libm.so", "libpthread.so", "libdl.so", "librt.so", "libstdc++.so", "libgcc_s.so",
          "ld-linux", "linux-vdso")


def bundled_libraries(module: pathlib.Path) -> list[tuple[str, pathlib.Path]]:
    """(soname, resolved path) of every library the module loads, the system's left out."""
    out = subprocess.run(["ldd", str(module)], capture_output=True, text=True, check=True).stdout
    libs = []
    for line in out.splitlines():
        if "not found" in line:
            raise SystemExit(f"third_party_notices: {module}: ldd cannot resolve {line.split()[0]}")
        parts = line.split()
        if "=>" not in parts or not parts[parts.index("=>") + 1].startswith("/"):
            continue
        name, path = parts[0], pathlib.Path(parts[parts.index("=>") + 1]).resolve()
        if not name.startswith(SYSTEM):
            libs.append((name, path))
    return sorted(libs)


def debian_package(path: pathlib.Path) -> str:
    # Merged /usr: dpkg may know the file under /lib or under /usr/lib.
    text = str(path)
    other = text[len("/usr"):] if text.startswith("/usr/") else "/usr" + text
    for candidate in (text, other):
        r = subprocess.run(["dpkg", "-S", candidate], capture_output=True, text=True)
        if r.returncode == 0:
            return r.stdout.split(":", 1)[0].strip()
    raise SystemExit(f"third_party_notices: {path}: no Debian package owns it")


def package_version(package: str) -> str:
    return subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], capture_output=True, text=True,
                          check=True).stdout


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("module", nargs="?", help="the built _core module (default: the installed objsearch's)")
    ap.add_argument("-o", "--output", default="NOTICE")
    args = ap.parse_args()
    if args.module:
        module = pathlib.Path(args.module)
    else:
        import objsearch._core
        module = pathlib.Path(objsearch._core.__file__)
    by_package: dict[str, list[str]] = {}
    for soname, path in bundled_libraries(module):
        by_package.setdefault(debian_package(path), []).append(soname)
    parts = ["objsearch: third-party notices", "",
             "objsearch itself is under the BSD 3-Clause licence (LICENSE). A wheel of it bundles the shared",
             "libraries below, each under its own licence; the text after each name is its Debian package's",
             "copyright file, copied unchanged (written by scripts/third_party_notices.py).", ""]
    # Packages whose copyright files are identical (Boost's: 2 MB each) share one copy.
    texts: dict[str, list[str]] = {}
    for package in sorted(by_package):
        copyright_file = pathlib.Path("/usr/share/doc") / package / "copyright"
        if not copyright_file.is_file():
            raise SystemExit(f"third_party_notices: {copyright_file}: missing (package {package})")
        texts.setdefault(copyright_file.read_text(errors="replace").rstrip(), []).append(package)
    for text, packages in texts.items():
        parts.append("=" * 78)
        parts += [f"{', '.join(by_package[p])}: Debian package {p} {package_version(p)}" for p in packages]
        parts += ["=" * 78, text, ""]
    pathlib.Path(args.output).write_text("\n".join(parts) + "\n")
    print(f"{args.output}: {len(by_package)} packages, {sum(map(len, by_package.values()))} libraries")
    return 0


if __name__ == "__main__":
    sys.exit(main())
