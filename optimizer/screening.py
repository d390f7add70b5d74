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

The screen function itself is not pickled with the algorithm state: :class:`Screener`
drops it, and the runner attaches it again after a resume (:func:`attach`).
"""

from __future__ import annotations

import math

import numpy as np
from pymoo.core.infill import InfillCriterion
from pymoo.core.population import Population
from pymoo.core.sampling import Sampling

from optimizer.records import design_hash

__all__ = ["Screener", "ScreenedSampling", "ScreenedMating", "screen_violation", "attach",
           "install"]

#: Rounds of the sampling / infill loop before a shortfall is filled with the least
#: violating candidates (a bound on the time spent screening per generation).
MAX_ROUNDS = 40


def screen_violation(screen, design: dict) -> float:
    """Sum of the positive screen values of ``design`` (0 passes; inf if the screen raised)."""
    try:
        g = screen(dict(design))
    except Exception:  # a design the screen cannot build is as bad as it gets
        return math.inf
    return float(sum(max(float(v), 0.0) for v in g.values()))


class Screener:
    """The spec whose ``screen`` the operators call; a cache of violations by design hash.

    ``mapper`` (set by the runner to its backend's ``screen``, not pickled) screens a list
    of designs at once, on the backend's workers; without one the designs are screened here,
    one after the other. Either way the violations come back in the order of the designs,
    so the candidates do not depend on where they were screened.
    """

    def __init__(self, decode=None, encode=None):
        self.spec = None
        self.decode, self.encode = decode, encode  # X rows -> designs, design -> X row
        self._cache: dict[str, float] = {}
        self.n_screened = 0
        self.mapper = None

    def __getstate__(self):
        return {"decode": self.decode, "encode": self.encode}

    def __setstate__(self, state):
        self.__init__(state.get("decode"), state.get("encode"))

    def attach(self, spec) -> None:
        self.spec = spec

    def violations(self, X) -> np.ndarray:
        """Screen violation of every row of X (a population's X)."""
        if self.spec is None:
            raise RuntimeError("no problem attached to the screener (optimizer.screening.attach)")
        designs = self.decode(self.spec, X)
        hashes = [design_hash(d) for d in designs]
        todo = {h: d for h, d in zip(hashes, designs, strict=True) if h not in self._cache}
        if todo:
            if self.mapper is not None and len(todo) > 1:
                values = self.mapper(list(todo.values()))
            else:
                values = [screen_violation(self.spec.screen, d) for d in todo.values()]
            self._cache.update(zip(todo, (float(v) for v in values), strict=True))
            self.n_screened += len(todo)
        return np.array([self._cache[h] for h in hashes], dtype=float)

    def base_X(self):
        """The base design in the algorithm's encoding, or None."""
        spec = self.spec
        return None if spec.base_design is None else self.encode(spec, spec.base_design)


def _fill(accepted: list, rejected: list, n: int) -> list:
    """``accepted`` topped up with the least violating rejected candidates (stable order)."""
    if len(accepted) >= n:
        return accepted[:n]
    order = sorted(range(len(rejected)), key=lambda k: rejected[k][0])
    return accepted + [rejected[k][1] for k in order[: n - len(accepted)]]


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
                self.screener.violations(self._stack([x for r in rounds for x in r]))
            for rows, state in zip(rounds, states, strict=True):
                cv = self.screener.violations(self._stack(rows))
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
        out = _fill(accepted, rejected, n_samples)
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
    def _stack(rows):
        return np.array(rows) if rows and isinstance(rows[0], np.ndarray) else rows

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
            fill = _fill([], rejected, n_offsprings - len(off))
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
