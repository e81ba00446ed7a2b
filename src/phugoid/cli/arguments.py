"""Arguments several commands share (light: no imports beyond the standard library)."""

from __future__ import annotations

AIRCRAFT_HELP = "built-in id (see 'phugoid list') or path to a .toml file"


def add_aircraft_arguments(p, *, condition: str | None = "the first", needs: str = "") -> None:
    """The AIRCRAFT positional (``needs``: what its file must hold) and, unless ``condition``
    is None, ``--condition`` (``condition``: what the default is)."""
    p.add_argument("aircraft", help=AIRCRAFT_HELP + (f" with {needs}" if needs else ""))
    if condition is not None:
        p.add_argument("--condition", help=f"reference condition name (default: {condition})")

