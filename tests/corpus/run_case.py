#!/usr/bin/env python3
"""Runs the real radlab binary on one corpus file and checks the outcome expected.tsv gives.

usage: run_case.py RADLAB OUT_DIR CORPUS_DIR FILE COMMAND

Each line of CORPUS_DIR/expected.tsv is FILE, COMMAND, OUTCOME and a message FRAGMENT,
tab-separated. COMMAND is how the file is exercised: solve (raycast form factors, a few steps), albedo,
radiosity, raytrace or pathtrace (a tiny render). OUTCOME is
  error    exit 1, and stderr is exactly one line: "error: FILE: ..." containing FRAGMENT
  warning  exit 0, a "warning: FILE: ..." line containing FRAGMENT, no error line
  ok       exit 0, nothing on stderr
Whatever the outcome, a signal, a sanitizer report or a hang (ctest's timeout) fails the case;
a solve report must hold finite numbers only.
"""

import json
import math
import os
import subprocess
import sys


def command_line(radlab, out_dir, path, command):
    stem = os.path.join(out_dir, os.path.basename(path) + "." + command)
    quick = ["--form-factors", "raycast", "--shadow-rays", "4", "--steps", "20"]
    if command == "solve":
        return [radlab, "solve", path, "--report", stem + ".json"] + quick
    if command in ("albedo", "radiosity", "raytrace", "pathtrace"):
        extra = quick if command in ("radiosity", "raytrace") else []
        return [radlab, "render", path, "-o", stem + ".png", "--mode", command,
                "--size", "16x16"] + extra
    raise SystemExit("unknown command " + command)


def all_finite(value):
    if isinstance(value, float):
        return math.isfinite(value)
    if value is None:  # nlohmann writes NaN and infinities as null
        return False
    if isinstance(value, list):
        return all(all_finite(v) for v in value)
    if isinstance(value, dict):
        return all(all_finite(v) for v in value.values())
    return True


def expectation(manifest, name, command):
    with open(manifest, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            fields = line.rstrip("\n").split("\t")
            if fields[:2] == [name, command]:
                return fields[2], (fields[3] if len(fields) > 3 else "")
    return None


def main():
    if len(sys.argv) != 6:
        raise SystemExit(__doc__)
    radlab, out_dir, corpus, name, command = sys.argv[1:6]
    expected = expectation(os.path.join(corpus, "expected.tsv"), name, command)
    if expected is None:
        raise SystemExit("%s %s is not in expected.tsv" % (name, command))
    outcome, fragment = expected
    path = os.path.join(corpus, name)
    os.makedirs(out_dir, exist_ok=True)
    argv = command_line(radlab, out_dir, path, command)
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # headless commands must never need one
    env.pop("WAYLAND_DISPLAY", None)
    # Under the sanitizer build LeakSanitizer would list the Mesa suppressions it used on
    # stderr; only findings matter (and fail the case).
    env["LSAN_OPTIONS"] = ":".join(filter(None, [env.get("LSAN_OPTIONS"), "print_suppressions=0"]))
    run = subprocess.run(argv, capture_output=True, text=True, errors="replace", env=env)
    lines = run.stderr.splitlines()
    problems = []
    if run.returncode < 0:
        problems.append("killed by signal %d" % -run.returncode)
    if any("Sanitizer" in line or "runtime error:" in line for line in lines):
        problems.append("sanitizer report")
    errors = [l for l in lines if l.startswith("error: ")]
    warnings = [l for l in lines if l.startswith("warning: ")]
    if outcome == "error":
        if run.returncode != 1:
            problems.append("exit code %d, expected 1" % run.returncode)
        if len(lines) != 1 or len(errors) != 1:
            problems.append("stderr is %d lines, expected exactly one 'error: ' line" % len(lines))
        elif not errors[0].startswith("error: %s: " % path):
            problems.append("the error does not start with 'error: %s: '" % path)
        elif fragment not in errors[0]:
            problems.append("the error does not contain %r" % fragment)
    elif outcome in ("warning", "ok"):
        if run.returncode != 0:
            problems.append("exit code %d, expected 0" % run.returncode)
        if errors:
            problems.append("an error line")
        if outcome == "ok" and warnings:
            problems.append("warnings, expected none")
        if outcome == "warning" and not any(
                l.startswith("warning: %s: " % path) and fragment in l for l in warnings):
            problems.append("no 'warning: %s: ' line containing %r" % (path, fragment))
        other = [l for l in lines if not l.startswith("warning: ")]
        if other:
            problems.append("stderr lines that are not warnings")
        report = argv[4] if command == "solve" else None
        if run.returncode == 0 and report:
            with open(report) as f:
                report = json.load(f)
                # Only the numbers: "hemicube_res" is null on purpose without hemicubes.
                numbers = [report.get(k) for k in ("power", "surfaces", "unshot_fraction")]
                if not all_finite(numbers):
                    problems.append("the report holds a non-finite number")
    else:
        raise SystemExit("unknown outcome " + outcome)
    if problems:
        print("FAIL %s (%s, expected %s %r): %s" % (path, command, outcome, fragment,
                                                    "; ".join(problems)))
        print("command: " + " ".join(argv))
        print("exit code: %d\nstderr:\n%s" % (run.returncode, run.stderr[-4000:]))
        return 1
    print("ok %s (%s): %s" % (os.path.basename(path), command, (lines or ["(silent)"])[0][:200]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
