#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Damaged recordings through the whole CLI, as a user meets them.

A simulated voyage (sensors, truth, 1 s chunks) is damaged the ways a power
cut or a bad SD card damages a file, and `info`, `replay`, `replay --report`
and `frames` are run on each copy. Each must read what is readable, say what
it lost, and exit 0 (clean), 1 (damaged) or 2 (nothing readable); never
crash, never call a damaged file complete.

  usage: damage_check.py "EMULATOR BRIDGEBOX" SOURCE_DIR WORKDIR [CUTS]

CUTS: how many truncation points (20; the QEMU build takes 6, every kind of
cut is among them, each command is 20x slower there).
"""
import os
import re
import shlex
import shutil
import struct
import subprocess
import sys

bb = shlex.split(sys.argv[1])
src, work = sys.argv[2], sys.argv[3]
n_cuts = int(sys.argv[4]) if len(sys.argv) > 4 else 20
MAGIC = b"\x89MCAP0\r\n"
failures = []


def run(*args, timeout=600):
    p = subprocess.run(bb + list(args), capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def records(data):
    """(offset, opcode, length) of the top-level records of a clean file."""
    out, pos = [], len(MAGIC)
    while pos + 9 <= len(data) - len(MAGIC):
        op = data[pos]
        (n,) = struct.unpack_from("<Q", data, pos + 1)
        out.append((pos, op, n))
        pos += 9 + n
    return out


def messages_of(stdout):
    m = re.search(r"^messages: (\d+)", stdout, re.M)
    return int(m.group(1)) if m else -1


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
clean = os.path.join(work, "clean.mcap")
rc, out, err = run("sim", os.path.join(src, "config/scenarios/sample-voyage.yaml"), "--out", clean,
                   "--no-frames", "--duration", "12")
check(rc == 0, "sim: rc %d %s" % (rc, err[-400:]))
data = open(clean, "rb").read()
recs = records(data)
chunks = [r for r in recs if r[1] == 0x06]
check(len(chunks) >= 8, "the test file has %d chunks, want >= 8" % len(chunks))

rc, out, err = run("replay", clean)
check(rc == 0 and "(complete)" in out and "damage:" not in out, "clean replay: rc %d\n%s%s" % (rc, out, err))
total = messages_of(out)
check(total > 1000, "clean replay: %d messages" % total)
fixes = re.search(r"(\d+) GNSS fixes \((\d+) fused", out)
check(fixes and int(fixes.group(2)) > 0, "clean replay fuses GNSS fixes:\n" + out)


def damaged(name, blob, want_rc=(1,), min_messages=0, commands=("info", "replay", "report")):
    path = os.path.join(work, name + ".mcap")
    open(path, "wb").write(blob)
    res = {}
    for cmd in commands:
        if cmd == "report":
            rc, out, err = run("replay", path, "--report", os.path.join(work, name + "-report"))
        else:
            rc, out, err = run(cmd, path)
        res[cmd] = (rc, out, err)
        check(rc in want_rc, "%s %s: rc %d, want %s\n%s%s" % (cmd, name, rc, want_rc, out[-1500:], err[-800:]))
        check("(complete)" not in out and "state: complete" not in out,
              "%s %s: a damaged file called complete" % (cmd, name))
        if rc == 1:
            check("damage:" in out, "%s %s: nothing said about what was lost\n%s" % (cmd, name, out[-1500:]))
        if cmd in ("replay", "report") and rc != 2:
            n = messages_of(out)
            check(n >= min_messages, "%s %s: %d messages, want >= %d" % (cmd, name, n, min_messages))
            check("cannot run the box's path" not in err, "%s %s: the recorded config not found:\n%s" % (cmd, name, err))
    return res


# Truncation at 20 points spread over the file (a power cut): every reader
# reads the prefix; the recorded configuration is found although the
# summary is gone, so --report runs.
for k in range(1, n_cuts + 1):
    cut = len(MAGIC) + 64 + (len(data) - len(MAGIC) - 64) * k // (n_cuts + 1)
    cmds = ("info", "replay", "report") if k % 5 == 0 or (n_cuts < 10 and k % 3 == 0) else ("info", "replay")
    # The first cut may fall before the first message: nothing readable.
    damaged("cut-%02d" % k, data[:cut], want_rc=(1, 2) if k == 1 else (1,), min_messages=1 if k > 2 else 0,
            commands=cmds)

# One flipped byte in the middle of each chunk's compressed records.
for i, (off, op, n) in enumerate(chunks[:: max(1, len(chunks) // 4)]):
    b = bytearray(data)
    b[off + 9 + n // 2] ^= 0x5A
    r = damaged("flip-chunk-%d" % i, bytes(b), min_messages=total // 2)
    n_read = messages_of(r["replay"][1])
    check(n_read < total, "flip-chunk-%d: %d of %d messages, the loss not visible" % (i, n_read, total))
    check(re.search(r"messages lost", r["replay"][1]), "flip-chunk-%d: no count of what was lost" % i)

# A corrupt chunk length (larger, smaller) in the middle of the file, with the
# summary intact and with it cut away: what follows the chunk is recovered.
mid = chunks[len(chunks) // 2]
for how, val in (("huge", 1 << 40), ("larger", mid[2] + 777), ("smaller", mid[2] // 3)):
    b = bytearray(data)
    struct.pack_into("<Q", b, mid[0] + 1, val)
    per_chunk = total // len(chunks)
    damaged("length-%s" % how, bytes(b), min_messages=total - 3 * per_chunk)
    data_end = [r for r in recs if r[1] == 0x0F][0][0]
    damaged("length-%s-nosummary" % how, bytes(b[:data_end]), min_messages=total - 3 * per_chunk)

# A corrupt footer: everything is read; the summary is ignored and that is said.
b = bytearray(data)
b[len(b) - len(MAGIC) - 5] ^= 0xFF
damaged("footer", bytes(b), min_messages=total)

# Garbage, and a file that is only the magic: nothing readable.
damaged("only-magic", MAGIC + b"\x00" * 3, want_rc=(1, 2), commands=("info", "replay"))

# A power cut of `run` itself: kill -9 while it records file sources.
yaml = os.path.join(work, "run.yaml")
recdir = os.path.join(work, "run-rec")
os.makedirs(recdir)
open(yaml, "w").write("""version: 1
sensors:
  serial:
    - name: gnss
      device: %s/tests/data/nmea-gpsd/skytraq-PX1172RH_DS.log
      baud: 9600
      role: mixed
      max_sentence_length: 120
outputs:
  recording:
    enabled: true
    directory: %s
""" % (src, recdir))
p = subprocess.Popen(bb + ["run", "--config", yaml, "--display", "none"], stdout=subprocess.DEVNULL,
                     stderr=subprocess.PIPE)
try:
    # The recorder syncs a chunk every second: wait until the file holds
    # messages (as `info` reads it), then cut the power.
    import time
    t_end = time.monotonic() + 60
    while time.monotonic() < t_end:
        files = [f for f in os.listdir(recdir) if f.endswith(".mcap")]
        if files:
            rc, out, err = run("info", os.path.join(recdir, files[0]))
            if messages_of(out) > 20:
                break
        time.sleep(0.3)
finally:
    p.kill()
    p.wait()
files = [f for f in os.listdir(recdir) if f.endswith(".mcap")]
check(len(files) == 1, "run left %d recordings" % len(files))
if files:
    blob = open(os.path.join(recdir, files[0]), "rb").read()
    r = damaged("killed-run", blob, want_rc=(1,), min_messages=1, commands=("info", "replay"))
    check("configuration: as recorded" in r["replay"][1], "killed run: the recorded config not used:\n" + r["replay"][1])

print("ok" if not failures else "FAILED: %d checks" % len(failures))
sys.exit(1 if failures else 0)
