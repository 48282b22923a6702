# SPDX-License-Identifier: MIT
"""Shared helpers of the hardening tests (tests/hardening/test_*.py): each test script runs the
real binaries on hostile or faulty inputs and asserts what docs/reliability.md promises:

  * the documented exit status and exactly one line on stderr, `an-<tool>: error: ...`,
  * no output file and no temporary left, neither beside the outputs nor in $TMPDIR,
  * no child process that outlives the tool.

Every run gets a fresh working folder and a fresh $TMPDIR, and a tag in its environment
(AUTONAV_HARDENING_TAG) by which any process it left behind is found in /proc.

A script is `test_X.py BIN_DIR`; it exits 0 when every case passes and prints one line per case.
"""

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass

sys.dont_write_bytecode = True

BIN = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else ""
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(SOURCE, "tests", "data")

_failures = []
_cases = 0


@dataclass
class Result:
    code: int
    out: str
    err: str
    seconds: float
    cwd: str
    tmpdir: str
    tag: str


class Sandbox:
    """A fresh working folder and $TMPDIR, removed at the end unless a case failed."""

    def __init__(self, name):
        self.root = tempfile.mkdtemp(prefix="autonav-hardening-" + re.sub(r"\W", "_", name) + "-")
        self.cwd = os.path.join(self.root, "work")
        self.tmpdir = os.path.join(self.root, "tmp")
        os.makedirs(self.cwd)
        os.makedirs(self.tmpdir)

    def path(self, name):
        return os.path.join(self.cwd, name)

    def copy(self, source, name=None):
        """Copies a file (relative to tests/data unless absolute) into the working folder."""
        src = source if os.path.isabs(source) else os.path.join(DATA, source)
        dst = self.path(name or os.path.basename(src))
        shutil.copyfile(src, dst)
        return dst

    def write(self, name, text, mode="w"):
        with open(self.path(name), mode) as f:
            f.write(text)
        return self.path(name)

    def files(self):
        """Every file in the working folder and $TMPDIR, relative to the sandbox root."""
        found = []
        for top in (self.cwd, self.tmpdir):
            for d, _, names in os.walk(top):
                for n in names:
                    found.append(os.path.relpath(os.path.join(d, n), self.root))
        return sorted(found)

    def remove(self):
        shutil.rmtree(self.root, ignore_errors=True)


def tool(name):
    return os.path.join(BIN, name)


def start(box, argv, stdin=None, env=None):
    """Starts argv[0] (an an-* name or a path) in the sandbox; returns (Popen, tag)."""
    tag = uuid.uuid4().hex
    e = dict(os.environ)
    e.update({"TMPDIR": box.tmpdir, "AUTONAV_HARDENING_TAG": tag, "LC_ALL": "C"})
    if env:
        e.update(env)
    argv = [tool(argv[0]) if argv[0].startswith("an-") else argv[0]] + list(argv[1:])
    p = subprocess.Popen(argv, cwd=box.cwd, env=e, stdin=subprocess.PIPE if stdin is not None
                         else subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return p, tag


def run(box, argv, stdin=None, env=None, timeout=120):
    """Runs to the end (killing it after `timeout` s, which is then exit status -9)."""
    t0 = time.monotonic()
    p, tag = start(box, argv, stdin, env)
    try:
        out, err = p.communicate(stdin.encode() if isinstance(stdin, str) else stdin,
                                 timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    return Result(p.returncode, out.decode(errors="replace"), err.decode(errors="replace"),
                  time.monotonic() - t0, box.cwd, box.tmpdir, tag)


def interrupt(box, argv, after, sig=signal.SIGTERM, stdin=None, timeout=30, temporaries=False):
    """Starts argv, sends `sig` to its PID after `after` s, and waits for it to end. With
    `temporaries`, the delay counts from when an output's temporary (NAME.tmp.*) appears in the
    working folder (10 s at most): on a loaded machine a bare delay could land before the run had
    made any."""
    t0 = time.monotonic()
    p, tag = start(box, argv, stdin)
    deadline = time.monotonic() + (10 if temporaries else 0)
    while time.monotonic() < deadline and p.poll() is None and \
            not any(".tmp." in n for n in os.listdir(box.cwd)):
        time.sleep(0.02)
    time.sleep(after)
    p.send_signal(sig)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    return Result(p.returncode, out.decode(errors="replace"), err.decode(errors="replace"),
                  time.monotonic() - t0, box.cwd, box.tmpdir, tag)


def survivors(tag, wait=2.0):
    """PIDs of processes still alive whose environment carries `tag` (after up to `wait` s)."""
    deadline = time.monotonic() + wait
    while True:
        found = []
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open("/proc/%s/environ" % pid, "rb") as f:
                    if ("AUTONAV_HARDENING_TAG=" + tag).encode() in f.read():
                        with open("/proc/%s/stat" % pid) as s:
                            if s.read().split(") ")[-1].startswith("Z"):
                                continue  # a zombie holds nothing
                        found.append(int(pid))
            except OSError:
                continue
        if not found or time.monotonic() >= deadline:
            for pid in found:  # do not leave them running after the test
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
            return found
        time.sleep(0.1)


def check(name, ok, detail=""):
    global _cases
    _cases += 1
    print(("ok    " if ok else "FAIL  ") + name + ("" if ok else ": " + detail))
    if not ok:
        _failures.append(name)
    return ok


def expect_error(name, r, code, message, keep=()):
    """The run ended with `code` and one stderr line `an-X: error: ...` matching `message` (a
    regex searched in the line); nothing but `keep` (names relative to the working folder) was
    left in the sandbox, and no process survived."""
    lines = [l for l in r.err.splitlines() if l.strip()]
    problems = []
    if r.code != code:
        problems.append("exit %s, expected %s" % (r.code, code))
    if len(lines) != 1 or not re.match(r"an-[a-z]+: error: ", lines[0]):
        problems.append("stderr is not one error line: %r" % r.err[-600:])
    elif not re.search(message, lines[0]):
        problems.append("message %r does not match %r" % (lines[0], message))
    problems += leftovers(r, keep)
    alive = survivors(r.tag)
    if alive:
        problems.append("processes survived: %s" % alive)
    return check(name, not problems, "; ".join(problems))


def leftovers(r, keep=()):
    """Files in the sandbox that the run created (beyond `keep` and the inputs, which are the
    files present before: pass them in `keep` too)."""
    root = os.path.dirname(r.cwd)
    extra = []
    for top in (r.cwd, r.tmpdir):
        for d, _, names in os.walk(top):
            for n in names:
                rel = os.path.relpath(os.path.join(d, n), r.cwd)
                if rel not in keep:
                    extra.append(os.path.relpath(os.path.join(d, n), root))
    return ["left behind: %s" % " ".join(sorted(extra))] if extra else []


def inputs(box):
    """The names in the working folder now (the inputs of a case), for `keep`."""
    return tuple(os.path.relpath(os.path.join(d, n), box.cwd)
                 for d, _, names in os.walk(box.cwd) for n in names)


def finish():
    print("%d cases, %d failed" % (_cases, len(_failures)))
    sys.exit(1 if _failures else 0)
