"""The contract test (tests/test_contract.py) for the viewer's public API, in a file of its own
so that ``make check`` runs it on another xdist worker than the operators'."""

import pytest

from contract_table import TABLE
from test_contract import VIEWER_NAMES, contract


@pytest.mark.parametrize("name", [n for n in VIEWER_NAMES if not TABLE[n].slow])
def test_viewer_contract(name, tmp_path):
    contract(name, tmp_path)


@pytest.mark.slow
@pytest.mark.parametrize("name", VIEWER_NAMES)
def test_viewer_contract_long(name, tmp_path):
    contract(name, tmp_path, long=True)
