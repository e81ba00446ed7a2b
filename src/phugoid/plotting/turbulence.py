"""Spectra of the response to turbulence.

The public home of :func:`plot_gust_spectra`. The drawing lives beside the result, in
:mod:`phugoid.analysis` (``gust_response(ac).plot()``); this module re-exports it. It takes a
:class:`~phugoid.analysis.gust_response.GustResponse` and returns a matplotlib Figure
(matplotlib imported inside).
"""

from ..analysis._gust_plots import plot_gust_spectra

__all__ = ["plot_gust_spectra"]
