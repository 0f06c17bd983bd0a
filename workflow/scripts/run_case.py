"""One case of a cohort: finds what the case holds, runs `rapid-anatomy scene` on it, and writes
OUT/status.json with how it went (built, partial or failed, and why). Always exits 0, so that a
failed case is a record in the cohort, not the end of it."""
import argparse
import json
import shlex
import subprocess
import sys
import time
from pathlib import Path

IMAGES = (".nii.gz", ".nii", ".nrrd", ".mha", ".mhd")
LABEL_WORDS = ("label", "seg", "mask")


def is_rtstruct(path):
    try:
        with open(path, "rb") as f:
            head = f.read(1 << 16)
    except OSError:
        return False
    return head[128:132] == b"DICM" and b"RTSTRUCT" in head


def is_dicom(path):
    try:
        with open(path, "rb") as f:
            f.seek(128)
            return f.read(4) == b"DICM"
    except OSError:
        return False


def image(path):
    return path.name.lower().endswith(IMAGES)


def arguments(source):
    """The scene's source options for a case, or a reason it has none."""
    if source.is_file():
        if source.name.lower().endswith(".dcm"):
            return ["--rtstruct", str(source)], None
        return ["--labels", str(source)], None
    files = sorted(p for p in source.rglob("*") if p.is_file())
    rtstructs = [p for p in files if is_rtstruct(p)]
    labels = [p for p in files if image(p) and any(w in p.name.lower() for w in LABEL_WORDS)]
    cts = [p for p in files if image(p) and p not in labels]
    series = sorted({p.parent for p in files if is_dicom(p) and p not in rtstructs})
    if labels:
        args = ["--labels", str(labels[0])]
    elif rtstructs:
        args = ["--rtstruct", str(rtstructs[0])]
    else:
        return None, "no label map (a file named *label*, *seg* or *mask*) or RT Structure Set in the folder"
    if cts:
        args += ["--ct", str(cts[0])]
    elif series:
        args += ["--ct", str(series[0])]
    return args, None


def main():
    parser = argparse.ArgumentParser()
    for option in ("--ra", "--case", "--source", "--out", "--names", "--options"):
        parser.add_argument(option, default="")
    parser.add_argument("--threads", type=int, default=1)
    a = parser.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    status = {"case": a.case, "source": a.source}
    source_args, reason = arguments(Path(a.source))
    started = time.monotonic()
    if source_args is None:
        status.update(status="failed", exit_status=None, reason=reason)
    else:
        command = [a.ra, "scene", *source_args, "--output", str(out), "--jobs", str(a.threads)]
        if a.names:
            command += ["--names", a.names]
        command += shlex.split(a.options)
        status["command"] = command
        run = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        sys.stderr.write(run.stderr)
        errors = [l for l in run.stderr.splitlines() if l.startswith("rapid-anatomy: error: ")]
        status["exit_status"] = run.returncode
        if run.returncode == 0:
            status["status"] = "built"
        elif run.returncode == 3:
            status["status"] = "partial"
            status["reason"] = "; ".join(l[len("rapid-anatomy: error: "):] for l in errors)
        else:
            status["status"] = "failed"
            status["reason"] = errors[-1][len("rapid-anatomy: error: "):] if errors else (
                run.stderr.strip().splitlines() or ["exit status %d" % run.returncode])[-1]
    status["seconds"] = round(time.monotonic() - started, 3)
    (out / "status.json").write_text(json.dumps(status, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
