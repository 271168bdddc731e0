"""Bootstrap intervals that hold still: the report's and the benchmarks' one place for them.

rliable's scheme (Agarwal et al., NeurIPS 2021), drawn without rliable's per-resample Python loop, which costs about
2 ms a resample for a probability of improvement and so caps the resamples a report can afford (500 before this
module, whose interval ends moved by up to 0.04 from one bootstrap seed to the next):

- the stratified bootstrap with each arm its own stratum: an arm's trials are resampled with replacement, and for a
  pair of arms each arm independently (rliable's ``StratifiedIndependentBootstrap``);
- the percentile method, 95 %;
- rliable's statistics: the mean, the IQM (``scipy.stats.trim_mean(x, 0.25)``, rliable's ``aggregate_iqm``) and the
  probability of improvement (the Mann-Whitney U over ``n * m`` pairs, ties counted half, rliable's
  ``probability_of_improvement``).

A probability of improvement takes few values (multiples of ``1 / (2 n m)``: 0.02 for 5 trials a side), so a
Monte-Carlo percentile jumps between two of them from seed to seed. Where the smaller arm has at most
:data:`EXACT_MAX_TRIALS` trials the bootstrap distribution is computed exactly instead (every resample of the smaller
arm, weighted by its multinomial probability, against the other arm's resamples by convolution): such an interval has
no Monte-Carlo error. Otherwise, and for the mean and the IQM, :data:`RESAMPLES` resamples are drawn and each interval
carries its Monte-Carlo standard error, estimated from :data:`BATCHES` equal batches of them; the report prints an end
to the power of ten at or above :data:`PRINT_SAFETY` times that error, so that the printed digits do not move with the
bootstrap's seed.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: resamples of a Monte-Carlo interval (rliable's own default is 50,000)
RESAMPLES = 200_000
#: the Monte-Carlo error of an interval's ends is the spread of the ends of this many equal batches, over its root
BATCHES = 20
#: a probability of improvement whose smaller arm has at most this many trials gets its exact bootstrap interval
EXACT_MAX_TRIALS = 10
#: an interval is printed to the power of ten at or above this many Monte-Carlo standard errors of its ends
PRINT_SAFETY = 10.0
#: the interval's coverage
CONFIDENCE = 0.95

def iqm_of_rows(samples: np.ndarray) -> np.ndarray:
    """rliable's IQM (``scipy.stats.trim_mean(x, 0.25)``) of each row of ``samples`` ``(resamples, trials)``."""
    try:
        from scipy.stats import trim_mean
    except ImportError as error:  # SciPy comes with the sweep extra (rliable's), not with the base install
        raise ImportError(f"the IQM needs SciPy ({error}): pip install 'sb3_vic[sweep]'") from error
    return trim_mean(samples, 0.25, axis=-1)


#: statistics of resampled trials, shape ``(resamples, trials) -> (resamples,)``, by name
STATISTICS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "mean": lambda samples: samples.mean(axis=-1),
    "iqm": iqm_of_rows,
}


@dataclass(frozen=True)
class Interval:
    """A point estimate and its 95 % bootstrap interval ``[low, high]``; ``mc_error`` is the Monte-Carlo standard
    error of the ends (0 for an exact or a degenerate interval) and ``resamples`` the draws behind it (0: exact)."""

    point: float
    low: float
    high: float
    mc_error: float
    resamples: int

    def step(self, finest: float) -> float:
        """The power of ten the interval is printed to: at least ``finest`` and at least :data:`PRINT_SAFETY`
        Monte-Carlo errors."""
        if self.mc_error <= 0:
            return finest
        return max(finest, 10.0 ** math.ceil(math.log10(PRINT_SAFETY * self.mc_error)))

    def format(self, finest: float) -> str:
        """``"221.1 [214.1, 227.3]"``, each number rounded to :meth:`step`."""
        step = self.step(finest)
        decimals = max(0, -round(math.log10(step)))
        return " ".join([rounded(self.point, step, decimals),
                         f"[{rounded(self.low, step, decimals)}, {rounded(self.high, step, decimals)}]"])


def rounded(value: float, step: float, decimals: int) -> str:
    """``value`` to the nearest multiple of ``step`` (a power of ten), with ``decimals`` decimals."""
    return f"{round(value / step) * step:.{decimals}f}"


def _percentile_interval(draws: np.ndarray) -> tuple[float, float, float]:
    """The ends of the percentile interval of ``draws`` ``(resamples,)`` and their Monte-Carlo standard error."""
    tails = [50 * (1 - CONFIDENCE), 100 - 50 * (1 - CONFIDENCE)]
    low, high = np.percentile(draws, tails)
    batch_ends = np.percentile(draws.reshape(BATCHES, -1), tails, axis=1)  # (2, BATCHES)
    error = float(np.max(batch_ends.std(axis=1, ddof=1)) / math.sqrt(BATCHES))
    return float(low), float(high), error


def interval(values: np.ndarray, statistic: str, seed: int = 0, resamples: int = RESAMPLES) -> Interval:
    """``statistic`` (a key of :data:`STATISTICS`) of one arm's ``values`` ``(trials,)`` and its interval."""
    if statistic not in STATISTICS:
        raise ValueError(f"unknown statistic {statistic!r}: use one of {', '.join(STATISTICS)}")
    values = np.asarray(values, dtype=float)
    function = STATISTICS[statistic]
    point = float(function(values[None, :])[0])
    if np.all(values == values[0]):
        return Interval(point, point, point, 0.0, 0)
    rng = np.random.default_rng(seed)
    draws = function(values[rng.integers(0, len(values), (resamples, len(values)))])
    return Interval(point, *_percentile_interval(draws), resamples)


def _comparisons(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``C[i, j]``: 1 where ``x[i] > y[j]``, 0.5 where they tie, 0 else; shape ``(len(x), len(y))``."""
    return (x[:, None] > y[None, :]) + 0.5 * (x[:, None] == y[None, :])


def compositions(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Every resample of ``n`` trials as counts ``(resamples, n)`` (how often each trial is drawn), and each one's
    multinomial probability ``(resamples,)``."""
    if n == 1:
        return np.ones((1, 1), dtype=np.int64), np.ones(1)
    bars = np.array(list(itertools.combinations(range(2 * n - 1), n - 1)), dtype=np.int64)
    edges = np.hstack([np.full((len(bars), 1), -1), bars, np.full((len(bars), 1), 2 * n - 1)])
    counts = np.diff(edges, axis=1) - 1
    log_factorials = np.array([math.lgamma(k + 1) for k in range(n + 1)])
    log_p = math.lgamma(n + 1) - log_factorials[counts].sum(axis=1) - n * math.log(n)
    return counts, np.exp(log_p)


def _exact_improvement_distribution(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The exact bootstrap distribution of P(x > y): the values ``k / (2 n m)`` and their probabilities.
    Every resample of ``x`` (``n`` trials, few) is enumerated; given one, twice the U statistic is the sum of ``m``
    independent draws from the wins it gives each trial of ``y``, whose distribution is an m-fold convolution
    (computed by FFT over the ``2 n m + 1`` values it can take)."""
    n, m = len(x), len(y)
    counts, weights = compositions(n)
    wins = (2 * counts @ _comparisons(x, y)).round().astype(np.int64)  # (resamples, m), each in 0..2n
    size = 2 * n * m + 1
    # the DFT of one draw's distribution over 0..2n, evaluated at the size frequencies of the m-fold sum
    fourier = np.exp(-2j * np.pi * np.outer(np.arange(2 * n + 1), np.arange(size)) / size)
    spectrum = np.zeros(size, dtype=complex)
    for start in range(0, len(counts), 8192):  # a (chunk, size) complex block at a time
        block = wins[start:start + 8192]
        rows = np.repeat(np.arange(len(block)), m) * (2 * n + 1)
        one_draw = np.bincount(rows + block.ravel(), minlength=len(block) * (2 * n + 1)).reshape(len(block), -1) / m
        spectrum += weights[start:start + 8192] @ ((one_draw @ fourier) ** m)
    probabilities = np.clip(np.fft.ifft(spectrum).real, 0.0, None)
    return np.arange(size) / (2 * n * m), probabilities / probabilities.sum()


def improvement(x: np.ndarray, y: np.ndarray, seed: int = 0, resamples: int = RESAMPLES) -> Interval:
    """P(a trial of ``x`` scores higher than one of ``y``), ties counted half, and its interval: exact where the
    smaller arm has at most :data:`EXACT_MAX_TRIALS` trials, else from ``resamples`` draws."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if min(len(x), len(y)) < 1:
        raise ValueError(f"a probability of improvement needs a trial a side, got {len(x)} and {len(y)}")
    comparisons = _comparisons(x, y)
    point = float(comparisons.mean())
    if len(x) == 1 and len(y) == 1:
        return Interval(point, point, point, 0.0, 0)
    if min(len(x), len(y)) <= EXACT_MAX_TRIALS:
        if len(x) <= len(y):
            values, probabilities = _exact_improvement_distribution(x, y)
        else:  # P(x > y) = 1 - P(y > x), ties counted half either way
            values, probabilities = _exact_improvement_distribution(y, x)
            values, probabilities = 1.0 - values[::-1], probabilities[::-1]
        cdf = np.cumsum(probabilities)
        low, high = (float(values[np.argmax(cdf >= q - 1e-9)]) for q in ((1 - CONFIDENCE) / 2, (1 + CONFIDENCE) / 2))
        return Interval(point, low, high, 0.0, 0)
    rng = np.random.default_rng(seed)
    n, m = len(x), len(y)
    draws = np.empty(resamples)
    for start in range(0, resamples, 20_000):  # (chunk, n) counts at a time
        chunk = min(20_000, resamples - start)
        counts_x = rng.multinomial(n, np.full(n, 1.0 / n), size=chunk)
        counts_y = rng.multinomial(m, np.full(m, 1.0 / m), size=chunk)
        draws[start:start + chunk] = np.einsum("rj,rj->r", counts_x @ comparisons, counts_y) / (n * m)
    return Interval(point, *_percentile_interval(draws), resamples)
