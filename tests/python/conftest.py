import pytest

import svogi


@pytest.fixture(autouse=True)
def no_gl_or_uniform_problems():
    """A GL debug-output error or a uniform problem fails the test, as in the C++ GPU tests."""
    before = svogi.problems()
    yield
    after = svogi.problems()
    assert after["gl_errors"] == before["gl_errors"], after["last_gl_error"]
    assert after["uniform_problems"] == before["uniform_problems"], after["last_uniform_problem"]
