"""Shared helpers of the viabot pytest suite.

The module under test is the one CMake built: ctest sets PYTHONPATH to the
build's python/ directory. Random cases come from a Python port of
std::mt19937_64 (checked against the C++ engine in test_property.py) with
raw outputs turned into doubles by hand, as the C++ tests do, so Python and
C++ draw the same cases from the same seed. Seeds go through case_seed(),
the port of tests/support/test_seed.hpp, so that scripts/soak.sh draws fresh
cases here too.
"""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("VIABOT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def _read_seed_offset():
    """VIABOT_TEST_SEED_OFFSET as a whole number, 0 when unset; None when it
    is anything else (pytest_configure then stops the run)."""
    text = os.environ.get("VIABOT_TEST_SEED_OFFSET", "")
    if text == "":
        return 0
    if not (text.isascii() and text.isdigit()) or int(text) >= 2**64:
        return None
    return int(text)


SEED_OFFSET = _read_seed_offset()


def mix_seed(base, offset):
    """C++ test_seed()'s mix of a seed and a nonzero offset: splitmix64's
    finalizer, so that nearby offsets give unrelated sequences."""
    mask = (1 << 64) - 1
    z = (base + offset * 0x9E3779B97F4A7C15) & mask
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & mask
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & mask
    return z ^ (z >> 31)


def case_seed(base):
    """The seed a test with seed `base` uses, as C++ test_seed() gives it:
    `base` when no offset is set, otherwise base mixed with the offset."""
    return mix_seed(base, SEED_OFFSET) if SEED_OFFSET else base


def pytest_configure(config):
    # As the C++ test binaries do: a typo must not run the default cases.
    if SEED_OFFSET is None:
        text = os.environ["VIABOT_TEST_SEED_OFFSET"]
        pytest.exit(f"VIABOT_TEST_SEED_OFFSET must be a whole number below 2^64 (got '{text}')", returncode=2)


def pytest_report_header(config):
    if SEED_OFFSET:
        return f"randomized tests: seed offset {SEED_OFFSET}"
    return None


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
