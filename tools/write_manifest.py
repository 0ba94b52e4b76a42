#!/usr/bin/env python3
"""Write a run's manifest: what a result on a cluster needs to be traced back.

    write_manifest.py --out PREFIX.manifest.json --params FILE --sample FILE
                      --lammps-version N [--key value ...]

The scene decks call it (shell) before their run.  It records the project's version and
commit (from the git checkout the tools are in, or from the BUILD_INFO file that
`cmake --install` puts next to an installed copy), the LAMMPS version the deck runs on,
the SHA-256 of the parameter file and of the sample, the sample's seed (from its header,
as tools/make_sample.py writes it), and every further --key value pair (the deck's
numerics: mscale, dt, dtfrac, load, loading, ...) as given.  A path may be given as
env:NAME[suffix] (asphalt_io.path_arg: how the decks pass paths that may hold spaces).
"""
import argparse
import datetime
import hashlib
import json
import os
import re
import socket
import subprocess
import sys

import asphalt_io

HERE = os.path.dirname(os.path.abspath(__file__))


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def project_revision():
    """(version, commit, dirty) of the tools' checkout, or of the installed build."""
    info = os.path.join(HERE, "..", "BUILD_INFO")      # <prefix>/share/asphalt-dem/BUILD_INFO
    root = os.path.join(HERE, "..")
    try:
        if not os.path.exists(os.path.join(root, ".git")):   # not a clone (nor one we sit inside)
            raise OSError
        commit = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip() != ""
        m = re.search(r"project\(asphalt_dem VERSION ([0-9.]+)", open(os.path.join(root, "CMakeLists.txt")).read())
        return {"commit": commit, "dirty": dirty, "version": m.group(1) if m else "unknown",
                "source": "git checkout"}
    except (OSError, subprocess.CalledProcessError):
        pass
    if os.path.exists(info):
        with open(info) as f:
            kv = dict(line.strip().split("=", 1) for line in f if "=" in line)
        return {"commit": kv.get("commit", "unknown"), "dirty": kv.get("dirty") == "1",
                "version": kv.get("version", "unknown"), "source": "installed BUILD_INFO"}
    return {"commit": "unknown", "dirty": None, "source": "neither a git checkout nor BUILD_INFO"}


def sample_seed(path):
    """The seed in the sample's header line (make_sample.py: '... seed N ...')."""
    with open(path, errors="replace") as f:
        head = f.readline()
    m = re.search(r"\bseed[ =]+(\d+)", head)
    return int(m.group(1)) if m else None


def value(text):
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, type=asphalt_io.path_arg)
    ap.add_argument("--params", required=True, type=asphalt_io.path_arg)
    ap.add_argument("--sample", required=True, type=asphalt_io.path_arg)
    ap.add_argument("--lammps-version", required=True, type=int)
    args, rest = ap.parse_known_args()
    if len(rest) % 2 or any(not k.startswith("--") for k in rest[::2]):
        sys.exit(f"write_manifest: further arguments must be --key value pairs, got {rest}")
    for path, what in ((args.params, "parameter file"), (args.sample, "sample")):
        if not os.path.isfile(path):
            sys.exit(f"write_manifest: the {what} {path} does not exist")
    outdir = os.path.dirname(os.path.abspath(args.out))
    if not os.path.isdir(outdir):
        sys.exit(f"write_manifest: the output folder {outdir} does not exist")
    manifest = {
        "project": dict(project_revision(), name="asphalt-dem"),
        "lammps_version": args.lammps_version,
        "parameter_file": {"path": os.path.abspath(args.params), "sha256": sha256(args.params)},
        "sample": {"path": os.path.abspath(args.sample), "sha256": sha256(args.sample),
                   "seed": sample_seed(args.sample)},
        "numerics": {k[2:]: value(v) for k, v in zip(rest[::2], rest[1::2])},
        "host": socket.gethostname(),
        "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
    with open(args.out, "w") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
