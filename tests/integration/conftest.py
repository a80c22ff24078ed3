"""pytest configuration of the integration tests: the `study` marker (tests/CMakeLists.txt runs
marked tests and parameters only under the ctest label `study`)."""


def pytest_configure(config):
    config.addinivalue_line("markers", "study: a long variant, run by `ctest -L study`, not by the default suite")
