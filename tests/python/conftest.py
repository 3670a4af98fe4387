"""Shared helpers of the viabot pytest suite.

The module under test is the one CMake built: ctest sets PYTHONPATH to the
build's python/ directory. Random cases come from a Python port of
std::mt19937_64 (checked against the C++ engine in test_property.py) with
raw outputs turned into doubles by hand, as the C++ tests do, so Python and
C++ draw the same cases from the same seed.
"""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("VIABOT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


class MT19937_64:
    """std::mt19937_64: the 64-bit Mersenne Twister of C++11 (default seed 5489)."""

    _N, _M = 312, 156
    _MATRIX_A = 0xB5026F5AA96619E9
    _UPPER, _LOWER = 0xFFFFFFFF80000000, 0x7FFFFFFF
    _MASK = (1 << 64) - 1

    def __init__(self, seed=5489):
        mt = [seed & self._MASK]
        for i in range(1, self._N):
            prev = mt[-1]
            mt.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & self._MASK)
        self._mt = mt
        self._index = self._N

    def _twist(self):
        mt, n, m = self._mt, self._N, self._M
        for i in range(n):
            x = (mt[i] & self._UPPER) | (mt[(i + 1) % n] & self._LOWER)
            xa = x >> 1
            if x & 1:
                xa ^= self._MATRIX_A
            mt[i] = mt[(i + m) % n] ^ xa
        self._index = 0

    def __call__(self):
        if self._index >= self._N:
            self._twist()
        x = self._mt[self._index]
        self._index += 1
        x ^= (x >> 29) & 0x5555555555555555
        x ^= (x << 17) & 0x71D67FFFEDA60000
        x ^= (x << 37) & 0xFFF7EEE000000000
        x ^= x >> 43
        return x & self._MASK

    def unit(self):
        """[0, 1): the top 53 bits of one raw draw."""
        return (self() >> 11) * 2.0 ** -53

    def uniform(self, lo, hi):
        return lo + (hi - lo) * self.unit()


@pytest.fixture
def fig4_path():
    return SOURCE_DIR / "scenarios" / "paper" / "fig4_elliptic.yaml"
