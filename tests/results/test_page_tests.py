"""scripts/page_tests.py: what it counts as a printed test, and its two adjustments."""
import importlib.util
import sys
from pathlib import Path

spec = importlib.util.spec_from_file_location("page_tests", Path(__file__).resolve().parents[2] / "scripts" / "page_tests.py")
page_tests = importlib.util.module_from_spec(spec)
spec.loader.exec_module(page_tests)

PAGE = """Intro (δ = +0.94, p = 8.9e-06), and Holm p = 0.5 is not a test of its own.

| measure | H | τ | U, p | δ |
|---|---|---|---|---|
| first | 1 | 2 | 140, 0.01 | +0.9 |
| second | 1 | 2 | 55.5, 0.70 | +0.1 |

Then a sign test (p = 0.04) and p = 1e-3.
"""


def main():
    found = page_tests.tests(PAGE)
    p = [x[2] for x in found]
    assert p == [8.9e-06, 0.01, 0.70, 0.04, 1e-3], p
    assert [x[0] for x in found] == [1, 5, 6, 8, 8], found
    # Benjamini-Hochberg by hand: sorted 8.9e-06, 1e-3, 0.01, 0.04, 0.70 with m = 5:
    # q = min over ranks >= i of p_(j) m / j: 4.45e-05, 0.0025, 0.01667, 0.05, 0.70.
    q = page_tests.benjamini_hochberg(p)
    expected_q = [4.45e-05, 0.0166667, 0.70, 0.05, 0.0025]
    assert all(abs(a - b) < 1e-6 for a, b in zip(q, expected_q)), q
    # Holm by hand: 5 x 8.9e-06, 4 x 1e-3, 3 x 0.01, 2 x 0.04, 1 x 0.70, running maximum.
    h = page_tests.holm(p)
    expected_h = [4.45e-05, 0.03, 0.70, 0.08, 0.004]
    assert all(abs(a - b) < 1e-9 for a, b in zip(h, expected_h)), h
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
