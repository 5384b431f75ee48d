#!/usr/bin/env python3
"""The page-wide multiplicity policy of docs/results/README.md: every test the page prints.

Reads the page and finds every p-value it prints:
  - "p = X" in the text (but not "Holm p = X", which is an adjusted value of a p printed beside it),
  - the p of a table's "U, p" column ("140, 8.9e-06"),
  - "exact sign test p = X".
Applies Benjamini-Hochberg over all of them (the false discovery rate at q = 0.05, valid under
the positive dependence of tests that share runs) and Holm (the family-wise rate) for reference,
and writes docs/results/page_tests.csv: line, context, p, bh_q, holm_p, finding (bh_q < 0.05).

    scripts/page_tests.py          # write the CSV and print the summary
    scripts/page_tests.py --check  # exit 1 if the CSV does not match the page (the test suite runs this)
"""
import csv
import io
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "results" / "README.md"
OUT = ROOT / "docs" / "results" / "page_tests.csv"
NUMBER = r"([0-9]+(?:\.[0-9]+)?(?:e[-+]?[0-9]+)?)"


def tests(text):
    found = []
    table_p_column = None
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if any(c == "U, p" for c in cells):
                table_p_column = cells.index("U, p")
                continue
            if table_p_column is not None and not set(line) <= set("|- "):
                cell = cells[table_p_column] if table_p_column < len(cells) else ""
                m = re.fullmatch(r"[0-9.]+, " + NUMBER, cell)
                if m:
                    found.append((n, cells[0][:80], float(m.group(1))))
                continue
        else:
            table_p_column = None
        for m in re.finditer(r"(Holm )?p = " + NUMBER, line):
            if m.group(1):
                continue  # an adjusted p: its raw p is printed beside it
            start = max(0, m.start() - 60)
            found.append((n, line[start:m.start()].strip()[-80:], float(m.group(2))))
    return found


def benjamini_hochberg(p):
    order = sorted(range(len(p)), key=lambda i: p[i])
    q = [0.0] * len(p)
    running = 1.0
    for rank in range(len(p), 0, -1):
        i = order[rank - 1]
        running = min(running, p[i] * len(p) / rank)
        q[i] = running
    return q


def holm(p):
    order = sorted(range(len(p)), key=lambda i: p[i])
    out = [0.0] * len(p)
    running = 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(p) - k) * p[i]))
        out[i] = running
    return out


def table(found):
    p = [x[2] for x in found]
    q, h = benjamini_hochberg(p), holm(p)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["line", "context", "p", "bh_q", "holm_p", "finding"])
    for (n, context, pv), qv, hv in zip(found, q, h):
        w.writerow([n, context, f"{pv:.3g}", f"{qv:.3g}", f"{hv:.3g}", "yes" if qv < 0.05 else "no"])
    return buf.getvalue()


def main(argv):
    found = tests(PAGE.read_text(encoding="utf-8"))
    text = table(found)
    if "--check" in argv:
        if not OUT.exists() or OUT.read_text(encoding="utf-8") != text:
            print(f"{OUT.relative_to(ROOT)} does not match {PAGE.relative_to(ROOT)}: run scripts/page_tests.py",
                  file=sys.stderr)
            return 1
        # The page's own account of the policy must give these counts.
        findings = sum(1 for line in text.splitlines()[1:] if line.endswith(",yes"))
        page = PAGE.read_text(encoding="utf-8")
        for said in (f"This page prints {len(found)} p-values", f"{findings} of the {len(found)} are findings"):
            if said not in " ".join(page.split()):
                print(f"{PAGE.relative_to(ROOT)} does not say '{said}'", file=sys.stderr)
                return 1
        return 0
    OUT.write_text(text, encoding="utf-8")
    rows = list(csv.DictReader(io.StringIO(text)))
    yes = [r for r in rows if r["finding"] == "yes"]
    lost = [r for r in rows if r["finding"] == "no" and float(r["p"]) < 0.05]
    print(f"{len(rows)} tests on the page; {len(yes)} pass Benjamini-Hochberg at q = 0.05; "
          f"{len(lost)} with p < 0.05 do not:")
    for r in lost:
        print(f"  line {r['line']}: p = {r['p']}, q = {r['bh_q']}: ...{r['context']}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
