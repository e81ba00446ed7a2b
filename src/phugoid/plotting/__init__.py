"""phugoid.plotting: the public chart functions (matplotlib imported inside each function).

Charts of a single result type live beside that result in :mod:`phugoid.analysis`, where
the result's ``.plot()`` method calls them (the analysis layer may not import this one);
:mod:`.handling`, :mod:`.modes`, :mod:`.performance` and :mod:`.turbulence` re-export them. Charts that combine
results of several layers (:mod:`.responses`: linear model against nonlinear simulation,
Bode diagrams) are drawn here.
"""
