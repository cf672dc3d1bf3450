"""Reproductions of published results: the paper's own analysis, figures and data.

``tanaka2015``: Tanaka et al. (2015), Section 5 (Figs. 5-7), on the Table 1 platform.

May import: ``viz`` and everything below it.
"""
