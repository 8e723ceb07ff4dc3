"""The table printed at the end of a batch: counts by status, throughput, then the objects
(all of them for small batches, the failures only for large ones)."""

from __future__ import annotations

from typing import List

from matgrasp.batch.manifest import STATUSES

#: Batches up to this many tasks list every object; larger ones list only the failures.
FULL_TABLE_ROWS = 50


def _num(v, fmt):
    return "-" if v is None else format(v, fmt)


def _rows(records: List[dict]) -> List[str]:
    head = (f"{'object':<24}{'r_n':>8}{'k':>6}{'mu':>6}  {'status':<9}{'grasps':>7}{'closure':>8}"
            f"{'best eps':>9}{'median':>8}{'s':>7}  error")
    lines = [head, "-" * len(head)]
    for r in records:
        error = r.get("error") or ""
        lines.append(f"{r['object'][:24]:<24}{r['r_n']:>8.4g}{r['k']:>6.3g}{r['mu']:>6.3g}  {r['status']:<9}"
                     f"{_num(r.get('grasps'), 'd'):>7}{_num(r.get('force_closure'), 'd'):>8}"
                     f"{_num(r.get('best_epsilon'), '.4f'):>9}{_num(r.get('median_epsilon'), '.4f'):>8}"
                     f"{_num(r.get('seconds'), '.2f'):>7}  {error[:100]}")
    return lines


def summary_table(records: List[dict], seconds: float, workers: int, total_tasks: int,
                  interrupted: bool = False) -> str:
    counts = {s: 0 for s in STATUSES}
    for r in records:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    done = len(records)
    rate = 60.0 * done / seconds if seconds > 0 else float("nan")
    planned = counts["ok"]
    with_closure = sum(1 for r in records if r["status"] in ("ok", "skipped") and (r.get("force_closure") or 0) > 0)
    lines = [f"{done} of {total_tasks} tasks in {seconds:.1f} s on {workers} worker"
             f"{'' if workers == 1 else 's'} ({rate:.1f} per minute)" + ("; interrupted" if interrupted else ""),
             "  ".join(f"{s} {counts[s]}" for s in STATUSES),
             f"{with_closure} with force-closure grasps; {planned} planned now, {counts['skipped']} reused"]
    failures = [r for r in records if r["status"] not in ("ok", "skipped")]
    shown = records if len(records) <= FULL_TABLE_ROWS else failures
    if shown:
        lines.append("")
        if shown is failures:
            lines.append(f"failures ({len(failures)}):")
        lines += _rows(shown)
    return "\n".join(lines)
