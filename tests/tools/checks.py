"""The tool tests' assertion collector: the deck tests' lmptest.Checker (every check
counted, every failure reported, a closing 'N passed, N failed'), called as check(what, cond)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lammps"))
from lmptest import Checker  # noqa: E402


class Checks(Checker):
    def __call__(self, what, cond):
        self.true(what, cond)
