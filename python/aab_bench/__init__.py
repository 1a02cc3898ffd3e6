"""The benchmarks of docs/benchmarks.md (`scripts/bench.sh` builds, then runs `python -m aab_bench`).

One module per section, each with `measure(bench)` (run the tools, keep the raw results in
WORK/results and the drop CSVs in WORK) and `report(results, doc)` (its part of the page from
those results alone, so that a page can be rewritten from an earlier run and the table code is
tested on recorded results: tests/bench). `runner.py` runs commands, `results.py` reads what
they recorded, `report.py` puts the page together, `wiring.py` holds the drop's command line,
`tools/` the programs run as processes of their own (fmpy's runs).
"""
