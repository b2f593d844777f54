"""Reporting: reads only what runs and studies wrote, and turns it into tables, figures and documents.

- :mod:`~auvbench.report.tables` — the metrics in the layout of Tables 2-3, beside the paper;
- :mod:`~auvbench.report.claims` — the paper's claims, each checked;
- :mod:`~auvbench.report.cases` and :mod:`~auvbench.report.figures` — the figures of a case (the only
  module importing matplotlib);
- :mod:`~auvbench.report.studies`, :mod:`~auvbench.report.tuning` — what studies and tuning leave to read;
- :mod:`~auvbench.report.document` — report.md and report.html.

A new report section is a function returning blocks (see document.py), called from ``report_blocks``.
"""
