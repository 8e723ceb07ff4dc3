"""The batch manifest: one record per object x parameter setting, as manifest.json (exact,
for programs) and manifest.csv (for spreadsheets), both written atomically.

Records are keyed by (object, params_hash). A rerun into the same folder replaces the records
of what it planned again and keeps the others, so the manifest describes the folder.
"""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
import time
from typing import Dict, Iterable, List, Optional, Tuple

FORMAT = "matgrasp.BatchManifest/1"
#: Column order of manifest.csv (and key order of the JSON records).
FIELDS = ("object", "source", "units", "content_hash", "params_hash", "r_n", "k", "mu", "parameters",
          "status", "spheres", "tried", "grasps", "force_closure", "best_epsilon", "median_epsilon",
          "seconds", "cpu_seconds", "output", "error", "worker")
STATUSES = ("ok", "skipped", "failed", "timeout", "crashed")

Key = Tuple[str, str]
PARTIAL_DIR = ".partial"  # staging folder of a batch's outputs (see task.py)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: mkstemp makes 0600 files; results are for everyone the folder lets read them.
FILE_MODE = 0o666 & ~_umask()


def key(record: dict) -> Key:
    return record["object"], record["params_hash"]


def _atomic_write(path: str, text: str) -> None:
    # Staged in the batch's .partial/ folder, which the next run clears: a driver killed
    # mid-write leaves nothing beside the outputs.
    staging = os.path.join(os.path.dirname(os.path.abspath(path)), PARTIAL_DIR)
    os.makedirs(staging, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="manifest-", dir=staging)
    try:
        os.chmod(tmp, FILE_MODE)
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def sort_records(records: Iterable[dict]) -> List[dict]:
    return sorted(records, key=lambda r: (r["object"], r["r_n"], r["k"], r["mu"], r["params_hash"]))


def to_csv(records: Iterable[dict]) -> str:
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(FIELDS)
    for r in records:
        row = []
        for f in FIELDS:
            v = r.get(f)
            if f == "parameters":
                v = json.dumps(v, sort_keys=True)
            elif v is None:
                v = ""
            elif isinstance(v, float):
                v = repr(v)  # shortest text that reads back to the same float
            row.append(v)
        w.writerow(row)
    return out.getvalue()


def write_manifest(out_dir: str, records: Iterable[dict], extra: Optional[dict] = None) -> List[str]:
    """Write manifest.json and manifest.csv in out_dir; returns their paths."""
    records = [{f: r.get(f) for f in FIELDS} for r in sort_records(records)]
    doc = {"format": FORMAT, "updated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           **(extra or {}), "records": records}
    json_path = os.path.join(out_dir, "manifest.json")
    csv_path = os.path.join(out_dir, "manifest.csv")
    _atomic_write(json_path, json.dumps(doc, indent=1) + "\n")
    _atomic_write(csv_path, to_csv(records))
    return [json_path, csv_path]


def read_manifest(out_dir: str) -> Dict[Key, dict]:
    """Records of an existing manifest.json in out_dir by key; {} when there is none. A
    manifest that cannot be read is ignored (it is rebuilt from this run's records)."""
    path = os.path.join(out_dir, "manifest.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            doc = json.load(f)
        if doc.get("format") != FORMAT:
            return {}
        return {key(r): r for r in doc["records"]}
    except (OSError, ValueError, KeyError, TypeError):
        return {}
