#!/usr/bin/env python3
"""Test: every file that data/MANIFEST.tsv lists exists with the listed size and sha256 (catches a truncated,
converted or placeholder file). Usage: data_manifest.py DATA_DIR; exit 1 with one line per mismatch."""
import hashlib
import os
import sys

data = sys.argv[1]
with open(os.path.join(data, "MANIFEST.tsv"), encoding="utf-8") as f:
    lines = [line.rstrip("\n").split("\t") for line in f if line.strip()]
header, rows = lines[0], lines[1:]
name_at, bytes_at, sha_at = header.index("filename"), header.index("bytes"), header.index("sha256")
failures = []
for row in rows:
    path = os.path.join(data, row[name_at])
    if not os.path.exists(path):
        failures.append(f"{row[name_at]}: missing")
        continue
    with open(path, "rb") as f:
        content = f.read()
    digest = hashlib.sha256(content).hexdigest()
    if len(content) != int(row[bytes_at]) or digest != row[sha_at]:
        failures.append(f"{row[name_at]}: {len(content)} bytes, sha256 {digest}; the manifest says {row[bytes_at]} "
                        f"and {row[sha_at]}")
if len(rows) < 20:
    failures.append(f"only {len(rows)} rows in {data}/MANIFEST.tsv")
for failure in failures:
    print("FAIL:", failure)
if failures:
    sys.exit(1)
print(f"data_manifest: {len(rows)} files match their size and sha256")
