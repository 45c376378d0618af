"""Box spaces: gymnasium.spaces.Box when gymnasium is importable, else a small stand-in with the
same fields (low, high, shape, dtype, names, sample, contains) so that code written against the
Gymnasium API runs without it."""

import numpy as np

try:  # gymnasium is not a Debian package: optional
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - depends on the machine
    _gymnasium = None


class Box:
    """A box of float64 vectors, low <= x <= high componentwise (+-inf where unbounded)."""

    def __init__(self, low, high, names=()):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        if self.low.shape != self.high.shape:
            raise ValueError("Box: low and high differ in shape")
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self.names = tuple(names)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """Uniform within finite bounds; a normal draw around the finite end of a half-open one."""
        low = np.where(np.isfinite(self.low), self.low, np.nan)
        high = np.where(np.isfinite(self.high), self.high, np.nan)
        both = np.isfinite(low) & np.isfinite(high)
        out = self._rng.normal(size=self.shape)
        out[both] = self._rng.uniform(low[both], high[both])
        only_low = np.isfinite(low) & ~both
        out[only_low] = low[only_low] + self._rng.exponential(size=only_low.sum())
        only_high = np.isfinite(high) & ~both
        out[only_high] = high[only_high] - self._rng.exponential(size=only_high.sum())
        return out

    def contains(self, x):
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()}, {self.shape}, float64)"


def make_box(names, low, high):
    """The space for these bounds: a real gymnasium Box where gymnasium is there."""
    if _gymnasium is not None:
        box = _gymnasium.spaces.Box(np.asarray(low), np.asarray(high), dtype=np.float64)
        box.names = tuple(names)
        return box
    return Box(low, high, names)


def have_gymnasium():
    return _gymnasium is not None
