"""The examples in the package's docstrings run and print what they show
(none is skipped)."""

import doctest

import beatlab


def test_the_package_docstring_examples_run():
    result = doctest.testmod(beatlab, optionflags=doctest.ELLIPSIS, raise_on_error=False)
    assert result.attempted >= 5, result
    assert result.failed == 0, result
    assert "+SKIP" not in beatlab.__doc__
