"""An optional dependency that is missing is named with the command that installs it."""
import importlib.util

import numpy as np
import pytest

import slidebeam as sb


@pytest.mark.skipif(importlib.util.find_spec("pandas") is not None, reason="pandas is installed")
def test_to_pandas_without_pandas_says_what_to_install():
    table = sb.Table(["t", "x"], np.zeros((2, 2)))
    with pytest.raises(ImportError, match=r"Table.to_pandas needs the optional package 'pandas': pip install pandas"):
        table.to_pandas()


def test_optional_module_returns_the_module_when_installed():
    from slidebeam.results import optional_module

    assert optional_module("numpy", "test") is np
