"""Every figure: matplotlib plots of results and design analyses, and the HTML report.

Plot functions take the data and an optional ``ax`` and return a handle (figure, axes,
artists); the report is one self-contained, offline HTML file (plotly).  This is the only
package, with ``cli``, that imports matplotlib or plotly.

May import: ``io``, ``design``, ``dynamics``, ``kinematics``, ``model``, the boundary
helpers and ``errors``.
"""
