"""aoplan: assembly, disassembly and repair plans from AND/OR graphs (docs/API.md, "Python").

Every command of the ``aoplan`` tool is a function returning what its ``--json`` prints, as
Python objects (counts as ints of any size). A model, resources or repair state is a path (str
or os.PathLike), its JSON text (a str starting with "{"), or a dict. Where the tool would end
with status 1 (no plan exists), the function returns the same document with "reason" added:
what the tool says on standard error; ``best``/``top``, where the tool prints no document,
return one with ``"plan": None`` / ``"plans": []``.

The long functions release the GIL; Ctrl-C raises KeyboardInterrupt within about 50 ms of the
library's next poll (searches and counts poll all the time; reading a model does not). Bad
input raises InputError, a limit LimitExceeded (aoplan.errors).

Limits, accepted by every function that builds a graph: ``generator`` ("fast", "connected",
"naive"), ``max_nodes``, ``time_limit`` (seconds), ``max_memory`` (MB), ``threads`` (0: every
core); 0 means no limit (for ``max_memory``, four fifths of the machine), as on the command
line.

``Client`` talks to ``aoplan serve`` (docs/SERVICE.md) over HTTP; it needs only the standard
library (python/aoplan/client.py).
"""

import json
import os

from .errors import InputError, LimitExceeded
from .client import Client, ServiceError
from . import _aoplan

__version__ = _aoplan.version
__all__ = ["check", "count", "graph", "plan", "plans", "replace", "replan", "InputError", "LimitExceeded",
           "Client", "ServiceError", "__version__"]

_LIMITS = ("generator", "max_nodes", "time_limit", "max_memory", "threads")


def _source(value, what):
    """(path or text, is a path, name in messages) for a path, JSON text or dict."""
    if isinstance(value, dict):
        return (json.dumps(value), False, what)
    if isinstance(value, os.PathLike):
        return (os.fspath(value), True, "")
    if isinstance(value, str):
        if value.lstrip().startswith("{"):
            return (value, False, what)
        return (value, True, "")
    raise InputError(f"arguments: {what}: expected a path, JSON text or a dict, found {type(value).__name__}",
                     "arguments", what)


def _resources(resources):
    return None if resources is None else _source(resources, "resources")


def _limits(kwargs):
    unknown = sorted(set(kwargs) - set(_LIMITS))
    if unknown:
        raise TypeError(f"unknown argument {unknown[0]!r} (limits are {', '.join(_LIMITS)})")
    return dict(kwargs)


def _answer(answer):
    text, reason = answer
    doc = json.loads(text)
    if reason is not None:
        doc["reason"] = reason
    return doc


def _ranking(best, top, criterion):
    """(wanted, criterion) of a ranking, or None for none; refuses what the tool refuses."""
    if best and top:
        raise InputError("arguments: top: best and top exclude each other", "arguments", "top")
    if top < 0:
        raise InputError("arguments: top: expected a whole number, 1 or more", "arguments", "top")
    if not best and not top:
        if criterion is not None:
            raise InputError("arguments: criterion: criterion ranks plans: give best=True or top=K with it",
                             "arguments", "criterion")
        return None
    return (1 if best else top, criterion or "time")


def _refuse(first, second):
    raise InputError(f"arguments: {first}: {first} excludes {second}", "arguments", first)


def check(model):
    """What ``aoplan check MODEL --json`` prints: the model validated and summarised."""
    return json.loads(_aoplan.check(_source(model, "model")))


def count(model, *, mode="assembly", resources=None, **limits):
    """What ``aoplan count MODEL --json`` prints: nodes, hyperarcs, trees and sequences."""
    return _answer(_aoplan.count(_source(model, "model"), _resources(resources), mode, _limits(limits)))


def graph(model, *, mode="assembly", resources=None, **limits):
    """What ``aoplan graph MODEL --format json`` prints: the whole AND/OR graph."""
    return json.loads(_aoplan.graph(_source(model, "model"), _resources(resources), mode, _limits(limits)))


class _Plans:
    """The lazy iterator of plans() (the lines of --jsonl as dicts), taking plans from the
    library in growing batches: the first comes at once, a long list goes fast."""

    def __init__(self, stream, limit):
        self._stream = stream
        self._limit = limit
        self._given = 0
        self._batch = []
        self._size = 1

    @property
    def head(self):
        return self._stream.head

    def __iter__(self):
        return self

    def _next_line(self):
        if self._limit is not None and self._given >= self._limit:
            return None
        if not self._batch:
            most = self._size if self._limit is None else min(self._size, self._limit - self._given)
            self._batch = self._stream.next(most)[::-1]
            self._size = min(self._size * 2, 1024)
            if not self._batch:
                return None
        self._given += 1
        return self._batch.pop()

    def __next__(self):
        line = self._next_line()
        if line is None:
            raise StopIteration
        return json.loads(line)

    def document(self):
        """The plans left, as the whole --json document (with "reason" when no plan exists)."""
        lines = []
        while (line := self._next_line()) is not None:
            lines.append(line)
        doc = json.loads(self._stream.head + ",".join(lines) + "]}")
        # With limit 0 nothing is listed, but whether a plan exists still decides, as in the tool.
        if not lines and self._given == 0 and (self._limit != 0 or not self._stream.next(1)):
            doc["reason"] = self._stream.why_no_plan()
        return doc


def _repair_args(parts, state, spares, modules):
    if isinstance(parts, str):
        parts = [p for p in parts.split(",") if p]
    if isinstance(spares, str):
        spares = [p for p in spares.split(",") if p]
    return {"parts": list(parts or []), "state": None if state is None else _source(state, "state"),
            "spares": list(spares or []), "modules": bool(modules)}


def plans(model, *, mode="assembly", parts=None, state=None, spares=(), modules=False, resources=None, limit=None,
          **limits):
    """Plans one by one, lazily: full plans (``aoplan plan MODEL --jsonl``), repair plans with
    ``parts`` (``aoplan replace --part ...``) or with ``state`` (``aoplan replan --state ...``)."""
    if limit is not None and limit < 0:
        raise InputError("arguments: limit: expected a whole number, 0 or more", "arguments", "limit")
    if parts is not None and state is not None:
        _refuse("parts", "state")
    if parts is None and state is None:
        if spares or modules:
            _refuse("spares" if spares else "modules", "a full plan (give parts or state)")
        stream = _aoplan.full_plans(_source(model, "model"), _resources(resources), mode, _limits(limits))
    else:
        stream = _aoplan.repair_plans(_source(model, "model"), _resources(resources),
                                      _repair_args(parts, state, spares, modules), _limits(limits))
    return _Plans(stream, limit)


def plan(model, *, mode="assembly", resources=None, limit=None, best=False, top=0, criterion=None, **limits):
    """What ``aoplan plan MODEL --json`` prints: every full plan (up to ``limit``), or with
    ``best=True`` / ``top=K`` the cheapest under ``criterion`` ("tasks", "time" (default),
    "makespan", "changes")."""
    ranking = _ranking(best, top, criterion)
    if ranking is None:
        return plans(model, mode=mode, resources=resources, limit=limit, **limits).document()
    if limit is not None:
        _refuse("best" if best else "top", "limit")
    wanted, crit = ranking
    return _answer(_aoplan.rank_full(_source(model, "model"), _resources(resources), mode, crit, bool(best), wanted,
                                     _limits(limits)))


def _repair(model, args, resources, count, limit, best, top, criterion, limits):
    ranking = _ranking(best, top, criterion)
    if count and (ranking is not None or limit is not None):
        _refuse("count", "limit" if limit is not None else "best" if best else "top")
    source = _source(model, "model")
    if count:
        return _answer(_aoplan.repair_count(source, _resources(resources), args, _limits(limits)))
    if ranking is None:
        if limit is not None and limit < 0:
            raise InputError("arguments: limit: expected a whole number, 0 or more", "arguments", "limit")
        stream = _aoplan.repair_plans(source, _resources(resources), args, _limits(limits))
        return _Plans(stream, limit).document()
    if limit is not None:
        _refuse("best" if best else "top", "limit")
    wanted, crit = ranking
    return _answer(_aoplan.rank_repair(source, _resources(resources), args, crit, bool(best), wanted, _limits(limits)))


def replace(model, parts, *, spares=(), modules=False, resources=None, count=False, limit=None, best=False, top=0,
            criterion=None, **limits):
    """What ``aoplan replace MODEL --part ... --json`` prints. ``parts``: a part id, a list of
    ids, or ids separated by commas; ``spares`` likewise; ``modules``, ``count``, ``best``,
    ``top``, ``criterion`` and ``limit`` as the tool's options."""
    return _repair(model, _repair_args(parts, None, spares, modules), resources, count, limit, best, top, criterion,
                   limits)


def replan(model, state, *, spares=(), modules=False, resources=None, count=False, limit=None, best=False, top=0,
           criterion=None, **limits):
    """What ``aoplan replan MODEL --state STATE --json`` prints: the repair continued from where
    the work stands."""
    return _repair(model, _repair_args(None, state, spares, modules), resources, count, limit, best, top, criterion,
                   limits)
