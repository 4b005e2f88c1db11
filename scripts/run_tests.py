"""Run every test of the project: the plunit suites, then pytest.

Prints one closing line ``N passed, N failed`` that sums both and exits non-zero when
any test failed or a runner could not run.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PLUNIT_LINE = re.compile(r"^plunit: (\d+) passed, (\d+) failed$", re.M)


def run_plunit(swipl: str) -> tuple[int, int]:
    """Run tests/prolog/run_all.pl and read its summary line."""
    proc = subprocess.run([swipl, str(ROOT / "tests/prolog/run_all.pl")],
                          cwd=ROOT, capture_output=True, text=True)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    match = PLUNIT_LINE.search(proc.stdout)
    if match is None:
        return 0, 1
    return int(match.group(1)), int(match.group(2))


def workers(extra: list[str]) -> list[str]:
    """pytest-xdist's worker count: one per core, at most four (each runs its own
    SWI-Prolog and PyBullet; the activity tests are long and independent), unless the
    caller chose (-n, -p no:xdist). Idle workers take tests queued for busy ones
    (worksteal), so that one long activity test does not hold back the tests after it."""
    if any(a == "-n" or a.startswith(("-n", "--numprocesses")) or "xdist" in a for a in extra):
        return []
    return ["-n", str(max(1, min(4, os.cpu_count() or 1))), "--dist", "worksteal"]


def run_pytest(extra: list[str]) -> tuple[int, int]:
    """Run pytest with a JUnit report and count its outcomes."""
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "pytest.xml"
        proc = subprocess.run([sys.executable, "-m", "pytest", "-q", *workers(extra), f"--junitxml={report}",
                               *extra], cwd=ROOT)
        if not report.exists():
            return 0, 1
        suite = ET.parse(report).getroot()
        suite = suite if suite.tag == "testsuite" else suite.find("testsuite")
        total = int(suite.get("tests", 0))
        failed = int(suite.get("failures", 0)) + int(suite.get("errors", 0))
        skipped = int(suite.get("skipped", 0))
        if proc.returncode not in (0, 1, 5):
            failed = max(failed, 1)
        return total - failed - skipped, failed


def main() -> int:
    swipl = (ROOT / ".deps/swipl.path").read_text().strip()
    p_pass, p_fail = run_plunit(swipl)
    y_pass, y_fail = run_pytest(sys.argv[1:])
    passed, failed = p_pass + y_pass, p_fail + y_fail
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    os.chdir(ROOT)
    sys.exit(main())
