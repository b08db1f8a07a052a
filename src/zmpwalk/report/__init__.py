"""The reproduction report: figures (:mod:`~zmpwalk.report.figures`) and ``report.md``
(:mod:`~zmpwalk.report.markdown`), written from the ``results.json`` documents."""
