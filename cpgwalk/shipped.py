"""The configs shipped with cpgwalk, found by name or by path from any directory.

The YAML files are edited in one place, ``configs/`` of the source tree. A wheel carries them as the package
data folder ``cpgwalk/configs/`` (``pyproject.toml`` maps ``configs/`` onto the package ``cpgwalk.configs`` at
build time); an editable install or a checkout on ``sys.path`` reads them from ``configs/`` beside the
``cpgwalk/`` package folder. :func:`configs_dir` finds whichever is there.

A *name* is a path inside that folder without ``.yaml``: ``tuned``, ``paper``, ``tune_walk``,
``body/winter_h0918``. :func:`resolve` turns what a user typed into a file:

1. an existing file, as given (relative to the working directory), always wins;
2. otherwise a shipped name, with or without ``.yaml`` and with or without a leading ``configs/``
   (so the README's ``configs/tuned.yaml`` works from any directory);
3. otherwise a :class:`~cpgwalk.config.ConfigError` of one line that lists the shipped names.
"""

from __future__ import annotations

import os
from pathlib import Path, PurePosixPath

_HERE = Path(__file__).resolve().parent
_CANDIDATES = (_HERE / "configs", _HERE.parent / "configs")
"""Where the shipped configs may be: the wheel's package data, then the source tree."""


def configs_dir() -> Path:
    """The folder of the shipped configs.

    Returns
    -------
    Path
        ``cpgwalk/configs`` of an installed wheel, else ``configs/`` of the source tree next to the package.
        When neither holds ``tuned.yaml`` (a broken install) the source-tree path is returned, so the caller's
        "not found" message names a concrete place.
    """
    for d in _CANDIDATES:
        if (d / "tuned.yaml").is_file():
            return d
    return _CANDIDATES[-1]


def names() -> list[str]:
    """All shipped config names, sorted: top-level configs first, then sub-folders (``body/...``).

    Returns
    -------
    list of str
        POSIX-style paths relative to :func:`configs_dir`, without ``.yaml``.
    """
    root = configs_dir()
    if not root.is_dir():
        return []
    found = [p.relative_to(root).with_suffix("").as_posix() for p in root.rglob("*.yaml") if p.is_file()]
    return sorted(found, key=lambda n: (n.count("/"), n))


def _normalize(name: str) -> str | None:
    """``configs/body/x.yaml`` -> ``body/x``; None for anything that cannot be a shipped name."""
    text = str(name).replace("\\", "/").strip()
    if not text or text.startswith("/"):
        return None
    parts = list(PurePosixPath(text).parts)
    if parts and parts[0] == "configs":
        parts = parts[1:]
    if not parts or any(p in ("..", ".") for p in parts):
        return None
    stem = "/".join(parts)
    return stem[:-5] if stem.endswith(".yaml") else stem


def find(name: str | os.PathLike) -> Path | None:
    """The shipped file of ``name``, or None.

    Parameters
    ----------
    name : str or path
        ``tuned``, ``tuned.yaml``, ``configs/tuned.yaml``, ``body/winter_h0918`` ...

    Returns
    -------
    Path or None
    """
    stem = _normalize(os.fspath(name))
    if stem is None:
        return None
    path = configs_dir() / f"{stem}.yaml"
    return path if path.is_file() else None


def path(name: str) -> Path:
    """The path a shipped config has (or would have) in :func:`configs_dir`; no existence check.

    Parameters
    ----------
    name : str
        A shipped name such as ``tuned``.
    """
    return configs_dir() / f"{_normalize(name) or name}.yaml"


def not_found_message(source: str | os.PathLike, what: str = "config file", context: str = "",
                      prefix: str = "") -> str:
    """One line for a config that is neither a file nor a shipped name; lists the shipped names.

    Parameters
    ----------
    source : what was asked for
    what : noun for the message (``config file``, ``body preset``)
    context : appended in parentheses
    prefix : list only the shipped names starting with this (``body/`` for body presets)
    """
    import difflib

    root = configs_dir()
    kinds = {n: kind(root / f"{n}.yaml") for n in names() if n.startswith(prefix)}
    order = {"model": 0, "body": 1, "tune": 2, "pipeline": 3}
    avail = sorted(kinds, key=lambda n: order.get(kinds[n], 4))  # the simulable configs first (stable)
    listing = ", ".join(avail) if avail else f"none found in {configs_dir()}"
    where = f" ({context})" if context else ""
    asked = _normalize(source) or os.fspath(source)
    models = [n for n in avail if kinds[n] == "model"]
    close = difflib.get_close_matches(asked, models, n=1) or difflib.get_close_matches(asked, avail, n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return (f"{what} not found: {os.fspath(source)}{where}; it is neither a file nor a shipped config name "
            f"({hint}shipped: {listing}; `cpgwalk configs` describes them)")


def resolve(source: str | os.PathLike, what: str = "config file", context: str = "") -> Path:
    """The file meant by ``source``: an existing file first, then a shipped name.

    Parameters
    ----------
    source : str or path
        What the user gave.
    what : str
        Noun used in the error (``config file``, ``body preset``).
    context : str
        Appended to the error in parentheses, e.g. ``body of my.yaml``.

    Returns
    -------
    Path

    Raises
    ------
    cpgwalk.config.ConfigError
        When ``source`` is neither; the message lists the shipped names.
    """
    p = Path(source)
    if p.is_file():
        return p
    hit = find(source)
    if hit is not None:
        return hit
    from .config import ConfigError

    raise ConfigError(not_found_message(source, what, context))


def describe(file: str | os.PathLike, width: int = 100) -> str:
    """One-line description of a config file: its first comment line, else its ``name:``/``preset:`` value.

    Parameters
    ----------
    file : path
    width : int
        Longer descriptions are cut to this many characters, ending in "...".
    """
    first, label = "", ""
    try:
        with open(file, encoding="utf-8") as fh:
            for line in fh:
                s = line.strip()
                if not s:
                    continue
                if s.startswith("#"):
                    first = first or s.lstrip("#").strip()
                    continue
                key, sep, val = s.partition(":")
                if sep and key in ("name", "preset") and not label:
                    label = val.strip().strip("'\"")
                if first or label:
                    break
    except OSError as exc:
        return f"(unreadable: {exc.strerror})"
    text = first or (f"{label}" if label else "(no description)")
    return text if len(text) <= width else text[:width - 3].rstrip() + "..."


KINDS: dict[str, str] = {
    "model": "model configs (cpgwalk simulate NAME, load_config, gym.make(..., config=NAME))",
    "body": "body presets (body: NAME.yaml in a model config)",
    "tune": "tuning configs (cpgwalk tune CONFIG --tune-config NAME)",
    "pipeline": "tuning pipelines (python -m optimize.pipeline NAME.yaml --out DIR)",
    "other": "other",
}
"""The kinds of shipped config, with how each is used."""


def kind(file: str | os.PathLike) -> str:
    """What a config file is, from its top-level keys: ``model``, ``body``, ``tune``, ``pipeline`` or ``other``.

    Parameters
    ----------
    file : path of a YAML file
    """
    import yaml

    try:
        with open(file, encoding="utf-8") as fh:
            data = yaml.safe_load(fh)
    except (OSError, yaml.YAMLError):
        return "other"
    keys = set(data) if isinstance(data, dict) else set()
    if "nervous" in keys:
        return "model"
    if keys & {"segments", "muscles"} or {"base", "set"} <= keys:  # a preset, or a derived one
        return "body"
    if keys & {"space", "objective", "cma", "run"}:
        return "tune"
    if keys == {"stages"}:
        return "pipeline"
    return "other"


def table() -> list[tuple[str, str, str]]:
    """(name, kind, one-line description) of every shipped config, in :func:`names` order (see :func:`kind`)."""
    root = configs_dir()
    return [(n, kind(root / f"{n}.yaml"), describe(root / f"{n}.yaml")) for n in names()]


def wrong_kind_message(source: str | os.PathLike, wanted: str = "model") -> str | None:
    """A one-line hint when ``source`` is a shipped config of another kind than ``wanted``, else None."""
    hit = None if Path(source).is_file() else find(source)
    if hit is None:
        return None
    k = kind(hit)
    if k == wanted:
        return None
    fitting = ", ".join(n for n in names() if kind(configs_dir() / f"{n}.yaml") == wanted)
    return (f"{os.fspath(source)} is a shipped {KINDS.get(k, k).split(' (')[0].rstrip('s')}, not a "
            f"{KINDS[wanted].split(' (')[0].rstrip('s')}; usage: {KINDS.get(k, k)}; the shipped "
            f"{KINDS[wanted].split(' (')[0]} are {fitting}")
