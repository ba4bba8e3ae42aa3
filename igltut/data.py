"""The tutorial's meshes, shipped with igltut.

In a checkout they live in ``<repository>/data/``; an installed wheel carries
them as ``igltut/data/`` inside the package (``pyproject.toml`` force-includes
the folder). :func:`data_path` looks in both places.
"""

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_SEARCH = (_PACKAGE / "data", _PACKAGE.parent / "data")  # wheel, then checkout


class DataNotFoundError(FileNotFoundError, LookupError):
    """An unknown data set name; both a ``FileNotFoundError`` and a ``LookupError``."""


def data_dir():
    """Return the folder holding the shipped data (:class:`pathlib.Path`).

    Raises
    ------
    DataNotFoundError
        Neither ``igltut/data`` nor the checkout's ``data/`` exists.
    """
    for folder in _SEARCH:
        if folder.is_dir():
            return folder
    raise DataNotFoundError(
        "igltut's data folder is missing; looked in " + ", ".join(str(f) for f in _SEARCH)
    )


def available():
    """Return the sorted names of the shipped data files (meshes and DMAT files)."""
    return sorted(p.name for p in data_dir().iterdir() if p.is_file() and p.suffix != ".md")


def data_path(name: str) -> Path:
    """Return the path of a shipped tutorial file.

    Parameters
    ----------
    name : str
        A file name such as ``"bunny_small.off"`` or ``"cheburashka-scalar.dmat"``
        (see :func:`available`).

    Returns
    -------
    pathlib.Path
        An existing file inside igltut's data folder.

    Raises
    ------
    DataNotFoundError
        ``name`` is not a shipped file; the message lists the available names.
        It subclasses both ``FileNotFoundError`` and ``LookupError``.
    TypeError
        ``name`` is not a string.
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a str such as 'cow.off', got {type(name).__name__}")
    names = available()
    if name not in names:
        raise DataNotFoundError(f"no data file named {name!r}; available: {', '.join(names)}")
    return data_dir() / name
