"""Screened sampling and mating: the algorithm breeds only designs that pass the cheap checks.

A :class:`~optimizer.spec.ProblemSpec` with a ``screen`` function (cheap constraints, no
simulation: configuration, collision, strength, envelope, ratio of the gearbox) gets two
pymoo operators in place of its plain ones:

* :class:`ScreenedSampling` builds the first population from the base design and then
  from batches of the plain sampling, keeping the candidates whose screen passes;
* :class:`ScreenedMating` is an infill loop around the plain mating: it asks the plain
  mating (selection, crossover, mutation, duplicate elimination) for offspring, keeps the
  screened ones and asks again for the rest.

Both stop after a fixed number of rounds and fill a shortfall with the least violating
candidates (sum of the positive screen values), so a population always has its size and
the algorithm still sees, and learns from, a graded violation. Everything runs in the main
process on the algorithm's own random generator, so the candidates do not depend on the
number of workers, and a resumed run asks for the same candidates again (screens are cheap
and not archived; the evaluations are).

A :class:`StagedScreen` has a cheap ``first`` stage that gives some of the screen's
values (the same numbers): a candidate that violates one of them is rejected without the
rest, its violation known as a lower bound (the sum of the positive first-stage values);
the whole screen runs only where a shortfall is filled and the candidate is among those
taken by its bound (:func:`_fill`). Accepted and rejected candidates,
and the filled ones and their order, are those of the whole screen everywhere
(``tests/unit/optimizer/test_staged_screen.py``).

The screen function itself is not pickled with the algorithm state: :class:`Screener`
drops it, and the runner attaches it again after a resume (:func:`attach`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from pymoo.core.infill import InfillCriterion
from pymoo.core.population import Population
from pymoo.core.sampling import Sampling

from optimizer.records import design_hash

__all__ = ["Screener", "ScreenedSampling", "ScreenedMating", "StagedScreen", "screen_violation",
           "bounded_violation", "attach", "install"]

#: Rounds of the sampling / infill loop before a shortfall is filled with the least
#: violating candidates (a bound on the time spent screening per generation).
MAX_ROUNDS = 40


@dataclass(frozen=True)
class StagedScreen:
    """A screen with a cheap first stage: ``full(design)`` gives every screen value,
    ``first(design)`` some of them, the same numbers, at a fraction of the cost. Called, it
    is the whole screen. Picklable when both functions are."""

    full: Callable[[dict], dict]
    first: Callable[[dict], dict]

    def __call__(self, design: dict) -> dict:
        return self.full(design)


def _positive_sum(g: dict) -> float:
    return float(sum(max(float(v), 0.0) for v in g.values()))


def screen_violation(screen, design: dict) -> float:
    """Sum of the positive screen values of ``design`` (0 passes; inf if the screen raised)."""
    try:
        g = screen(dict(design))
    except Exception:  # a design the screen cannot build is as bad as it gets
        return math.inf
    return _positive_sum(g)


def bounded_violation(screen, design: dict) -> tuple[float, bool]:
    """``(violation, exact)`` of ``design``: the first stage's violation (a lower bound of the
    whole screen's, > 0) and False when the first stage of a :class:`StagedScreen` already
    rejects it, else :func:`screen_violation` and True (also when the first stage raises:
    the whole screen decides)."""
    first = getattr(screen, "first", None)
    if first is not None:
        try:
            v = _positive_sum(first(dict(design)))
        except Exception:  # noqa: BLE001 - left to the whole screen
            v = 0.0
        if v > 0:
            return v, False
    return screen_violation(screen, design), True


class Screener:
    """The spec whose ``screen`` the operators call; a cache of violations by design hash.

    ``mapper`` and ``bounded_mapper`` (set by the runner to its backend's ``screen`` and
    ``screen_bounded``, not pickled) screen a list of designs at once, on the backend's
    workers: the whole screen (violations), or :func:`bounded_violation` (pairs); without
    them the designs are screened here, one after the other. Either way the violations come
    back in the order of the designs, so the candidates do not depend on where they were
    screened. :meth:`violations` may give a first stage's lower bound (> 0) of a rejected
    design; :meth:`exact` the whole screen's violation.
    """

    def __init__(self, decode=None, encode=None):
        self.spec = None
        self.decode, self.encode = decode, encode  # X rows -> designs, design -> X row
        self._cache: dict[str, float] = {}
        self._bound: dict[str, float] = {}  # first-stage lower bounds (> 0), not yet exact
        self.n_screened = 0
        self.mapper = None
        self.bounded_mapper = None

    def __getstate__(self):
        return {"decode": self.decode, "encode": self.encode}

    def __setstate__(self, state):
        self.__init__(state.get("decode"), state.get("encode"))

    def attach(self, spec) -> None:
        self.spec = spec

    def _designs(self, X):
        if self.spec is None:
            raise RuntimeError("no problem attached to the screener (optimizer.screening.attach)")
        designs = self.decode(self.spec, X)
        return designs, [design_hash(d) for d in designs]

    def violations(self, X) -> np.ndarray:
        """Screen violation of every row of X (a population's X), or a lower bound (> 0)
        where a first stage rejects the row (:meth:`is_exact` tells which)."""
        designs, hashes = self._designs(X)
        todo = {h: d for h, d in zip(hashes, designs, strict=True)
                if h not in self._cache and h not in self._bound}
        if todo:
            screen = self.spec.screen
            staged = getattr(screen, "first", None) is not None
            if len(todo) > 1 and self.bounded_mapper is not None:
                pairs = self.bounded_mapper(list(todo.values()))
            elif len(todo) > 1 and self.mapper is not None and not staged:
                pairs = [(v, True) for v in self.mapper(list(todo.values()))]
            else:  # here (a whole screen gives its exact violation)
                pairs = [bounded_violation(screen, d) for d in todo.values()]
            for h, (v, exact) in zip(todo, pairs, strict=True):
                (self._cache if exact else self._bound)[h] = float(v)
            self.n_screened += len(todo)
        return np.array([self._cache[h] if h in self._cache else self._bound[h]
                         for h in hashes], dtype=float)

    def is_exact(self, X) -> np.ndarray:
        """Whether the violation of every (screened) row of X is the whole screen's."""
        _, hashes = self._designs(X)
        return np.array([h in self._cache for h in hashes], dtype=bool)

    def exact(self, X) -> np.ndarray:
        """The whole screen's violation of every row of X (screening it where only a first
        stage's bound is known)."""
        designs, hashes = self._designs(X)
        todo = {h: d for h, d in zip(hashes, designs, strict=True) if h not in self._cache}
        if todo:
            if self.mapper is not None and len(todo) > 1:
                values = self.mapper(list(todo.values()))
            else:
                values = [screen_violation(self.spec.screen, d) for d in todo.values()]
            for h, v in zip(todo, values, strict=True):
                self._cache[h] = float(v)
                self._bound.pop(h, None)
        return np.array([self._cache[h] for h in hashes], dtype=float)

    def base_X(self):
        """The base design in the algorithm's encoding, or None."""
        spec = self.spec
        return None if spec.base_design is None else self.encode(spec, spec.base_design)


def _fill(accepted: list, rejected: list, n: int, exact=None) -> list:
    """``accepted`` topped up with the least violating rejected candidates (stable order).

    ``rejected`` holds ``(violation, candidate)``. With ``exact`` some violations may be
    first-stage lower bounds: ``exact(ks, flags_only=True)`` tells which of the entries
    ``ks`` are whole-screen values, ``exact(ks)`` gives those values. The entries taken are
    made exact until all are; an entry left with a bound sorts after every entry taken
    (a stable sort), and so does its whole value, which is at least the bound. So the
    candidates and their order are those of the whole screen everywhere.
    """
    if len(accepted) >= n:
        return accepted[:n]
    need = n - len(accepted)
    vals = [v for v, _ in rejected]
    if exact is not None and rejected:
        known = list(exact(range(len(rejected)), flags_only=True))
        while True:
            taken = sorted(range(len(vals)), key=vals.__getitem__)[:need]
            todo = [k for k in taken if not known[k]]
            if not todo:
                break
            for k, v in zip(todo, exact(todo), strict=True):
                vals[k], known[k] = float(v), True
    order = sorted(range(len(rejected)), key=vals.__getitem__)
    return accepted + [rejected[k][1] for k in order[:need]]


def _stack(rows: list):
    """Candidate rows as the screener takes them: a 2-D array of array rows (real-valued
    problems), the list of design dicts otherwise."""
    return np.array(rows) if rows and isinstance(rows[0], np.ndarray) else rows


def _resolver(screener: Screener, rows: list):
    """The ``exact`` of :func:`_fill` for rejected candidates ``rows`` (X rows)."""
    def exact(ks, flags_only: bool = False):
        sel = [rows[k] for k in ks]
        if not sel:
            return []
        X = _stack(sel)
        return list(screener.is_exact(X) if flags_only else screener.exact(X))
    return exact


class ScreenedSampling(Sampling):
    """The first population: the base design, then screened samples of ``inner``.

    Round by round, ``inner`` draws ``n_samples`` candidates and the screened ones are kept
    until the population is full or :data:`MAX_ROUNDS` rounds are drawn. With a numpy
    ``Generator`` as ``random_state`` the rounds are drawn ahead and screened in one batch
    (:meth:`_rounds_ahead` rounds: one, then as many as the acceptance so far says are
    needed, at most twice the last batch), so that the workers screen hundreds of
    candidates at once instead of meeting at every round; the rounds are then taken in
    order as one by one, and the generator is set back to its state after the last round
    taken. The population, and every later draw of the generator, are the same as
    screening round by round (``tests/unit/optimizer/test_screened_sampling.py``); only
    candidates of rounds drawn ahead and not taken are screened in vain.
    """

    #: Draw rounds ahead and screen them in batches (False: round by round, the reference).
    draw_ahead = True

    def __init__(self, inner: Sampling, screener: Screener, max_rounds: int = MAX_ROUNDS):
        super().__init__()
        self.inner, self.screener, self.max_rounds = inner, screener, max_rounds

    def _do(self, problem, n_samples, *args, random_state=None, **kwargs):
        base = self.screener.base_X()
        accepted, rejected, seen = ([] if base is None else [base]), [], set()
        if base is not None:
            seen.add(self._key(base))
        ahead = self.draw_ahead and isinstance(random_state, np.random.Generator)
        done, batch = 0, 0
        while done < self.max_rounds and len(accepted) < n_samples:
            batch = self._rounds_ahead(n_samples - len(accepted),
                                       len(accepted) - (base is not None), done,
                                       batch) if ahead else 1
            rounds, states = [], []
            for _ in range(batch):
                X = self.inner._do(problem, n_samples, random_state=random_state, **kwargs)
                rounds.append(list(X))
                states.append(random_state.bit_generator.state if ahead else None)
            if batch > 1:  # screen the batch at once; the rounds below read the cache
                self.screener.violations(_stack([x for r in rounds for x in r]))
            for rows, state in zip(rounds, states, strict=True):
                cv = self.screener.violations(_stack(rows))
                for x, v in zip(rows, cv, strict=True):
                    key = self._key(x)
                    if key in seen:
                        continue
                    seen.add(key)
                    (accepted.append(x) if v <= 0 else rejected.append((v, x)))
                done += 1
                if len(accepted) >= n_samples or done >= self.max_rounds:
                    if ahead and state is not states[-1]:  # as if no later round was drawn
                        random_state.bit_generator.state = state
                    break
        out = _fill(accepted, rejected, n_samples,
                    _resolver(self.screener, [x for _, x in rejected]))
        return np.array(out) if isinstance(out[0], np.ndarray) else out

    def _rounds_ahead(self, need: int, found: int, done: int, last: int) -> int:
        """Rounds to draw and screen in the next batch: one at first; then the rounds the
        acceptance so far (``found`` candidates passed in ``done`` rounds) needs for the
        ``need`` places left, at least one and at most twice the ``last`` batch and the
        rounds left."""
        left = self.max_rounds - done
        if done == 0:
            return 1
        per_round = found / done
        want = math.ceil(need / per_round) if per_round > 0 else left
        return max(1, min(want, 2 * last, left))

    @staticmethod
    def _key(x):
        return x.tobytes() if isinstance(x, np.ndarray) else tuple(sorted(x.items()))


class ScreenedMating(InfillCriterion):
    """An infill loop around ``inner`` (a pymoo mating) that keeps only screened offspring."""

    def __init__(self, inner: InfillCriterion, screener: Screener,
                 max_rounds: int = MAX_ROUNDS):
        super().__init__(eliminate_duplicates=inner.eliminate_duplicates)
        self.inner, self.screener, self.max_rounds = inner, screener, max_rounds

    def do(self, problem, pop, n_offsprings, random_state=None, **kwargs):
        off, rejected = Population.create(), []
        for _ in range(self.max_rounds):
            if len(off) >= n_offsprings:
                break
            cand = self.inner.do(problem, pop, n_offsprings - len(off),
                                 random_state=random_state, **kwargs)
            if len(off) and len(cand):
                cand = self.eliminate_duplicates.do(cand, off)
            if len(cand) == 0:
                continue
            cv = self.screener.violations(cand.get("X"))
            ok = cand[cv <= 0]
            rejected.extend((v, ind) for v, ind in zip(cv, cand, strict=True) if v > 0)
            off = Population.merge(off, ok[: n_offsprings - len(off)])
        if len(off) < n_offsprings:
            fill = _fill([], rejected, n_offsprings - len(off),
                         _resolver(self.screener, [ind.X for _, ind in rejected]))
            if fill:
                off = Population.merge(off, Population.create(*fill))
        return off


def install(algorithm, spec, decode, encode) -> None:
    """Wrap the sampling and mating of a new pymoo ``algorithm`` with the screen of ``spec``.

    ``decode(spec, X)`` gives the designs of a population's X, ``encode(spec, design)`` the
    X row of a design (:func:`optimizer.pymoo_adapter.designs_of`, ``design_to_x``).
    """
    screener = Screener(decode, encode)
    screener.attach(spec)
    algorithm.screener = screener
    init = algorithm.initialization
    init.sampling = ScreenedSampling(init.sampling, screener)
    algorithm.mating = ScreenedMating(algorithm.mating, screener)


def attach(algorithm, spec) -> None:
    """Give an (unpickled) algorithm the screen of ``spec`` again; no-op without a screener."""
    screener = getattr(algorithm, "screener", None)
    if screener is not None:
        screener.attach(spec)
