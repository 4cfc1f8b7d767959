#!/usr/bin/env python3
"""Runs `scripts/validate --quick` on a few cases into a fresh folder and checks its report:
every selected case present, every figure with its reference, tolerance and verdict, each verdict
the one its figure and tolerance give (judged here again, independently of the script), the plots
that the Markdown names written and inlined in the HTML page; then runs it again and checks that
it resumes: no run is rerun and no run's outputs are rewritten. Exits 1 on the first failure."""
import argparse
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path


def fail(message):
    print(f"check_report: FAIL: {message}")
    sys.exit(1)


def verdict(figure):
    """PASS or FAIL of a figure, from the kinds of tests/support/validation_record.hpp."""
    value, reference, tolerance = figure["value"], figure["reference"], figure["tolerance"]
    if figure["kind"] == "relative":
        return "PASS" if abs(value / reference - 1.0) <= tolerance else "FAIL"
    if figure["kind"] == "maximum":
        return "PASS" if value <= reference else "FAIL"
    if figure["kind"] == "minimum":
        return "PASS" if value >= reference else "FAIL"
    fail(f"unknown kind {figure['kind']!r}")


def validate(args, cases):
    command = [args.python, args.validate, "--quick", "--cases", ",".join(cases), "--jobs", "2",
               "--out", str(args.out), "--build-dir", args.build_dir]
    proc = subprocess.run(command, capture_output=True, text=True)
    print(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        fail(f"{' '.join(command)} exited {proc.returncode}")
    return proc.stdout


def main():
    parser = argparse.ArgumentParser()
    for name in ("--python", "--validate", "--build-dir", "--out", "--cases"):
        parser.add_argument(name, required=True)
    args = parser.parse_args()
    args.out = Path(args.out)
    cases = args.cases.split(",")
    shutil.rmtree(args.out, ignore_errors=True)

    first = validate(args, cases)
    report = json.loads((args.out / "report.json").read_text())
    if report["mode"] != "quick":
        fail(f"mode {report['mode']}, not quick")
    if sorted(report["cases"]) != sorted(cases):
        fail(f"cases {sorted(report['cases'])}, selected {sorted(cases)}")
    markdown = (args.out / "report.md").read_text()
    page = (args.out / "report.html").read_text()
    for case_id, case in report["cases"].items():
        if f"## {case_id}." not in markdown or f"<h2>{case_id}." not in page:
            fail(f"case {case_id} has no section in report.md or report.html")
        if not case["figures"]:
            fail(f"case {case_id} has no figure")
        for f in case["figures"]:
            for key in ("figure", "formulation", "value", "reference", "tolerance", "kind",
                        "verdict", "error_text", "tolerance_text", "run"):
                if key not in f:
                    fail(f"{case_id} figure {f.get('figure')} has no {key}")
            if f["verdict"] != verdict(f):
                fail(f"{case_id} {f['run']} {f['figure']}: verdict {f['verdict']}, "
                     f"the figure gives {verdict(f)}")
            row = f"| {f['run']} | {f['formulation']} | {f['figure']} |"
            if not any(line.startswith(row) and f"**{f['verdict']}**" in line
                       for line in markdown.splitlines()):
                fail(f"report.md has no row {row} with its verdict")
        expected = "PASS" if all(f["verdict"] == "PASS" for f in case["figures"]) else "FAIL"
        if case["verdict"] != expected:
            fail(f"case {case_id} verdict {case['verdict']}, its figures give {expected}")
        for name, run in case["runs"].items():
            if run["returncode"] != 0:
                fail(f"{case_id} {name} exited {run['returncode']}")
            if not run["wall_s"] > 0:
                fail(f"{case_id} {name} has no wall time")
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", markdown)
    if not images:
        fail("report.md has no plot")
    for image in images:
        if not (args.out / image).is_file():
            fail(f"report.md names {image}, which is not there")
    if page.count("src='data:image/png;base64,") != len(images):
        fail("report.html does not inline every plot of report.md")
    if re.search(r"<img[^>]*src='(?!data:)", page):
        fail("report.html refers to an image outside the page")

    metas = sorted(args.out.glob("runs/*/*/meta.json"))
    if not metas:
        fail("no run folder with meta.json")
    before = {m: m.stat().st_mtime_ns for m in metas}
    ran = len(re.findall(r": ran in ", first))
    second = validate(args, cases)
    if re.search(r": ran in ", second):
        fail("the second run reran a run that was complete")
    if len(re.findall(r": complete, not rerun", second)) != ran:
        fail(f"the second run resumed {second.count('complete, not rerun')} runs of {ran}")
    if {m: m.stat().st_mtime_ns for m in metas} != before:
        fail("the second run rewrote a run's meta.json")
    print(f"check_report: PASS ({len(cases)} cases, "
          f"{sum(len(c['figures']) for c in report['cases'].values())} figures, {ran} runs)")


if __name__ == "__main__":
    main()
